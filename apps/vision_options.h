#pragma once
// The tracker settings `track`, `eval` and `regress` share: the flags (or a suite file's "tracker"
// object, apps/regress_suite.h) and how they become vision::ContourTrackerParams.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "vision/contour_tracker.h"

namespace softbench::apps {

// How to segment and track; a negative number or an empty string keeps the library default.
struct VisionFlags {
  std::string roi;            // x,y,w,h
  std::string hsv_rect;       // x,y,w,h
  std::string tolerance;      // h,s,v
  std::string grid = "auto";  // auto, on, off
  double node_spacing = -1;   // contour px per node
  int max_nodes = -1;         // contour GNG node budget
  int motion_threshold = -1;  // grey levels
  int median = -1;            // median aperture, odd
  int restore = -1;           // rings of thresholded pixels restored after the median
  double arc_weight = -1;     // ordered-NG arc weight
  int ng_epochs = -1;         // batch-NG epochs per frame
  double shade_min_value = -1;  // shaded-face V floor (0 = off)
  int close = -1;              // --close: grid closing aperture (-1 = default: 7 on gridded objects)
  std::string node_order = "on";  // on: order-preserving assignment after each NG fit; off: NG only
  std::string project_nodes = "on";  // on: emitted contour nodes on the traced boundary; off: NG centroids
  double realign = -1;        // --realign: drift-correction tolerance, px (-1 = the tracker's default)
  uint64_t seed = 1;          // seed of the GNG and NG input sequences
};

// "a,b,c,d" -> `count` finite numbers, or InputError naming the flag and `meaning`.
std::vector<double> ParseNumbers(const std::string& flag, const std::string& text, size_t count,
                                 const char* meaning);
// "x,y,w,h" -> a rectangle with positive width and height, or InputError naming the flag.
cv::Rect ParseRect(const std::string& flag, const std::string& text);

// Tracker parameters from the flags and, for datasets, dataset.json (has_grid). Throws InputError on a
// malformed flag or invalid parameters.
vision::ContourTrackerParams MakeParams(const VisionFlags& f, const std::optional<dataset::DatasetInfo>& info);

// Says on stderr which of the flags the parameters made from them leave without effect (--close
// where no grid points are tracked), so that a user does not read a run as done with them.
void WarnAboutIgnoredFlags(const VisionFlags& f, const vision::ContourTrackerParams& params);

// The user's rectangle for the classical HSV baseline: --hsv-rect, else (datasets) a square inside the
// exact mask of frame 0, standing in for the user's selection. Throws InputError when there is neither.
cv::Rect HsvRectangle(const VisionFlags& f, const std::filesystem::path& dataset_root, bool is_dataset);

// Registers the VisionFlags options on a subcommand.
void AddVisionFlags(CLI::App* cmd, VisionFlags* f);

}  // namespace softbench::apps
