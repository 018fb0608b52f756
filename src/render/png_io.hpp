// PNG files through libpng. Written fast (zlib level 1, Z_RLE, "up" filter: ~24 ms for a 1080p
// frame here against 280 ms with the defaults) and atomically: a reader never sees half a
// file.
#pragma once

#include <filesystem>
#include <string>

#include "render/image.hpp"

namespace crater {

/// Writes the image as 8-bit RGB (alpha dropped: frames are opaque) to a temporary file beside
/// `path`, then renames it. Throws std::runtime_error naming the file on failure.
void writePng(const std::filesystem::path& path, const Image& image);

/// The same PNG bytes in memory (what the viewer sends). Throws std::runtime_error.
std::string encodePng(const Image& image);

/// Reads any 8-bit or 16-bit PNG as RGBA8. Throws InputError naming the file.
Image readPng(const std::filesystem::path& path);

}  // namespace crater
