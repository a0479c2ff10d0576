#include "vision/video_decoder.h"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/dict.h>
#include <libavutil/pixdesc.h>
#include <libswscale/swscale.h>
}

#include "common/error.h"
#include "dataset/dataset.h"

namespace softbench::vision {
namespace {

std::string AvError(int code) {
  char text[AV_ERROR_MAX_STRING_SIZE] = {};
  av_strerror(code, text, sizeof text);
  return text;
}

// A packet that starts at an index entry (within a chunk header's few bytes: AVI's index points at
// the chunk's header, the packet at its data) takes that entry's timestamp.
void RestampFromIndex(const std::vector<std::pair<int64_t, int64_t>>& index, AVPacket* packet) {
  constexpr int64_t kMaxHeaderBytes = 16;
  if (index.empty() || packet->pos < 0) return;
  auto it = std::upper_bound(index.begin(), index.end(), std::pair<int64_t, int64_t>{packet->pos, INT64_MAX});
  if (it == index.begin()) return;
  --it;
  if (packet->pos - it->first > kMaxHeaderBytes) return;
  packet->pts = packet->dts = it->second;
}

}  // namespace

struct VideoDecoder::Av {
  AVFormatContext* format = nullptr;
  AVCodecContext* codec = nullptr;
  AVPacket* packet = nullptr;
  AVFrame* frame = nullptr;
  SwsContext* scaler = nullptr;
  int stream = -1;
  bool draining = false;  // end of file: the decoder is giving out the frames it still holds
  // The container's index of the stream (byte position -> timestamp), sorted by position.
  std::vector<std::pair<int64_t, int64_t>> index;

  ~Av() {
    sws_freeContext(scaler);
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&codec);
    avformat_close_input(&format);
  }
};

VideoDecoder::VideoDecoder(const std::filesystem::path& path) : av_(std::make_unique<Av>()), path_(path) {
  // Errors are reported here, naming the file and frame; FFmpeg's own log lines would only add noise.
  av_log_set_level(AV_LOG_QUIET);
  const std::string name = path.string();
  auto fail = [&](const std::string& why) { throw InputError(name + ": cannot open as a video (" + why + ")"); };
  int rc = avformat_open_input(&av_->format, name.c_str(), nullptr, nullptr);
  if (rc < 0) fail(AvError(rc));
  // The container's header says how large the frames are: refuse oversized ones here, in words. (The
  // probe below would refuse them too, but FFmpeg only says "Invalid argument" later.)
  for (unsigned i = 0; i < av_->format->nb_streams; ++i) {
    const AVCodecParameters& p = *av_->format->streams[i]->codecpar;
    if (p.codec_type == AVMEDIA_TYPE_VIDEO && int64_t{p.width} * p.height > kMaxVideoPixels) {
      fail("frames of " + std::to_string(p.width) + "x" + std::to_string(p.height) +
           " pixels, at most 4096x4096 pixels in all are read");
    }
  }
  // The stream probe decodes a few frames with decoders of its own: the same size cap for them.
  const unsigned streams = av_->format->nb_streams;
  std::vector<AVDictionary*> probe_options(streams, nullptr);
  for (AVDictionary*& options : probe_options) av_dict_set_int(&options, "max_pixels", kMaxVideoPixels, 0);
  rc = avformat_find_stream_info(av_->format, streams > 0 ? probe_options.data() : nullptr);
  for (AVDictionary*& options : probe_options) av_dict_free(&options);
  if (rc < 0) fail(AvError(rc));
  const AVCodec* decoder = nullptr;
  rc = av_find_best_stream(av_->format, AVMEDIA_TYPE_VIDEO, -1, -1, &decoder, 0);
  if (rc == AVERROR_DECODER_NOT_FOUND) fail("no decoder for its video codec");
  if (rc < 0) fail("no video stream");
  av_->stream = rc;
  const AVStream* stream = av_->format->streams[rc];
  av_->codec = avcodec_alloc_context3(decoder);
  if (av_->codec == nullptr) fail("out of memory");
  rc = avcodec_parameters_to_context(av_->codec, stream->codecpar);
  if (rc < 0) fail(AvError(rc));
  av_->codec->thread_count = 1;  // the same frames on every machine, whatever its core count
  // FFmpeg refuses larger frames before allocating them (a corrupt header can claim any size).
  av_->codec->max_pixels = kMaxVideoPixels;
  rc = avcodec_open2(av_->codec, decoder, nullptr);
  if (rc < 0) fail(AvError(rc));
  av_->packet = av_packet_alloc();
  av_->frame = av_frame_alloc();
  if (av_->packet == nullptr || av_->frame == nullptr) fail("out of memory");
  // The container's index says where each frame's packet lies: a demuxer that resyncs past damaged
  // bytes numbers the packets after it as if nothing were lost, the index does not.
  AVStream* indexed = av_->format->streams[av_->stream];
  for (int i = 0, n = avformat_index_get_entries_count(indexed); i < n; ++i) {
    const AVIndexEntry* e = avformat_index_get_entry(indexed, i);
    if (e != nullptr && e->pos >= 0) av_->index.emplace_back(e->pos, e->timestamp);
  }
  std::sort(av_->index.begin(), av_->index.end());
  // The container's claim, which a corrupt header can make anything: unknown unless sane.
  if (stream->nb_frames > 0 && stream->nb_frames <= dataset::kMaxFrameCount) {
    frame_count_ = static_cast<int>(stream->nb_frames);
  }
}

VideoDecoder::~VideoDecoder() = default;

bool VideoDecoder::Read(cv::Mat* bgr) {
  const std::string where = "frame " + std::to_string(frames_decoded_) + " (" + path_.string() + ")";
  auto fail = [&](const std::string& why) { throw InputError(where + ": cannot decode the video (" + why + ")"); };
  // Corrupt data is skipped rather than fatal, so the frames after it are read and the loss can be
  // reported by frame number; a decoder that only ever fails still ends (kMaxConsecutiveErrors).
  constexpr int kMaxConsecutiveErrors = 1000;
  int errors = 0;
  auto skip = [&](int rc) {
    ++skipped_packets_;
    if (++errors > kMaxConsecutiveErrors) fail(AvError(rc));
  };
  for (;;) {
    int rc = avcodec_receive_frame(av_->codec, av_->frame);
    if (rc == AVERROR_EOF) return false;
    if (rc == 0) break;
    if (rc != AVERROR(EAGAIN)) {
      skip(rc);  // this frame did not decode
      continue;
    }
    if (av_->draining) fail(AvError(rc));
    // The decoder wants more input: the next packet of our stream, or the end-of-stream flush.
    rc = av_read_frame(av_->format, av_->packet);
    if (rc < 0) {
      // The end of the file, or a read error (a cut or damaged file): either way nothing more comes.
      if (rc != AVERROR_EOF) damage_ = AvError(rc);
      av_->draining = true;
      rc = avcodec_send_packet(av_->codec, nullptr);
      if (rc < 0 && rc != AVERROR_EOF) fail(AvError(rc));
      continue;
    }
    if (av_->packet->stream_index == av_->stream) {
      RestampFromIndex(av_->index, av_->packet);
      rc = avcodec_send_packet(av_->codec, av_->packet);
    }
    av_packet_unref(av_->packet);
    if (rc < 0 && rc != AVERROR(EAGAIN)) skip(rc);  // a packet that does not decode
  }

  // The frame's place in the stream, from its timestamp: frame_index = (t - start) · rate.
  const AVFrame& f = *av_->frame;
  const AVStream* stream = av_->format->streams[av_->stream];
  const AVRational rate = stream->avg_frame_rate.num > 0 ? stream->avg_frame_rate : stream->r_frame_rate;
  frame_index_ = -1;
  if (f.best_effort_timestamp != AV_NOPTS_VALUE && rate.num > 0 && rate.den > 0 && stream->time_base.den > 0) {
    const int64_t start = stream->start_time != AV_NOPTS_VALUE ? stream->start_time : 0;
    const double index = double(f.best_effort_timestamp - start) * av_q2d(stream->time_base) * av_q2d(rate);
    if (std::isfinite(index) && index >= 0 && index < 1e9) frame_index_ = std::llround(index);
  }

  // Convert with the frame's own size and format (never the stream header's, which may disagree).
  const int64_t width = f.width, height = f.height;
  if (width <= 0 || height <= 0 || width * height > kMaxVideoPixels) {
    av_frame_unref(av_->frame);
    fail("frame of " + std::to_string(width) + "x" + std::to_string(height) +
         " pixels, expected 1 to 4096x4096 pixels in all");
  }
  const auto pixel_format = static_cast<AVPixelFormat>(f.format);
  const char* format_name = av_get_pix_fmt_name(pixel_format);
  av_->scaler = sws_getCachedContext(av_->scaler, f.width, f.height, pixel_format, f.width, f.height,
                                     AV_PIX_FMT_BGR24, SWS_BILINEAR, nullptr, nullptr, nullptr);
  if (av_->scaler == nullptr) {
    av_frame_unref(av_->frame);
    fail(std::string("pixel format ") + (format_name ? format_name : "unknown") + " cannot be converted");
  }
  // A new buffer every frame: callers may still hold the previous one.
  cv::Mat out(f.height, f.width, CV_8UC3);
  uint8_t* planes[4] = {out.data, nullptr, nullptr, nullptr};
  int strides[4] = {static_cast<int>(out.step[0]), 0, 0, 0};
  sws_scale(av_->scaler, f.data, f.linesize, 0, f.height, planes, strides);
  av_frame_unref(av_->frame);
  *bgr = out;
  ++frames_decoded_;
  return true;
}

}  // namespace softbench::vision
