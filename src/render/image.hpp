// An RGBA8 picture held in memory, row 0 at the top: what the renderer returns and what the
// PNG and movie writers take.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace crater {

struct Image {
  int width = 0;   ///< [px]
  int height = 0;  ///< [px]
  std::vector<std::uint8_t> rgba;  ///< width * height * 4 bytes, top row first

  Image() = default;
  Image(int w, int h) : width(w), height(h), rgba(static_cast<std::size_t>(w) * h * 4, 0) {}

  std::size_t offset(int x, int y) const {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
            static_cast<std::size_t>(x)) * 4;
  }
  /// The pixel at column x, row y (from the top).
  std::array<std::uint8_t, 4> pixel(int x, int y) const {
    const std::size_t o = offset(x, y);
    return {rgba[o], rgba[o + 1], rgba[o + 2], rgba[o + 3]};
  }
};

}  // namespace crater
