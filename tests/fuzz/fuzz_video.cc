// libFuzzer target: a video file as tracking input (vision/frame_source.h FrameSource on a file that
// is not a folder, decoded by vision/video_decoder.h with FFmpeg in the child process of
// vision/video_decoder_process.h). The bytes go to a temporary file, as libavformat opens paths; up
// to four frames are read. FFmpeg runs in the decoder program, which is not built with libFuzzer's
// coverage: the fuzzer mutates blindly there and follows coverage in the reading side only.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/core.hpp>

#include "tests/fuzz/fuzz_support.h"
#include "vision/frame_source.h"

namespace {
std::string VideoPath() {
  static const std::string path = (std::filesystem::temp_directory_path() /
                                   ("softbench_fuzz_video_" + std::to_string(getpid()) + ".avi")).string();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  cv::setNumThreads(0);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  {
    std::ofstream out(VideoPath(), std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  }
  softbench::fuzz::AcceptsOrRejectsCleanly(VideoPath(), [&] {
    softbench::vision::FrameSource source(VideoPath());
    cv::Mat bgr;
    for (int i = 0; i < 4 && source.Read(&bgr); ++i) {
      if (bgr.type() != CV_8UC3) std::abort();
    }
  });
  std::filesystem::remove(VideoPath());
  return 0;
}
