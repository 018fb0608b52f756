// Joins complete MP4 segments of one encoding setting into one movie without decoding
// (packets are copied, timestamps shifted). A run's movie is written as a segment per
// checkpoint span, so a resumed run goes on with a new segment and the movie it ends with
// holds every frame once.
#pragma once

#include <filesystem>
#include <vector>

namespace crater {

/// Writes `out` (through out.part, renamed when whole) from `segments` in order. Throws
/// std::runtime_error naming the file on failure, leaving `out` as it was.
void concatenateMovies(const std::vector<std::filesystem::path>& segments,
                       const std::filesystem::path& out);

}  // namespace crater
