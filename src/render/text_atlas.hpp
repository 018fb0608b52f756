// Printable ASCII rasterised once by FreeType into one 8-bit coverage image (the glyph atlas
// the overlay samples), with the metrics to lay text out on whole pixels.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace crater {

struct Glyph {
  int x = 0, y = 0;                 ///< top-left corner in the atlas [texels]
  int width = 0, height = 0;        ///< [px]
  int bearing_x = 0, bearing_y = 0; ///< pen to the bitmap's left edge / baseline to its top [px]
  int advance = 0;                  ///< pen advance [px]
};

class TextAtlas {
 public:
  static constexpr int kFirst = 32, kLast = 126;  ///< the characters rasterised

  /// Rasterises the font at pixel_size (the em size) [px]. Throws std::runtime_error when the
  /// font cannot be read, naming it and the Debian package that ships the default.
  TextAtlas(const std::string& font_path, int pixel_size);

  int width() const { return width_; }
  int height() const { return height_; }
  const std::vector<std::uint8_t>& coverage() const { return coverage_; }  ///< row 0 top

  /// The glyph of c; characters outside the printable range give '?'.
  const Glyph& glyph(char c) const;
  int ascender() const { return ascender_; }      ///< baseline to the top of tall letters [px]
  int lineHeight() const { return line_height_; } ///< [px]
  int textWidth(std::string_view text) const;     ///< sum of the advances [px]

  /// The font used when RenderSettings::font is empty.
  static std::string defaultFontPath();

 private:
  int width_ = 0, height_ = 0;
  int ascender_ = 0, line_height_ = 0;
  std::vector<std::uint8_t> coverage_;
  std::vector<Glyph> glyphs_;
};

}  // namespace crater
