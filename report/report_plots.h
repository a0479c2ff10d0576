#pragma once
// The plots of `softbench report`, made from a dataset's files as read by dataset/: each function turns
// plain data into a Plot for common/gnuplot_plot.h and computes nothing it does not draw.
#include <string>
#include <vector>

#include "common/csv.h"
#include "common/gnuplot_plot.h"
#include "dataset/dataset.h"

namespace softbench::report {

// Intervals of contact and instants of breakaway of one finger, from truth/state.csv.
struct FingerEvents {
  std::vector<std::pair<double, double>> contact_s;  // [from, to] times with contact force > kContactForce_N
  std::vector<double> breakaway_s;                   // times at which breakaway turns 0 -> 1
};
// A finger touches when its contact force exceeds this (the simulator's contact force is exactly 0
// without contact; the threshold keeps numerical specks of force out of the bands).
inline constexpr double kContactForce_N = 0.01;
std::vector<FingerEvents> FingerEventsOf(const std::vector<dataset::StateSample>& state);

// Encoder counts (left axis) and strain counts (right axis) of finger `finger` (0..2) against time,
// contacts shaded and breakaways marked when `events` is given (simulated datasets).
Plot FingerSensorPlot(const std::vector<dataset::SensorSample>& sensors, int finger, const FingerEvents* events);

// True contact force (left axis) and distal torque (right axis) of the three fingers against time.
Plot ForceTorquePlot(const std::vector<dataset::StateSample>& state);

// Outline change (exact contour area relative to frame 0, %) and the hidden fraction of the rim
// markers (%), against time.
Plot OutlinePlot(const std::vector<std::vector<dataset::Point2>>& contours,
                 const std::vector<std::vector<dataset::LabeledPoint>>& markers, double fps);

// The columns of an `eval --per-frame` CSV (hausdorff_ng_px, hausdorff_chan_vese_px,
// hausdorff_segmentation_px, marker_mean_px) that hold a number on some frame, against time.
// Throws InputError naming `source` when the frame column is missing.
Plot EvalErrorPlot(const CsvTable& per_frame, const std::string& source, double fps);

// Each node's path in image coordinates (Cretu et al. 2012, Fig. 6), one colour per node id.
Plot TrajectoryPlot(const dataset::Track& track, int width, int height);

// Polygon area (shoelace), px^2.
double PolygonArea(const std::vector<dataset::Point2>& polygon);

}  // namespace softbench::report
