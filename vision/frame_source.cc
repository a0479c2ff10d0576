#include "vision/frame_source.h"

#include <algorithm>
#include <cctype>
#include <utility>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/atomic_output.h"
#include "common/error.h"

namespace softbench::vision {
namespace fs = std::filesystem;
namespace {

bool IsImageFile(const fs::path& p) {
  std::string ext = p.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".png" || ext == ".jpg" || ext == ".jpeg";
}

// Cameras and tools name frames frame1.png … frame10.png as often as frame0001.png: natural order
// keeps both in sequence (a plain sort tracks frame10 right after frame1).
std::vector<fs::path> ListImages(const fs::path& dir) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && IsImageFile(e.path())) files.push_back(e.path());
  std::sort(files.begin(), files.end(), [](const fs::path& a, const fs::path& b) {
    return NaturalLess(a.filename().string(), b.filename().string());
  });
  return files;
}

std::string SizeText(const cv::Size& s) { return std::to_string(s.width) + "x" + std::to_string(s.height); }

int64_t BigEndian(const std::string& b, size_t at, int bytes) {
  int64_t v = 0;
  for (int i = 0; i < bytes; ++i) v = (v << 8) | static_cast<unsigned char>(b[at + i]);
  return v;
}

// Width and height from the header, before anything is allocated: the PNG IHDR chunk, or the first
// JPEG start-of-frame marker. {0, 0} when the header does not say (the decoder then rejects the file).
std::pair<int64_t, int64_t> HeaderSize(const std::string& b, bool png) {
  if (png) return b.size() >= 24 ? std::pair{BigEndian(b, 16, 4), BigEndian(b, 20, 4)} : std::pair<int64_t, int64_t>{};
  for (size_t at = 2; at + 9 <= b.size();) {
    if (static_cast<unsigned char>(b[at]) != 0xFF) return {};
    const int marker = static_cast<unsigned char>(b[at + 1]);
    if (marker == 0xFF) {  // fill byte
      ++at;
      continue;
    }
    const bool sof = marker >= 0xC0 && marker <= 0xCF && marker != 0xC4 && marker != 0xC8 && marker != 0xCC;
    if (sof) return {BigEndian(b, at + 7, 2), BigEndian(b, at + 5, 2)};
    at += 2 + static_cast<size_t>(BigEndian(b, at + 2, 2));
  }
  return {};
}

}  // namespace

bool NaturalLess(const std::string& a, const std::string& b) {
  auto digit = [](char c) { return c >= '0' && c <= '9'; };
  size_t i = 0, j = 0;
  int zeros_order = 0;  // tie-break: more leading zeros first, decided at the first difference
  while (i < a.size() && j < b.size()) {
    if (digit(a[i]) && digit(b[j])) {
      // Compare the digit runs as numbers: skip leading zeros, then longer is larger, then digit by digit.
      size_t za = i, zb = j;
      while (za < a.size() && a[za] == '0') ++za;
      while (zb < b.size() && b[zb] == '0') ++zb;
      size_t ea = za, eb = zb;
      while (ea < a.size() && digit(a[ea])) ++ea;
      while (eb < b.size() && digit(b[eb])) ++eb;
      if (ea - za != eb - zb) return ea - za < eb - zb;
      const int c = a.compare(za, ea - za, b, zb, eb - zb);
      if (c != 0) return c < 0;
      if (zeros_order == 0 && za - i != zb - j) zeros_order = za - i > zb - j ? -1 : 1;
      i = ea;
      j = eb;
    } else {
      if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
      ++i;
      ++j;
    }
  }
  if (i < a.size() || j < b.size()) return j < b.size();  // the shorter rest sorts first
  return zeros_order < 0;
}

std::string GapText(const FrameGap& gap) {
  if (gap.count == 0) return "an unknown number of frames";
  if (gap.count == 1) return "frame " + std::to_string(gap.first);
  return "frames " + std::to_string(gap.first) + ".." + std::to_string(gap.first + gap.count - 1);
}

cv::Mat DecodeImage(const std::string& bytes, const std::string& where) {
  // Only what FrameSource lists (PNG, JPEG): other formats OpenCV would sniff are not inputs.
  const bool png = bytes.compare(0, 8, "\x89PNG\r\n\x1a\n") == 0;
  const bool jpeg = bytes.size() >= 3 && bytes.compare(0, 3, "\xFF\xD8\xFF") == 0;
  if (!png && !jpeg) throw InputError(where + ": cannot read the image (not a PNG or JPEG file)");
  const auto [width, height] = HeaderSize(bytes, png);
  // Each side first, so the product cannot overflow (a PNG header may say 4294967295 x 4294967295).
  if (width > kMaxImagePixels || height > kMaxImagePixels || width * height > kMaxImagePixels) {
    throw InputError(where + ": image of " + std::to_string(width) + "x" + std::to_string(height) +
                     " pixels, expected at most 8192x8192 pixels in all");
  }
  const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8U, const_cast<char*>(bytes.data()));
  cv::Mat bgr;
  try {
    bgr = cv::imdecode(raw, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    throw InputError(where + ": cannot read the image (" + e.msg + ")");
  }
  if (bgr.empty()) throw InputError(where + ": cannot read the image (corrupt or truncated PNG/JPEG)");
  return bgr;
}

FrameSource::FrameSource(const fs::path& input, FrameSourceOptions options) : input_(input), options_(options) {
  std::error_code ec;
  if (!fs::exists(input, ec)) throw InputError(input.string() + ": no such file or folder");
  if (fs::is_directory(input, ec)) {
    const dataset::DatasetPaths paths{input};
    if (fs::exists(paths.Info())) {
      // A softbench dataset: frames 0..frame_count-1 as named by the format.
      kind_ = InputKind::kDataset;
      info_ = dataset::ReadInfo(paths.Info());
      frame_count_ = info_->frame_count;
      for (int i = 0; i < frame_count_; ++i) files_.push_back(paths.Frame(i));
      // Frames beyond frame_count would be left out without a word.
      if (fs::is_directory(input / "frames", ec)) {
        const size_t images = ListImages(input / "frames").size();
        if (images > files_.size()) {
          throw InputError((input / "frames").string() + ": holds " + std::to_string(images) +
                           " images, but " + paths.Info().string() + " says frame_count = " +
                           std::to_string(frame_count_));
        }
      }
      return;
    }
    kind_ = InputKind::kImageFolder;
    files_ = ListImages(input);
    if (files_.empty() && fs::is_directory(input / "frames")) files_ = ListImages(input / "frames");
    if (files_.empty()) throw InputError(input.string() + ": folder holds no PNG or JPEG images");
    frame_count_ = static_cast<int>(files_.size());
    return;
  }
  // A device or a FIFO would be decoded as an endless stream.
  if (!fs::is_regular_file(input, ec)) {
    throw InputError(input.string() + ": not a regular file (a device, pipe or socket), expected a video file, "
                     "an image folder or a dataset");
  }
  kind_ = InputKind::kVideo;
  video_ = std::make_unique<VideoDecoderProcess>(input);
  frame_count_ = video_->frame_count();
}

bool FrameSource::Read(cv::Mat* bgr) {
  std::string where;
  if (kind_ == InputKind::kVideo) {
    if (ended_ || !video_->Read(bgr)) {
      if (next_ == 0) throw InputError(input_.string() + ": no frame could be read from the video");
      // A cut file ends early: the container still declares how many frames it had. Without that
      // count, a read error or refused packets still say that frames were lost, if not how many.
      const int seen = source_frame_ + 1;
      if (!std::exchange(ended_, true)) {
        const std::string error = video_->damage().empty() ? "" : " (" + video_->damage() + ")";
        if (frame_count_ > seen) {
          NoteGap(seen, frame_count_ - seen,
                  "the video ends after frame " + std::to_string(seen - 1) + " but declares " +
                      std::to_string(frame_count_) + " frames" + error);
        } else if (!error.empty()) {
          NoteGap(seen, 0, "the stream breaks off after frame " + std::to_string(seen - 1) + error);
        } else if (gaps_.empty() && video_->skipped_packets() > 0) {
          NoteGap(seen, 0, std::to_string(video_->skipped_packets()) + " packet(s) could not be decoded");
        }
      }
      return false;
    }
    // Timestamps that jump say frames were lost in between (a damaged stream the demuxer skipped).
    const int64_t index = video_->frame_index();
    const int expected = source_frame_ + 1;
    if (index > expected && index <= dataset::kMaxFrameCount) {
      NoteGap(expected, static_cast<int>(index - expected),
              "decoding jumped from frame " + std::to_string(expected - 1) + " to frame " + std::to_string(index));
      source_frame_ = static_cast<int>(index);
    } else {
      source_frame_ = expected;
    }
    where = "frame " + std::to_string(next_) + " (" + input_.string() + ")";
  } else {
    if (next_ >= static_cast<int>(files_.size())) return false;
    const fs::path& file = files_[next_];
    where = "frame " + std::to_string(next_) + " (" + file.string() + ")";
    std::string bytes;
    try {
      bytes = ReadFile(file);
    } catch (const InputError&) {
      throw InputError(where + ": cannot read the image (missing or unreadable file)");
    }
    *bgr = DecodeImage(bytes, where);
    source_frame_ = next_;
  }
  // 8-bit BGR, as every vision function expects.
  if (bgr->depth() != CV_8U) {
    cv::Mat tmp;
    bgr->convertTo(tmp, CV_8U);
    *bgr = tmp;
  }
  if (bgr->channels() == 1) cv::cvtColor(*bgr, *bgr, cv::COLOR_GRAY2BGR);
  if (bgr->channels() == 4) cv::cvtColor(*bgr, *bgr, cv::COLOR_BGRA2BGR);
  if (next_ == 0 && info_ && bgr->size() != cv::Size(info_->width, info_->height)) {
    // A dataset's frames must be the size its dataset.json states (camera intrinsics refer to it).
    throw InputError(where + ": " + SizeText(bgr->size()) + ", expected " + std::to_string(info_->width) + "x" +
                     std::to_string(info_->height) + " as dataset.json states");
  }
  if (next_ == 0) {
    size_ = bgr->size();
  } else if (bgr->size() != size_) {
    throw InputError(where + ": " + SizeText(bgr->size()) + ", expected " + SizeText(size_) + " like frame 0");
  }
  ++next_;
  return true;
}

void FrameSource::NoteGap(int first, int count, const std::string& why) {
  const FrameGap gap{first, count};
  if (!options_.allow_gaps) {
    throw InputError(input_.string() + ": damaged video, " + GapText(gap) + " missing (" + why +
                     "); --allow-gaps goes on with the frames that remain");
  }
  gaps_.push_back(gap);
}

}  // namespace softbench::vision
