#pragma once
// Video files decoded frame by frame with FFmpeg's libavformat/libavcodec/libswscale directly.
// Why not cv::VideoCapture: OpenCV 4.6's FFmpeg wrapper reads past a frame buffer on some corrupt
// MPEG-4 streams (heap overflow found by tests/fuzz/fuzz_video; reproducer in
// tests/fuzz/third_party/). Here every decoded frame's size and pixel format are checked before it
// is converted into a buffer this class allocates, and decoding is single-threaded (deterministic).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <opencv2/core.hpp>

namespace softbench::vision {

// Largest video frame accepted: 4096x4096 pixels in all (4K UHD fits).
inline constexpr int kMaxVideoPixels = 4096 * 4096;

class VideoDecoder {
 public:
  // Opens `path` and its best video stream. Throws InputError naming the file when it cannot be
  // opened as a video, holds no video stream, declares frames over kMaxVideoPixels, or its codec has
  // no decoder here. Sets FFmpeg's process-wide log level to quiet: errors come back as InputError.
  explicit VideoDecoder(const std::filesystem::path& path);
  ~VideoDecoder();
  VideoDecoder(const VideoDecoder&) = delete;
  VideoDecoder& operator=(const VideoDecoder&) = delete;

  // Decodes the next frame into `bgr` (8-bit BGR); false after the last one. Throws InputError naming
  // the file and the frame when a frame's size is out of range or its pixels cannot be converted. A
  // damaged stream is read as far as it goes: packets that do not decode are skipped (counted in
  // skipped_packets(); their frames show as a jump in frame_index()), and a read error ends the
  // stream early (said in damage()). FrameSource turns both into an error naming the lost frames.
  bool Read(cv::Mat* bgr);

  // Why the stream ended before the end of the file ("" when it did not): the read error's text.
  const std::string& damage() const { return damage_; }
  // Packets of the video stream the decoder refused (corrupt data).
  int skipped_packets() const { return skipped_packets_; }

  // The container's frame count; -1 when it does not say or says something absurd.
  int frame_count() const { return frame_count_; }
  // Where the frame Read returned last sits in the stream, in frames from its start (its timestamp
  // times the frame rate); -1 when the stream gives no timestamp or rate. A jump says frames were lost.
  int64_t frame_index() const { return frame_index_; }

 private:
  struct Av;  // FFmpeg state, kept out of this header
  std::unique_ptr<Av> av_;
  std::filesystem::path path_;
  int frame_count_ = -1;
  int frames_decoded_ = 0;
  int64_t frame_index_ = -1;
  std::string damage_;
  int skipped_packets_ = 0;
};

}  // namespace softbench::vision
