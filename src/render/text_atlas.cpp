#include "render/text_atlas.hpp"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <stdexcept>

namespace crater {
namespace {

#ifndef CRATER_DEFAULT_FONT
#define CRATER_DEFAULT_FONT "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf"
#endif

// FreeType's 26.6 fixed point to whole pixels, rounded up (for ascent and line height).
int ceil26_6(long v) { return static_cast<int>((v + 63) >> 6); }

}  // namespace

std::string TextAtlas::defaultFontPath() { return CRATER_DEFAULT_FONT; }

TextAtlas::TextAtlas(const std::string& font_path, int pixel_size) {
  FT_Library library = nullptr;
  if (FT_Init_FreeType(&library) != 0) throw std::runtime_error("FreeType did not start");
  FT_Face face = nullptr;
  if (FT_New_Face(library, font_path.c_str(), 0, &face) != 0) {
    FT_Done_FreeType(library);
    throw std::runtime_error("cannot read font " + font_path +
                             " (the default comes with Debian's fonts-dejavu-core)");
  }
  FT_Set_Pixel_Sizes(face, 0, static_cast<FT_UInt>(pixel_size));
  ascender_ = ceil26_6(face->size->metrics.ascender);
  line_height_ = ceil26_6(face->size->metrics.height);

  // Rows of glyphs, 1 texel apart, 16 per row: small, and texelFetch never bleeds.
  const int cell = pixel_size * 2 + 2;
  constexpr int kPerRow = 16;
  const int count = kLast - kFirst + 1;
  width_ = cell * kPerRow;
  height_ = cell * ((count + kPerRow - 1) / kPerRow);
  coverage_.assign(static_cast<std::size_t>(width_) * height_, 0);
  glyphs_.resize(count);
  for (int k = 0; k < count; ++k) {
    if (FT_Load_Char(face, static_cast<FT_ULong>(kFirst + k), FT_LOAD_RENDER) != 0) continue;
    const FT_GlyphSlot slot = face->glyph;
    Glyph& g = glyphs_[k];
    g.x = (k % kPerRow) * cell;
    g.y = (k / kPerRow) * cell;
    g.width = std::min(static_cast<int>(slot->bitmap.width), cell - 1);
    g.height = std::min(static_cast<int>(slot->bitmap.rows), cell - 1);
    g.bearing_x = slot->bitmap_left;
    g.bearing_y = slot->bitmap_top;
    g.advance = static_cast<int>((slot->advance.x + 32) >> 6);
    for (int row = 0; row < g.height; ++row) {
      const unsigned char* src = slot->bitmap.buffer + row * slot->bitmap.pitch;
      std::copy(src, src + g.width,
                coverage_.begin() + static_cast<std::ptrdiff_t>((g.y + row) * width_ + g.x));
    }
  }
  FT_Done_Face(face);
  FT_Done_FreeType(library);
}

const Glyph& TextAtlas::glyph(char c) const {
  const int code = static_cast<unsigned char>(c);
  return glyphs_[static_cast<std::size_t>(code >= kFirst && code <= kLast ? code - kFirst
                                                                          : '?' - kFirst)];
}

int TextAtlas::textWidth(std::string_view text) const {
  int w = 0;
  for (char c : text) w += glyph(c).advance;
  return w;
}

}  // namespace crater
