#include "naowalk/render/bitmap_font.hpp"

#include <catch2/catch.hpp>
#include <set>

#include "naowalk/common/error.hpp"

using naowalk::render::Image;
using naowalk::render::kGlyphAdvance;
using naowalk::render::kGlyphHeight;
using naowalk::render::kGlyphWidth;
using naowalk::render::Rgba;

namespace {
bool Ink(char c, int column, int row) {
  return ((naowalk::render::GlyphRows(c)[row] >> (kGlyphWidth - 1 - column)) & 1U) != 0;
}
}  // namespace

TEST_CASE("Every printable ASCII character has its own glyph", "[render]") {
  std::set<std::array<std::uint8_t, kGlyphHeight>> seen;
  for (char c = ' '; c <= '~'; ++c) {
    CHECK(naowalk::render::HasGlyph(c));
    const auto rows = naowalk::render::GlyphRows(c);
    for (const std::uint8_t row : rows) CHECK(row < (1U << kGlyphWidth));
    int ink = 0;
    for (const std::uint8_t row : rows) ink += __builtin_popcount(row);
    if (c == ' ') {
      CHECK(ink == 0);
    } else {
      CHECK(ink > 0);
    }
    CHECK(seen.insert(rows).second);
  }
  CHECK(seen.size() == 95U);
  // Anything else draws as the hollow box, which is none of the printable glyphs.
  CHECK_FALSE(naowalk::render::HasGlyph('\n'));
  CHECK_FALSE(naowalk::render::HasGlyph(static_cast<char>(0xE9)));
  CHECK(seen.count(naowalk::render::GlyphRows('\t')) == 0U);
  CHECK(naowalk::render::GlyphRows('\t') == naowalk::render::GlyphRows(static_cast<char>(0x80)));
}

TEST_CASE("Characters that look alike stay apart", "[render]") {
  auto differ = [](char a, char b) {
    return naowalk::render::GlyphRows(a) != naowalk::render::GlyphRows(b);
  };
  CHECK(differ('0', 'O'));
  CHECK(differ('1', 'l'));
  CHECK(differ('l', 'I'));
  CHECK(differ('I', '|'));
  CHECK(differ('5', 'S'));
  CHECK(differ('8', 'B'));
}

TEST_CASE("DrawText paints exactly the glyph's ink, scaled and offset", "[render]") {
  Image image(40, 24);
  const int x0 = 3;
  const int y0 = 2;
  const int scale = 2;
  naowalk::render::DrawText(image, x0, y0, "A7", Rgba{1.0F, 1.0F, 1.0F, 1.0F}, scale);
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      bool expected = false;
      const int gx = (x - x0) / scale;
      const int gy = (y - y0) / scale;
      if (x >= x0 && y >= y0 && gy < kGlyphHeight) {
        const int glyph = gx / kGlyphAdvance;
        const int column = gx % kGlyphAdvance;
        if (glyph < 2 && column < kGlyphWidth) expected = Ink("A7"[glyph], column, gy);
      }
      const auto pixel = image.Pixel(x, y);
      INFO("x = " << x << ", y = " << y);
      CHECK(pixel == (expected ? std::array<std::uint8_t, 3>{255, 255, 255}
                               : std::array<std::uint8_t, 3>{0, 0, 0}));
    }
  }
  CHECK(naowalk::render::TextWidth("A7", scale) == scale * (kGlyphAdvance + kGlyphWidth));
  CHECK(naowalk::render::TextWidth("", scale) == 0);
}

TEST_CASE("DrawText blends by alpha and clips at the image edges", "[render]") {
  Image image(8, 8);
  naowalk::render::DrawText(image, 5, 5, "#", Rgba{1.0F, 0.0F, 0.0F, 0.5F}, 1);
  // '#' has ink at column 1, row 0.
  CHECK(image.Pixel(6, 5) == std::array<std::uint8_t, 3>{128, 0, 0});
  Image clipped(4, 4);
  REQUIRE_NOTHROW(naowalk::render::DrawText(clipped, -3, -3, "Hello", Rgba{}, 3));
  REQUIRE_THROWS_AS(naowalk::render::DrawText(clipped, 0, 0, "x", Rgba{}, 0), naowalk::InputError);
}

TEST_CASE("DrawTextOverlay puts its lines on a panel at the top-left", "[render]") {
  Image image(200, 100);
  naowalk::render::TextOverlay overlay;
  overlay.lines = {"t = 1.5 s", "margin 0.02"};
  overlay.colour = Rgba{0.0F, 1.0F, 0.0F, 1.0F};
  overlay.background = Rgba{0.0F, 0.0F, 1.0F, 1.0F};
  const int scale = 1;
  naowalk::render::DrawTextOverlay(image, overlay, scale);
  const int margin = 4;
  const int panel_right = 3 * margin + naowalk::render::TextWidth("margin 0.02", scale);
  const int panel_bottom = 3 * margin + naowalk::render::kLineAdvance + kGlyphHeight;
  int green = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      const auto p = image.Pixel(x, y);
      const bool inside = x >= margin && x < panel_right && y >= margin && y < panel_bottom;
      if (!inside) {
        CHECK(p == std::array<std::uint8_t, 3>{0, 0, 0});
      } else {
        CHECK((p == std::array<std::uint8_t, 3>{0, 0, 255} ||
               p == std::array<std::uint8_t, 3>{0, 255, 0}));
        green += p[1] == 255 ? 1 : 0;
      }
    }
  }
  int ink = 0;
  for (const std::string& line : overlay.lines) {
    for (const char c : line) {
      for (const std::uint8_t row : naowalk::render::GlyphRows(c)) ink += __builtin_popcount(row);
    }
  }
  CHECK(green == ink);
  // The first line's first glyph starts at (2 margin, 2 margin): 't' has ink at column 1, row 0.
  CHECK(image.Pixel(2 * margin + 1, 2 * margin) == std::array<std::uint8_t, 3>{0, 255, 0});
}
