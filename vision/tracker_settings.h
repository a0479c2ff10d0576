#pragma once
// The tracker settings `track`, `eval` and `regress` share, as a user gives them, and how they become
// ContourTrackerParams. ForEachSetting lists each setting once; the command-line flags
// (apps/vision_options.cc) and the JSON form (a suite file's "tracker" object) are both made from it.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "common/json_fields.h"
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

  // Throws InputError "SOURCE: tracker: ..." when the settings do not make valid parameters.
  void Validate(const std::string& source) const;
};

inline constexpr SettingRange kSeedRange{0, 9007199254740992.0};  // 2^53: exact in a JSON reader's double

// Calls `visit` once per setting of `s` (a TrackerSettings, const or not), with its name (the JSON
// key; the flag is "--" and the name with '-' for '_'), the member, its accepted values and what it does:
//   visit.Text(name, std::string&, help)        free text, parsed by MakeParams
//   visit.Choice(name, std::string&, {values}, help)
//   visit.Number(name, std::optional<double>&, SettingRange, help)
//   visit.Integer(name, std::optional<int>&, SettingRange, help)
//   visit.Seed(name, uint64_t&, help)
template <typename Settings, typename Visitor>
void ForEachSetting(Settings& s, Visitor&& visit) {
  visit.Text("roi", s.roi, "Region of interest x,y,w,h (px) for the first-frame colour clustering");
  visit.Text("hsv_rect", s.hsv_rect,
             "Rectangle x,y,w,h inside the object whose mean colour the classical HSV method uses "
             "(default on datasets: a square inside the exact mask of frame 0)");
  visit.Text("tolerance", s.tolerance,
             "HSV tolerance half-widths h,s,v in [0,1] (default 0.06,0.40,0.30; the paper used 0.09,0.09,0.02)");
  visit.Choice("grid", s.grid, {"auto", "on", "off"}, "Track grid points too: auto (dataset.json has_grid), on, off");
  visit.Number("node_spacing", s.node_spacing, kNodeSpacingRange,
               "Contour px per node of the contour GNG (default 5; 0 = always --max-nodes)");
  visit.Integer("max_nodes", s.max_nodes, kMaxNodesRange, "Node budget of the contour GNG (default 200)");
  visit.Integer("motion_threshold", s.motion_threshold, kMotionThresholdRange,
                "Grey levels a pixel must change by to count as motion (default 8)");
  visit.Integer("median", s.median, kMedianRange, "Median filter aperture, odd (default 5)");
  visit.Integer("restore", s.restore, kRestoreRange,
                "After the median, thresholded pixels within this many px of its output come back (the corners "
                "it rounds off; default 1; 0 = off)");
  visit.Number("arc_weight", s.arc_weight, kArcWeightRange,
               "Ordered NG: weight of the arc-length coordinates (default 0.25; 0 = plain 2-D NG)");
  visit.Integer("ng_epochs", s.ng_epochs, kNgEpochsRange, "Batch neural-gas epochs per tracked frame (default 5)");
  visit.Number("shade_min_value", s.shade_min_value, kShadeMinValueRange,
               "Shaded faces: pixels of O_c's hue and saturation (within 0.1) count as object down to this V "
               "(default 0.1; 0 = off: the tolerance box only)");
  visit.Integer("close", s.close, kCloseRange,
                "Gridded objects: aperture of the morphological closing that bridges the grid lines before the "
                "median (default 7; 0 = off)");
  visit.Choice("node_order", s.node_order, {"on", "off"},
               "on: after each NG fit, an order-preserving assignment to the parts' boundaries keeps node order by "
               "construction; off: the NG's positions as they are");
  visit.Choice("project_nodes", s.project_nodes, {"on", "off"},
               "on: each emitted contour node is the NG node moved onto its nearest point of the traced boundary "
               "(the NG keeps its own nodes); off: the NG's nodes as they are");
  visit.Number("realign", s.realign, kRealignRange,
               "Drift correction: on a frame whose traced boundary lies within this many px of the first frame's "
               "everywhere, the nodes go back to their first-frame places (default 1; 0 = off)");
  visit.Seed("seed", s.seed, "Seed of the GNG and NG input sequences");
}

// The settings of a JSON object keyed by the settings' names (a suite's "tracker"), checked as the
// flags are and validated; unknown keys are refused. ToJson writes the settings given (ranges and
// choices as read back by FromJson).
TrackerSettings TrackerSettingsFromJson(const JsonFields& object);
nlohmann::json TrackerSettingsToJson(const TrackerSettings& settings);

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
