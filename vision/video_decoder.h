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

#include "vision/video_stream_status.h"

namespace softbench::vision {

// Largest video frame accepted: 4096x4096 pixels in all (4K UHD fits).
inline constexpr int kMaxVideoPixels = 4096 * 4096;

class VideoDecoder : public VideoStreamStatus {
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
  // stream early (damage() holds the read error's text). FrameSource turns both into an error naming the lost frames.
  bool Read(cv::Mat* bgr);

 private:
  struct Av;  // FFmpeg state, kept out of this header
  std::unique_ptr<Av> av_;
  std::filesystem::path path_;
  int frames_decoded_ = 0;
};

}  // namespace softbench::vision
