// What ffprobe says of a movie, for the tests that check the movies Crater writes.
#pragma once

#include <filesystem>
#include <map>
#include <string>

namespace crater::golden {

/// ffprobe's stream entries for the first video stream (codec_name, pix_fmt, width,
/// height, nb_read_frames, duration, colour tags), as key -> value; empty if unreadable.
std::map<std::string, std::string> probe(const std::filesystem::path& movie);

}  // namespace crater::golden
