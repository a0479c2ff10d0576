#pragma once
// Scoring segmentation and tracking against a dataset's exact ground truth (Cretu et al. 2012, Tables
// II and III; docs/vision.md): pixel error E (eq. 1) of the proposed and the classical HSV
// segmentation, Hausdorff distance (eqs. 2-3) of the NG and the Chan-Vese contours, node order swaps,
// and the per-marker error only a simulator can measure. The library side of `softbench eval` and
// `softbench regress`; the results are plain numbers, the callers print or compare them.
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/core.hpp>

#include "dataset/dataset.h"
#include "vision/contour_tracker.h"
#include "vision/hsv_color.h"

namespace softbench::vision {

struct EvaluationOptions {
  ContourTrackerParams params;             // the NG tracker's; Chan-Vese runs with the same, method kChanVese
  std::optional<cv::Rect> hsv_rect;        // classical HSV rectangle; default: a square inside frame 0's mask
  int frames = 0;                          // evaluate only the first N frames; 0 = all
  std::filesystem::path track;             // evaluate this track.csv instead of running the NG tracker
  int contour_nodes = 0;                   // with `track`: nodes 0..K-1 are the contour nodes; 0 = find them
  bool chan_vese = true;                   // run the Chan-Vese baseline too
  std::filesystem::path overlay_dir;       // write every frame with its nodes drawn here; empty = none
  bool progress = true;                    // progress bar on a terminal (stderr)
};

// Hausdorff statistics of one tracker over the frames it did not lose, px.
struct TrackingScore {
  double hausdorff_sum = 0, hausdorff_max = 0, hausdorff_norm_sum = 0;
  long measured = 0;     // frames with a Hausdorff distance
  long lost = 0;         // frames the tracker lost
  long swap_frames = 0;  // frames with node order swaps (NG only)
  long swaps = 0;        // order swaps summed over frames (NG only)

  void AddHausdorff(double h, double diameter);
  double Mean() const { return measured ? hausdorff_sum / measured : NAN; }          // px
  double MeanNorm() const { return measured ? hausdorff_norm_sum / measured : NAN; }  // / object diameter
};

// One frame's scores (DatasetEvaluation::per_frame; `softbench eval --per-frame FILE`), for finding
// what limits the means: NaN where not measured.
struct FrameScore {
  int frame = 0;
  int exact_parts = 0;         // parts of the exact visible boundary
  int tracked_parts = 0;       // parts of the proposed segmentation (same size rule)
  double hausdorff_ng = NAN;   // px, as in TrackingScore
  double hausdorff_chan_vese = NAN;
  // Hausdorff between the proposed segmentation's boundary points (the NG's inputs: every part's
  // chain, as polygons) and the exact boundary: what segmentation alone leaves to any tracker.
  double hausdorff_segmentation = NAN;
  int swaps = 0;               // node order swaps (NG)
  double marker_mean = NAN;    // mean per-marker error of this frame, px
};

// Per-marker (or per-grid-point) error of the nodes paired with exact points on frame 0, px.
struct MarkerScore {
  int pairs = 0;                     // nodes paired with a marker
  double mean_px = NAN;              // over every node and frame
  double displacement_mean_px = NAN; // without each pair's frame-0 offset
  int window_frames = 0;             // frames in each drift window: 100, or half the frames when fewer
  double first_window_px = NAN;      // mean of the per-frame means of the first window_frames frames
  double last_window_px = NAN;       // ... of the last window_frames frames
};

struct DatasetEvaluation {
  dataset::DatasetInfo info;           // the dataset's dataset.json
  int frames = 0;                      // frames evaluated
  double e_proposed = NAN;             // E (eq. 1), GNG colour O_c segmentation
  double e_classical = NAN;            // E, classical HSV (rectangle colour)
  HsvColor color;                      // O_c
  HsvColor classical_color;            // the rectangle's mean colour
  cv::Rect hsv_rect;                   // the rectangle used
  HsvTolerance tolerance;              // segmentation tolerance used
  bool given_track = false;            // a track file was scored (no NG times)
  int nodes = 0;                       // tracked nodes
  int contour_nodes = 0;               // of which on the contour
  int overlay_contour_prefix = 0;      // contour nodes drawn as such on the overlay (0 = unknown)
  TrackingScore ng;                    // the NG tracker (or the given track)
  std::optional<TrackingScore> chan_vese;  // when run
  TrackerTimes ng_times;               // NG tracker's times (not for a given track)
  TrackerTimes chan_vese_times;        // Chan-Vese's times (when run)
  std::optional<MarkerScore> markers;  // rim markers (truth/markers.csv), when measurable
  std::optional<MarkerScore> grid;     // grid points (truth/grid.csv), when measurable
  dataset::Track track;                // the evaluated track, every frame evaluated
  std::vector<FrameScore> per_frame;   // every frame evaluated
  std::vector<std::string> warnings;   // e.g. "no marker on frame 0: per-marker error not measured"
};

// Runs the NG tracker (unless options.track is given), the classical HSV segmentation and, when asked,
// Chan-Vese over the first frames of dataset `root` and scores each frame against the exact mask,
// contour, markers and grid points. Throws InputError when `root` is not a dataset folder, when a
// ground-truth file, frame or mask is missing or malformed, or when the options do not fit the track.
DatasetEvaluation EvaluateDataset(const std::filesystem::path& root, const EvaluationOptions& options);

}  // namespace softbench::vision
