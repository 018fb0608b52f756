// An H.264 MP4 encoded frame by frame while a run goes (libx264 through libavcodec and
// libavformat, RGBA -> yuv420p by libswscale with BT.709 coefficients and colour tags).
// The file is written as <path>.part and renamed to <path> by finish(), which also writes
// the trailer: a movie that exists is a complete, playable movie.
#pragma once

#include <filesystem>
#include <memory>

#include "render/image.hpp"

namespace crater {

struct MovieSettings {
  int width = 1920;    ///< [px], even (yuv420p halves the chroma)
  int height = 1080;   ///< [px], even
  double fps = 30.0;   ///< playback frame rate [1/s]
  int crf = 20;        ///< x264 constant rate factor: 0 lossless .. 51 worst
  const char* preset = "veryfast";  ///< x264 speed/size trade-off
};

class MovieWriter {
 public:
  /// Opens the encoder and <path>.part. Throws InputError for odd sizes or a bad fps, and
  /// std::runtime_error when FFmpeg cannot open libx264 or the file.
  MovieWriter(const std::filesystem::path& path, const MovieSettings& settings);
  ~MovieWriter();  ///< finishes the movie if finish() was not called (errors swallowed)
  MovieWriter(const MovieWriter&) = delete;
  MovieWriter& operator=(const MovieWriter&) = delete;

  /// Encodes one frame (the image must have the movie's size).
  void addFrame(const Image& image);
  /// Flushes the encoder, writes the trailer, renames <path>.part to <path>. Idempotent.
  void finish();

  int framesWritten() const;
  /// Number of encoders opened in this process so far.
  static int encodersCreated();

 private:
  struct Codec;
  std::unique_ptr<Codec> codec_;
};

}  // namespace crater
