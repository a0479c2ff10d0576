#pragma once
// Physical sanity checks of a simulated dataset against its own exact truth: does the object really
// deform, do the sensors behave like the hand's, does the truth agree with the frames. These are the
// figures issue 2 asks for; `softbench check DATASET` prints them and tests assert them.
#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace softbench::dataset {

struct TruthReport {
  int frames = 0;
  double rest_width_px = 0;            // smaller side of the rest silhouette's bounding box
  double max_deformation_px = 0;       // max over frames of Hausdorff(silhouette contour, rest contour)
  double max_deformation_frac = 0;     // the same over the rest width
  double final_deformation_frac = 0;   // at the last frame with all fingers open after a squeeze
  double max_occlusion_frac = 0;       // max over frames of hidden/silhouette object pixels
  int max_occlusion_frame = 0;
  // The Spearman figures are NaN (JSON null, "n/a") where not measured: fewer than 3 frames, no
  // closing of 5, or a constant series.
  std::array<double, 3> strain_force_correlation{};  // Spearman, strain counts vs true tip force,
                                                     // over closing frames with contact
  std::array<int, 3> strain_reversals{};             // closing steps where the tip force rose by 10 %
                                                     // but strain fell by more than 4 noise sigma
  std::array<int, 3> contact_frames{};               // closing frames (motor advancing) with tip
                                                     // force > 0.05 N
  std::array<double, 3> coupled_strain_force_correlation{};  // the same Spearman over those frames
  std::array<int, 3> coupled_contact_frames{};                // before the TorqueSwitch broke away
  std::array<double, 3> loading_correlation_min{};   // the lowest Spearman of one closing alone,
                                                     // from first contact to its peak force
  std::array<int, 3> loadings{};                     // closings with >= 5 frames up to their peak
  double encoder_max_error_counts = 0;   // |counts − ratio·angle·counts_per_rad| on coupled frames
  int breakaway_frames = 0;              // frames after a TorqueSwitch breakaway
  double breakaway_proximal_drift_rad = 0;  // max proximal change while broken away, from the angle
                                            // at the first broken-away frame of each breakaway
  double breakaway_distal_gain_rad = 0;     // max distal gain while broken away
  double mask_color_agreement = 0;       // fraction of mask pixels whose frame colour matches the
                                         // object's (hue within 20°, or dark grid ink on a grid)
  int visible_marker_samples = 0;        // visible marker-frames checked
  int on_outline_marker_samples = 0;     // of those, on the outline (the distances below are theirs)
  double marker_boundary_mean_px = 0;    // on-outline markers' distance to the mask boundary
  double marker_boundary_p95_px = 0;
  double marker_boundary_max_px = 0;
  int markers = 0;
  // The squeeze geometry at each closing's peak (truth/state.csv's object contact columns; the
  // figures below are unset when the file predates them). A closing runs from the hand leaving the
  // open pose to its return; its peak is the frame of the largest total finger force from the object.
  bool grasp_contacts_measured = false;
  int squeeze_closings = 0;              // closings whose peak had a finger pressing the object
  int squeeze_centroid_inside = 0;       // of them, peaks with all three fingers pressing and the
                                         // silhouette's centroid inside their contacts' triangle
  int squeeze_first_outside_frame = -1;  // peak frame of the first closing that did not (-1: none)
  double squeeze_max_gap_deg = 0;        // widest angular gap between pressing contacts around the
  int squeeze_max_gap_frame = -1;        // centroid over the peaks (360 with fewer than 2), its frame
  double palm_force_max_N = 0;           // largest palm force from the object over all frames

  std::string ToJson() const;
  std::string ToText() const;
};

// Spearman correlation of strain with force over one closing's frames (in order) from its first to
// its peak-force frame; NaN when fewer than 5 frames lead to the peak.
double LoadingCorrelation(const std::vector<double>& force, const std::vector<double>& strain);

// The squeeze at one frame, in the top view.
struct SqueezeGeometry {
  int pressing = 0;              // fingers whose force from the object exceeds 0.05 N
  bool centroid_inside = false;  // all three press and `centroid` lies in (or on) their triangle
  double max_gap_deg = 360;      // widest angle around `centroid` between consecutive pressing
                                 // contacts (360 when fewer than two press)
};

// `contact_px` and `force_N`: each finger's contact pixel and force from the object; `centroid`:
// the object's centroid, px.
SqueezeGeometry MeasureSqueeze(const std::array<Point2, 3>& contact_px, const std::array<double, 3>& force_N,
                               const Point2& centroid);

// Reads the dataset at `root` (dataset.json, frames, truth/). Throws InputError naming a missing or
// malformed file. `stride` checks every stride-th frame's images (CSV checks use all frames).
TruthReport CheckTruth(const std::filesystem::path& root, int stride = 1);

}  // namespace softbench::dataset
