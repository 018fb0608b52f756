#include "render/movie_writer.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/imgutils.h>
#include <libavutil/opt.h>
#include <libswscale/swscale.h>
}

#include <atomic>
#include <cmath>
#include <mutex>
#include <stdexcept>
#include <string>

#include "core/errors.hpp"

namespace crater {
namespace {

std::atomic<int> g_encoders_created{0};

std::string avError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

void check(int code, const char* what) {
  if (code < 0) throw std::runtime_error(std::string("FFmpeg: ") + what + ": " + avError(code));
}

}  // namespace

struct MovieWriter::Codec {
  std::filesystem::path path, part;
  AVFormatContext* format = nullptr;
  AVCodecContext* encoder = nullptr;
  AVStream* stream = nullptr;
  SwsContext* scaler = nullptr;
  AVFrame* frame = nullptr;
  AVPacket* packet = nullptr;
  int width = 0, height = 0;
  std::int64_t frames = 0;
  bool header_written = false, finished = false;

  ~Codec() {
    av_packet_free(&packet);
    av_frame_free(&frame);
    sws_freeContext(scaler);
    avcodec_free_context(&encoder);
    if (format != nullptr) {
      if (format->pb != nullptr) avio_closep(&format->pb);
      avformat_free_context(format);
    }
  }

  // Sends a frame (or nullptr to flush) and writes every packet the encoder gives back.
  void encode(AVFrame* input) {
    check(avcodec_send_frame(encoder, input), "sending a frame to libx264");
    for (;;) {
      const int got = avcodec_receive_packet(encoder, packet);
      if (got == AVERROR(EAGAIN) || got == AVERROR_EOF) return;
      check(got, "receiving a packet from libx264");
      // FFmpeg 5.1's libx264 wrapper leaves duration 0; without it the last frame has no
      // length and the movie comes out a frame short. One frame = 1 in the codec time base.
      if (packet->duration == 0) packet->duration = 1;
      av_packet_rescale_ts(packet, encoder->time_base, stream->time_base);
      packet->stream_index = stream->index;
      check(av_interleaved_write_frame(format, packet), "writing a packet");
    }
  }
};

MovieWriter::MovieWriter(const std::filesystem::path& path, const MovieSettings& settings)
    : codec_(std::make_unique<Codec>()) {
  if (settings.width < 2 || settings.height < 2 || settings.width % 2 != 0 ||
      settings.height % 2 != 0) {
    throw InputError("movie width and height must be even (H.264 yuv420p), got " +
                     std::to_string(settings.width) + "x" + std::to_string(settings.height));
  }
  if (!(settings.fps > 0.0 && settings.fps <= 1000.0)) {
    throw InputError("movie fps must be in (0, 1000], got " + std::to_string(settings.fps));
  }
  static std::once_flag quiet;
  std::call_once(quiet, [] { av_log_set_level(AV_LOG_ERROR); });  // x264 chatters otherwise

  Codec& c = *codec_;
  c.path = path;
  c.part = path;
  c.part += ".part";
  c.width = settings.width;
  c.height = settings.height;
  const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
  if (h264 == nullptr) throw std::runtime_error("FFmpeg was built without libx264");
  check(avformat_alloc_output_context2(&c.format, nullptr, "mp4", c.part.c_str()),
        "creating the MP4 container");
  c.stream = avformat_new_stream(c.format, nullptr);
  c.encoder = avcodec_alloc_context3(h264);
  if (c.stream == nullptr || c.encoder == nullptr) throw std::runtime_error("FFmpeg: out of memory");
  ++g_encoders_created;

  const AVRational rate = av_d2q(settings.fps, 100000);
  c.encoder->width = settings.width;
  c.encoder->height = settings.height;
  c.encoder->pix_fmt = AV_PIX_FMT_YUV420P;
  c.encoder->time_base = av_inv_q(rate);
  c.encoder->framerate = rate;
  c.encoder->gop_size = 2 * static_cast<int>(std::ceil(settings.fps));  // a key frame every 2 s
  c.encoder->color_primaries = AVCOL_PRI_BT709;
  c.encoder->color_trc = AVCOL_TRC_BT709;
  c.encoder->colorspace = AVCOL_SPC_BT709;
  c.encoder->color_range = AVCOL_RANGE_MPEG;
  if (c.format->oformat->flags & AVFMT_GLOBALHEADER) {
    c.encoder->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
  }
  av_opt_set(c.encoder->priv_data, "preset", settings.preset, 0);
  av_opt_set(c.encoder->priv_data, "crf", std::to_string(settings.crf).c_str(), 0);
  check(avcodec_open2(c.encoder, h264, nullptr), "opening libx264");
  check(avcodec_parameters_from_context(c.stream->codecpar, c.encoder), "stream parameters");
  c.stream->time_base = c.encoder->time_base;
  c.stream->avg_frame_rate = rate;

  c.frame = av_frame_alloc();
  c.packet = av_packet_alloc();
  if (c.frame == nullptr || c.packet == nullptr) throw std::runtime_error("FFmpeg: out of memory");
  c.frame->format = AV_PIX_FMT_YUV420P;
  c.frame->width = settings.width;
  c.frame->height = settings.height;
  check(av_frame_get_buffer(c.frame, 0), "allocating a frame");
  c.scaler = sws_getContext(settings.width, settings.height, AV_PIX_FMT_RGBA, settings.width,
                            settings.height, AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr,
                            nullptr);
  if (c.scaler == nullptr) throw std::runtime_error("FFmpeg: no RGBA to yuv420p converter");
  // BT.709 matrix into limited range, matching the colour tags (swscale defaults to BT.601).
  sws_setColorspaceDetails(c.scaler, sws_getCoefficients(SWS_CS_ITU709), 1,
                           sws_getCoefficients(SWS_CS_ITU709), 0, 0, 1 << 16, 1 << 16);

  check(avio_open(&c.format->pb, c.part.c_str(), AVIO_FLAG_WRITE),
        ("opening " + c.part.string()).c_str());
  AVDictionary* options = nullptr;
  av_dict_set(&options, "movflags", "+faststart", 0);  // index first: plays while loading
  const int written = avformat_write_header(c.format, &options);
  av_dict_free(&options);
  check(written, "writing the MP4 header");
  c.header_written = true;
}

MovieWriter::~MovieWriter() {
  try {
    finish();
  } catch (...) {
    // A destructor must not throw; the .part file stays behind to show the failure.
  }
}

void MovieWriter::addFrame(const Image& image) {
  Codec& c = *codec_;
  if (c.finished) throw std::logic_error("MovieWriter::addFrame after finish");
  if (image.width != c.width || image.height != c.height) {
    throw std::runtime_error("movie frame is " + std::to_string(image.width) + "x" +
                             std::to_string(image.height) + ", the movie " +
                             std::to_string(c.width) + "x" + std::to_string(c.height));
  }
  check(av_frame_make_writable(c.frame), "making a frame writable");
  const std::uint8_t* source[1] = {image.rgba.data()};
  const int stride[1] = {image.width * 4};
  sws_scale(c.scaler, source, stride, 0, image.height, c.frame->data, c.frame->linesize);
  c.frame->pts = c.frames++;
  c.encode(c.frame);
}

void MovieWriter::finish() {
  Codec& c = *codec_;
  if (c.finished) return;
  c.finished = true;
  c.encode(nullptr);
  check(av_write_trailer(c.format), "writing the MP4 trailer");
  avio_closep(&c.format->pb);
  std::filesystem::rename(c.part, c.path);
}

int MovieWriter::framesWritten() const { return static_cast<int>(codec_->frames); }

int MovieWriter::encodersCreated() { return g_encoders_created.load(); }

}  // namespace crater
