#include "osmesa_api.hpp"

#include <catch2/catch.hpp>
#include <thread>

TEST_CASE("LoadedOsMesa: every function taken from libOSMesa, once for the process", "[render]") {
  const naowalk::render::OsMesaApi& gl = naowalk::render::LoadedOsMesa();
#define NAOWALK_CHECK_LOADED(name) CHECK(gl.name != nullptr);
  NAOWALK_OSMESA_FUNCTIONS(NAOWALK_CHECK_LOADED)
#undef NAOWALK_CHECK_LOADED
  const naowalk::render::OsMesaApi* from_thread = nullptr;
  std::thread([&from_thread] { from_thread = &naowalk::render::LoadedOsMesa(); }).join();
  CHECK(from_thread == &gl);
  CHECK(&naowalk::render::LoadedOsMesa() == &gl);
}

TEST_CASE("LoadedOsMesa: its functions draw (a cleared 2x2 buffer reads the clear colour)",
          "[render]") {
  const naowalk::render::OsMesaApi& gl = naowalk::render::LoadedOsMesa();
  const OSMesaContext context = gl.OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
  REQUIRE(context != nullptr);
  unsigned char rgba[2 * 2 * 4] = {};
  REQUIRE(gl.OSMesaMakeCurrent(context, rgba, GL_UNSIGNED_BYTE, 2, 2) == GL_TRUE);
  gl.glClearColor(1.0F, 0.0F, 1.0F, 1.0F);
  gl.glClear(GL_COLOR_BUFFER_BIT);
  gl.glFinish();
  for (int pixel = 0; pixel < 4; ++pixel) {
    CHECK(rgba[4 * pixel] == 255);
    CHECK(rgba[4 * pixel + 1] == 0);
    CHECK(rgba[4 * pixel + 2] == 255);
  }
  gl.OSMesaDestroyContext(context);
}
