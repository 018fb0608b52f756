#include "golden/movie_probe.hpp"

#include <cstdio>

namespace crater::golden {

std::map<std::string, std::string> probe(const std::filesystem::path& movie) {
  const std::string command =
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,pix_fmt,width,height,nb_read_frames,duration,color_primaries,"
      "color_transfer,color_space -of default=noprint_wrappers=1 '" + movie.string() + "'";
  std::map<std::string, std::string> entries;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return entries;
  char line[256];
  while (std::fgets(line, sizeof line, pipe) != nullptr) {
    std::string text(line);
    while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
    const auto eq = text.find('=');
    if (eq != std::string::npos) entries[text.substr(0, eq)] = text.substr(eq + 1);
  }
  pclose(pipe);
  return entries;
}

}  // namespace crater::golden
