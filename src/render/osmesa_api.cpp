#include "osmesa_api.hpp"

#include <dlfcn.h>

#include <bit>
#include <string>

#include "naowalk/render/render_error.hpp"

namespace naowalk::render {

namespace {

// The symbol name of library as a pointer of type Function.
template <typename Function>
Function Resolve(void* library, const char* name) {
  void* const symbol = dlsym(library, name);
  if (symbol == nullptr) {
    throw RenderError(std::string("OSMesa: ") + NAOWALK_OSMESA_LIBRARY + " has no function " +
                      name + "; Mesa's libOSMesa (Debian libosmesa6) is expected");
  }
  return std::bit_cast<Function>(symbol);
}

OsMesaApi Load() {
  // Local: its symbols serve only the pointers below. Never closed: contexts live to the end.
  void* const library = dlopen(NAOWALK_OSMESA_LIBRARY, RTLD_NOW | RTLD_LOCAL);
  if (library == nullptr) {
    throw RenderError(std::string("OSMesa could not be loaded (") + dlerror() +
                      "); check that Mesa's libOSMesa (Debian libosmesa6) is installed");
  }
  OsMesaApi api;
#define NAOWALK_OSMESA_RESOLVE(name) api.name = Resolve<decltype(api.name)>(library, #name);
  NAOWALK_OSMESA_FUNCTIONS(NAOWALK_OSMESA_RESOLVE)
#undef NAOWALK_OSMESA_RESOLVE
  return api;
}

}  // namespace

const OsMesaApi& LoadedOsMesa() {
  static const OsMesaApi api = Load();  // a throw leaves it unset: the next call tries again
  return api;
}

}  // namespace naowalk::render
