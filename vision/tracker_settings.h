#pragma once
// The tracker settings `track`, `eval` and `regress` share, as a user gives them (the flags of
// apps/vision_options.h, or a suite file's "tracker" object, experiments/regress_suite.h), and how they
// become ContourTrackerParams.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "vision/contour_tracker.h"

namespace softbench::vision {

// Accepted range of each numeric tracker setting, for the flags and a suite's "tracker" object alike.
struct SettingRange {
  double min;
  double max;
};
inline constexpr SettingRange kNodeSpacingRange{0, 1e4};
inline constexpr SettingRange kMaxNodesRange{3, 100000};
inline constexpr SettingRange kMotionThresholdRange{0, 255};
inline constexpr SettingRange kMedianRange{1, 99};
inline constexpr SettingRange kRestoreRange{0, 99};
inline constexpr SettingRange kArcWeightRange{0, 1e3};
inline constexpr SettingRange kNgEpochsRange{1, 100000};
inline constexpr SettingRange kShadeMinValueRange{0, 1};
inline constexpr SettingRange kCloseRange{0, 99};
inline constexpr SettingRange kRealignRange{0, 1e3};

// How to segment and track; a setting not given (nullopt) or an empty string keeps the library default.
struct TrackerSettings {
  std::string roi;            // x,y,w,h
  std::string hsv_rect;       // x,y,w,h
  std::string tolerance;      // h,s,v
  std::string grid = "auto";  // auto, on, off
  std::optional<double> node_spacing;  // contour px per node
  std::optional<int> max_nodes;        // contour GNG node budget
  std::optional<int> motion_threshold;  // grey levels
  std::optional<int> median;            // median aperture, odd
  std::optional<int> restore;           // rings of thresholded pixels restored after the median
  std::optional<double> arc_weight;     // ordered-NG arc weight
  std::optional<int> ng_epochs;         // batch-NG epochs per frame
  std::optional<double> shade_min_value;  // shaded-face V floor (0 = off)
  std::optional<int> close;             // grid closing aperture (default 7 on gridded objects)
  std::string node_order = "on";  // on: order-preserving assignment after each NG fit; off: NG only
  std::string project_nodes = "on";  // on: emitted contour nodes on the traced boundary; off: NG centroids
  std::optional<double> realign;  // drift-correction tolerance, px
  uint64_t seed = 1;              // seed of the GNG and NG input sequences
};

// "a,b,c,d" -> `count` finite numbers, or InputError naming the flag and `meaning`.
std::vector<double> ParseNumbers(const std::string& flag, const std::string& text, size_t count,
                                 const char* meaning);
// "x,y,w,h" -> a rectangle with positive width and height, or InputError naming the flag.
cv::Rect ParseRect(const std::string& flag, const std::string& text);

// Tracker parameters from the flags and, for datasets, dataset.json (has_grid). Throws InputError on a
// malformed flag or invalid parameters.
ContourTrackerParams MakeParams(const TrackerSettings& f, const std::optional<dataset::DatasetInfo>& info);

// The settings the parameters made from them leave without effect (--close where no grid points are
// tracked), as warnings for the user, so that a run is not read as done with them.
std::vector<std::string> IgnoredSettings(const TrackerSettings& f, const ContourTrackerParams& params);

// The user's rectangle for the classical HSV baseline: --hsv-rect, else (datasets) a square inside the
// exact mask of frame 0, standing in for the user's selection. Throws InputError when there is neither.
cv::Rect HsvRectangle(const TrackerSettings& f, const std::filesystem::path& dataset_root, bool is_dataset);

}  // namespace softbench::vision
