#pragma once
// A video decoded in a child process: softbench-video-decoder (vision/video_decoder_main.cc) runs
// vision/video_decoder.h on the file and sends its frames back through a pipe. Why: FFmpeg 5.1's
// MPEG-4 Part 2 decoder corrupts the heap on some damaged streams (tests/fuzz/README.md) and no check
// before decoding can tell; in a child process that kills the child only, and the frames it lost are
// reported like any other damage instead of the tracker crashing later or going on with a bad heap.
// The child also decodes the next frame while the caller works on this one.
#include <sys/types.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <string>

#include <opencv2/core.hpp>

#include "vision/video_stream_status.h"

namespace softbench::vision {

// The decoder program: $SOFTBENCH_VIDEO_DECODER when set, else softbench-video-decoder beside the
// running program, else the one in the build tree this library was built in.
std::filesystem::path VideoDecoderProgram();

// How long the decoder may go without sending a byte before it counts as hung and is killed.
inline constexpr std::chrono::seconds kDecoderStallLimit{30};

class VideoDecoderProcess : public VideoStreamStatus {
 public:
  // Starts the decoder on `path` and waits until it has opened the video. Throws InputError naming
  // the file when the decoder program cannot be run, the file cannot be opened as a video (the
  // decoder's own message: VideoDecoder's constructor), or the decoder dies or stalls first.
  explicit VideoDecoderProcess(const std::filesystem::path& path,
                               std::chrono::milliseconds stall_limit = kDecoderStallLimit);
  ~VideoDecoderProcess();  // stops the decoder if it is still running
  VideoDecoderProcess(const VideoDecoderProcess&) = delete;
  VideoDecoderProcess& operator=(const VideoDecoderProcess&) = delete;

  // As VideoDecoder::Read: the next frame as 8-bit BGR, false after the last. Throws the decoder's
  // InputError for a frame it refused. A decoder that crashes, stalls or sends a malformed record
  // ends the stream: Read returns false and damage() says what happened, so the frames lost are
  // reported like a read error's.
  bool Read(cv::Mat* bgr);

 private:
  // The running decoder and the read end of its pipe; killed and reaped when destroyed, so a
  // constructor that throws leaves no process behind.
  struct Child {
    pid_t pid = -1;
    int fd = -1;
    bool exited_cleanly = false;  // after Reap: the decoder exited with status 0
    ~Child() { Kill(); }
    void Kill();
    std::string Reap();  // waits for the decoder; how it ended ("was killed by signal 6 (Aborted)")
  };

  // Reads exactly `size` bytes; false when the decoder ended, stalled or broke the pipe first (then
  // the decoder is reaped and `why_` says how it ended).
  bool ReadExactly(void* bytes, size_t size);
  // Reads a text payload (kEnd, kError); false as ReadExactly, or for a payload over the cap.
  bool ReadText(uint32_t size, std::string* text);
  // Ends the stream because the decoder failed: kills it, and damage() says what happened.
  bool BreakOff(const std::string& why);

  std::filesystem::path path_;
  std::chrono::milliseconds stall_limit_;
  Child child_;
  bool ended_ = false;
  std::string why_;  // set by ReadExactly and ReadText when they fail
};

}  // namespace softbench::vision
