#include "render/movie_concat.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
}

#include <algorithm>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace crater {
namespace {

void check(int code, const std::string& what) {
  if (code >= 0) return;
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  throw std::runtime_error("FFmpeg: " + what + ": " + text);
}

struct Input {
  AVFormatContext* format = nullptr;
  ~Input() { avformat_close_input(&format); }
};

struct Output {
  AVFormatContext* format = nullptr;
  ~Output() {
    if (format == nullptr) return;
    if (format->pb != nullptr) avio_closep(&format->pb);
    avformat_free_context(format);
  }
};

struct Packet {
  AVPacket* packet = av_packet_alloc();
  ~Packet() { av_packet_free(&packet); }
};

}  // namespace

void concatenateMovies(const std::vector<std::filesystem::path>& segments,
                       const std::filesystem::path& out) {
  if (segments.empty()) throw std::logic_error("concatenateMovies: no segments");
  const std::filesystem::path part = out.string() + ".part";
  Output output;
  check(avformat_alloc_output_context2(&output.format, nullptr, "mp4", part.c_str()),
        "creating " + part.string());
  AVStream* stream = nullptr;
  Packet packet;
  if (packet.packet == nullptr) throw std::runtime_error("FFmpeg: out of memory");
  // Where the movie so far ends (presentation) and its last decoding time, in the output's
  // time base: the next segment starts at the end, later if its first (negative, B-frame)
  // decoding time would otherwise not follow the last one.
  std::int64_t end_pts = 0, last_dts = std::numeric_limits<std::int64_t>::min();
  for (const std::filesystem::path& segment : segments) {
    Input input;
    check(avformat_open_input(&input.format, segment.c_str(), nullptr, nullptr), "opening " + segment.string());
    check(avformat_find_stream_info(input.format, nullptr), "reading " + segment.string());
    if (input.format->nb_streams != 1) throw std::runtime_error(segment.string() + ": not a one-stream movie");
    AVStream* in_stream = input.format->streams[0];
    if (stream == nullptr) {
      stream = avformat_new_stream(output.format, nullptr);
      if (stream == nullptr) throw std::runtime_error("FFmpeg: out of memory");
      check(avcodec_parameters_copy(stream->codecpar, in_stream->codecpar), "copying stream parameters");
      stream->codecpar->codec_tag = 0;
      stream->time_base = in_stream->time_base;
      stream->avg_frame_rate = in_stream->avg_frame_rate;
      check(avio_open(&output.format->pb, part.c_str(), AVIO_FLAG_WRITE), "opening " + part.string());
      AVDictionary* options = nullptr;
      av_dict_set(&options, "movflags", "+faststart", 0);
      const int written = avformat_write_header(output.format, &options);
      av_dict_free(&options);
      check(written, "writing the header of " + part.string());
    }
    std::int64_t offset = 0;
    bool first = true;
    while (av_read_frame(input.format, packet.packet) >= 0) {
      AVPacket* p = packet.packet;
      av_packet_rescale_ts(p, in_stream->time_base, stream->time_base);
      if (first) {
        offset = end_pts;
        if (last_dts != std::numeric_limits<std::int64_t>::min() && p->dts != AV_NOPTS_VALUE) {
          offset = std::max(offset, last_dts + 1 - p->dts);
        }
        first = false;
      }
      if (p->pts != AV_NOPTS_VALUE) p->pts += offset;
      if (p->dts != AV_NOPTS_VALUE) p->dts += offset;
      end_pts = std::max(end_pts, (p->pts != AV_NOPTS_VALUE ? p->pts : p->dts) + p->duration);
      if (p->dts != AV_NOPTS_VALUE) last_dts = p->dts;
      p->stream_index = stream->index;
      p->pos = -1;
      check(av_interleaved_write_frame(output.format, p), "writing " + part.string());
    }
  }
  check(av_write_trailer(output.format), "finishing " + part.string());
  avio_closep(&output.format->pb);
  std::filesystem::rename(part, out);
}

}  // namespace crater
