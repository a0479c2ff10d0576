#pragma once
// A real recording made into a dataset (`softbench import`, docs/dataset.md "Importing a recording"):
// the frames of a video or an image folder (read by FrameSource, so in natural order and with a
// damaged video's lost frames named) written as frames/NNNNNN.png, the recorded sensor CSV as
// sensors.csv, and a dataset.json with has_truth = false; plus the manifest of every file.
#include <filesystem>
#include <string>
#include <vector>

#include "vision/frame_source.h"

namespace softbench::vision {

struct ImportOptions {
  std::filesystem::path input;    // a video file or a folder of PNG/JPEG frames
  std::filesystem::path sensors;  // the recorded sensor CSV, one row per frame of the input
  double fps = 0;                 // camera frames per second, finite and > 0
  std::filesystem::path out;      // the dataset folder to write (absent or empty unless `force`)
  std::string object;             // dataset.json object; "" = the input's name without extension
  bool allow_gaps = false;        // video: leave out the frames it lost and their sensor rows
  bool force = false;             // replace a non-empty `out`
};

struct ImportSummary {
  int frames = 0;               // frames written
  int width = 0, height = 0;    // frame size, px
  std::vector<FrameGap> gaps;   // frames a damaged video lost (only with allow_gaps)
};

// Writes the dataset through a hidden staging folder renamed into place at the end. Throws
// InputError when the input or the CSV cannot be read, the CSV has another number of rows than the
// input has frames ("s.csv has 31 rows, clip.avi has 30 frames"), the video lost frames and
// !allow_gaps, or `out` cannot be written.
ImportSummary ImportRecording(const ImportOptions& options);

}  // namespace softbench::vision
