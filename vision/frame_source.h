#pragma once
// Frames streamed one at a time from a softbench dataset folder (DIR/dataset.json + DIR/frames/),
// a folder of PNG/JPEG images (in natural order of their names: frame2 before frame10; DIR/frames/ is
// used when DIR holds no image), or a video file (FFmpeg, vision/video_decoder.h, run in a child
// process: vision/video_decoder_process.h). Only the current frame is held, so memory stays flat.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "vision/video_decoder.h"
#include "vision/video_decoder_process.h"

namespace softbench::vision {

enum class InputKind { kDataset, kImageFolder, kVideo };

// Frames a damaged video lost: `count` frames from frame `first` on (numbers of the video's own frame
// sequence, from its timestamps and declared frame count). count 0: frames were lost (a read error,
// undecodable packets) but neither the timestamps nor the container say how many.
struct FrameGap {
  int first = 0;
  int count = 0;
};

// "frames 10..14", "frame 7" or "an unknown number of frames", for messages.
std::string GapText(const FrameGap& gap);

// True when `a` sorts before `b` in natural order: digit runs compare as numbers ("f2" < "f10"),
// the rest byte by byte; equal numbers with more leading zeros sort first, so the order is total.
bool NaturalLess(const std::string& a, const std::string& b);

struct FrameSourceOptions {
  // Video only: go on past frames a damaged video lost (they are listed in gaps()) instead of
  // throwing InputError naming them.
  bool allow_gaps = false;
};

// Decodes one PNG or JPEG image held in memory (a whole file's bytes) into 8-bit BGR, grey and
// alpha images converted. `where` names it in errors. Throws InputError when the bytes are neither
// a PNG nor a JPEG, cannot be decoded (truncated, corrupt) or hold more than kMaxImagePixels pixels.
// FrameSource reads every image file through it.
cv::Mat DecodeImage(const std::string& bytes, const std::string& where);
inline constexpr int64_t kMaxImagePixels = 8192LL * 8192;  // dataset.json allows up to 8192x8192

class FrameSource {
 public:
  // Opens `input`. Throws InputError naming it when it does not exist, is an empty folder or a
  // folder without images, a dataset with an invalid dataset.json, or a file FFmpeg cannot open as a video.
  // A dataset whose frames/ holds more images than its dataset.json's frame_count is refused too
  // (they would be silently left out).
  explicit FrameSource(const std::filesystem::path& input, FrameSourceOptions options = {});

  // Reads the next frame as 8-bit BGR into `bgr`; returns false after the last frame. Throws
  // InputError naming the frame and file when a frame cannot be read or its size differs from the
  // first frame's ("frame 3 (.../000003.png): 320x200, expected 320x240 like frame 0"), or for a
  // dataset the size in its dataset.json. A video that skips frames (its timestamps jump, or it ends
  // before its declared frame count) throws InputError naming them, unless options.allow_gaps.
  bool Read(cv::Mat* bgr);

  // Video: frames lost so far (all of them once Read returned false). Empty for other inputs.
  const std::vector<FrameGap>& gaps() const { return gaps_; }
  // The number, in the input's own frame sequence, of the frame Read returned last: frames_read() - 1
  // unless a video lost frames before it.
  int source_frame() const { return source_frame_; }

  InputKind kind() const { return kind_; }
  int frame_count() const { return frame_count_; }  // -1 when unknown (some videos)
  int frames_read() const { return next_; }
  const std::filesystem::path& input() const { return input_; }
  const std::optional<dataset::DatasetInfo>& info() const { return info_; }  // datasets only

 private:
  void NoteGap(int first, int count, const std::string& why);

  std::filesystem::path input_;
  FrameSourceOptions options_;
  std::vector<FrameGap> gaps_;
  int source_frame_ = -1;
  bool ended_ = false;  // video: the end was reached (and its shortfall noted once)
  InputKind kind_ = InputKind::kImageFolder;
  std::optional<dataset::DatasetInfo> info_;
  std::vector<std::filesystem::path> files_;
  std::unique_ptr<VideoDecoderProcess> video_;
  int frame_count_ = -1;
  int next_ = 0;
  cv::Size size_;
};

}  // namespace softbench::vision
