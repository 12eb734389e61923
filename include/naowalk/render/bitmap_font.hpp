#pragma once
// The renderer's own 5x7 bitmap font (printable ASCII) and text drawing into an Image.

#include <array>
#include <cstdint>
#include <string_view>

#include "naowalk/render/colour.hpp"
#include "naowalk/render/image.hpp"
#include "naowalk/render/scene.hpp"

namespace naowalk::render {

inline constexpr int kGlyphWidth = 5;    // font pixels
inline constexpr int kGlyphHeight = 7;   // font pixels
inline constexpr int kGlyphAdvance = 6;  // font pixels from one character to the next
inline constexpr int kLineAdvance = 9;   // font pixels from one text line to the next

// The glyph of c as kGlyphHeight rows, top row first; bit 4 of a row is the leftmost column.
// Characters outside printable ASCII (32..126) get a hollow box.
std::array<std::uint8_t, kGlyphHeight> GlyphRows(char c);

// True for printable ASCII, the characters the font draws as themselves.
bool HasGlyph(char c);

// Width in screen pixels of text drawn at scale (screen pixels per font pixel).
int TextWidth(std::string_view text, int scale);

// Draws text with its top-left corner at pixel (x, y), each font pixel a scale x scale block of
// colour blended by colour.a; parts outside the image are clipped. scale must be >= 1.
void DrawText(Image& image, int x, int y, std::string_view text, const Rgba& colour, int scale);

// Draws the overlay's lines at the top-left corner of the image on a panel of its background
// colour, one line every kLineAdvance font pixels.
void DrawTextOverlay(Image& image, const TextOverlay& overlay, int scale);

}  // namespace naowalk::render
