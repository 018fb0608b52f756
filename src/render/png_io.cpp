#include "render/png_io.hpp"

#include <png.h>
#include <unistd.h>
#include <zlib.h>

#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"

namespace crater {
namespace {

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};
using File = std::unique_ptr<std::FILE, FileCloser>;

// libpng reports errors by longjmp; route them through an exception-free flag instead.
void pngError(png_structp png, png_const_charp message) {
  auto* text = static_cast<std::string*>(png_get_error_ptr(png));
  if (text != nullptr) *text = message;
  png_longjmp(png, 1);
}
void pngWarning(png_structp, png_const_charp) {}

// The libpng part of writePng; returns an error message, empty on success. No C++ objects
// with destructors live in this frame, as setjmp/longjmp requires.
void appendToString(png_structp png, png_bytep data, png_size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data),
                                                          length);
}
void flushNothing(png_structp) {}

// Writes to `file`, or, when it is null, appends to `memory`.
std::string encode(std::FILE* file, std::string* memory, const Image& image, png_bytep* rows,
                   std::string& error) {
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &error, pngError, pngWarning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  if (info == nullptr) {
    png_destroy_write_struct(&png, nullptr);
    return "out of memory";
  }
  if (setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return error.empty() ? "libpng error" : error;
  }
  if (file != nullptr) {
    png_init_io(png, file);
  } else {
    png_set_write_fn(png, memory, appendToString, flushNothing);
  }
  // Level 1 with Z_RLE, and the "up" filter alone instead of libpng's adaptive choice: for a
  // 1080p frame of a 16k-grain bed 24 ms and 650 kB here, against 50 ms and 616 kB adaptive
  // and 280 ms with zlib's defaults.
  png_set_compression_level(png, 1);
  png_set_compression_strategy(png, Z_RLE);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_UP);
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.width),
               static_cast<png_uint_32>(image.height), 8, PNG_COLOR_TYPE_RGB, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_set_filler(png, 0, PNG_FILLER_AFTER);  // input rows are RGBA: drop the 4th byte
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return {};
}

}  // namespace

void writePng(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("cannot write " + path.string() + ": image has no pixels");
  }
  std::filesystem::path temp = path;
  temp += ".tmp" + std::to_string(::getpid());
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.rgba.data() + image.offset(0, y));
  }
  std::string error;
  {
    File file(std::fopen(temp.c_str(), "wb"));
    if (!file) throw std::runtime_error("cannot create " + temp.string());
    std::string libpng_message;
    error = encode(file.get(), nullptr, image, rows.data(), libpng_message);
    if (error.empty() && std::fflush(file.get()) != 0) error = "write failed (disk full?)";
  }
  if (!error.empty()) {
    std::filesystem::remove(temp);
    throw std::runtime_error("cannot write " + path.string() + ": " + error);
  }
  std::filesystem::rename(temp, path);
}

std::string encodePng(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::runtime_error("cannot encode a PNG: image has no pixels");
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(image.height));
  for (int y = 0; y < image.height; ++y) {
    rows[static_cast<std::size_t>(y)] =
        const_cast<png_bytep>(image.rgba.data() + image.offset(0, y));
  }
  std::string bytes, libpng_message;
  bytes.reserve(image.rgba.size() / 4);
  const std::string error = encode(nullptr, &bytes, image, rows.data(), libpng_message);
  if (!error.empty()) throw std::runtime_error("cannot encode a PNG: " + error);
  return bytes;
}

namespace {

// Reading in two setjmp-guarded steps, header then rows, so the row table can be allocated
// between them outside any frame that longjmp may skip.
struct PngReader {
  png_structp png = nullptr;
  png_infop info = nullptr;
  std::string error;
  ~PngReader() { png_destroy_read_struct(&png, &info, nullptr); }
};

bool readHeader(PngReader& r, std::FILE* file, int& width, int& height) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_init_io(r.png, file);
  png_read_info(r.png, r.info);
  // Whatever the file holds, hand back 8-bit RGBA.
  png_set_expand(r.png);
  png_set_strip_16(r.png);
  png_set_gray_to_rgb(r.png);
  png_set_add_alpha(r.png, 0xff, PNG_FILLER_AFTER);
  png_read_update_info(r.png, r.info);
  width = static_cast<int>(png_get_image_width(r.png, r.info));
  height = static_cast<int>(png_get_image_height(r.png, r.info));
  if (png_get_rowbytes(r.png, r.info) != static_cast<std::size_t>(width) * 4) {
    r.error = "unsupported pixel layout";
    return false;
  }
  return true;
}

bool readRows(PngReader& r, png_bytep* rows) {
  if (setjmp(png_jmpbuf(r.png))) return false;
  png_read_image(r.png, rows);
  return true;
}

std::string decode(std::FILE* file, Image& image) {
  PngReader r;
  r.png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &r.error, pngError, pngWarning);
  r.info = r.png != nullptr ? png_create_info_struct(r.png) : nullptr;
  if (r.info == nullptr) return "out of memory";
  int width = 0, height = 0;
  if (!readHeader(r, file, width, height)) return r.error.empty() ? "libpng error" : r.error;
  image = Image(width, height);
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) {
    rows[static_cast<std::size_t>(y)] = image.rgba.data() + image.offset(0, y);
  }
  if (!readRows(r, rows.data())) return r.error.empty() ? "libpng error" : r.error;
  return {};
}

}  // namespace

Image readPng(const std::filesystem::path& path) {
  File file(std::fopen(path.c_str(), "rb"));
  if (!file) throw InputError("cannot open " + path.string());
  Image image;
  const std::string error = decode(file.get(), image);
  if (!error.empty()) throw InputError("cannot read PNG " + path.string() + ": " + error);
  return image;
}

}  // namespace crater
