#pragma once
// Node identity from geometry instead of from the tracker: every frame's contour is resampled at M fixed
// directions (or M fixed arc positions) about one fixed centre before it is learned, so that output node
// m means "the boundary in direction m" in every frame. Neural-gas nodes slide along the contour over a
// sequence (differently in every run), so the tracker's node k is not one material point and
// point-to-point targets are not a function of the six inputs; the resampled contour is (docs/learning.md,
// "Contour resampling"). The resampling is part of a model (ContourModel::resampling), fitted on the
// training set and applied unchanged to the compare run's references.
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "learning/samples.h"

namespace softbench::learning {

enum class ResampleMode {
  kNone,   // the tracked nodes as they are
  kAngle,  // where rays from the centre at angles 2π(m + ½)/M cross the contour
  kArc,    // M points at equal arc length along the contour, starting where ray 0 crosses it
};

// "none" / "angle" / "arc"; throws InputError naming the value otherwise.
ResampleMode ParseResampleMode(const std::string& name);
const char* ToString(ResampleMode mode);

struct ContourResampling {
  ResampleMode mode = ResampleMode::kNone;
  int points = 0;         // M resampled contour nodes (0 with kNone)
  int input_nodes = 0;    // nodes per frame of the track it applies to
  int contour_nodes = 0;  // the leading input nodes that lie on the contour; the rest (grid points inside the
                          // object) are passed through unchanged after the M resampled ones
  double centre_x = 0;    // fixed centre, px: the mean centroid of the training set's contour nodes
  double centre_y = 0;

  bool enabled() const { return mode != ResampleMode::kNone; }
  // Nodes per resampled frame: points + input_nodes − contour_nodes (input_nodes with kNone).
  int OutputNodeCount() const;
  // Throws InputError naming `source` and every inconsistency (points < 3, contour_nodes < 3 or above
  // input_nodes, a non-finite centre).
  void Validate(const std::string& source) const;
};

// Mean over the samples of the centroid of nodes 0..contour_nodes-1 (px).
dataset::Point2 MeanContourCentroid(const SampleSet& samples, int contour_nodes);

// The angle of ray m of M, rad: θ_m = 2π(m + ½)/M in image axes (x right, y down: θ grows clockwise on
// screen). Half a step off the axes, so that no output coordinate is constant by construction (on the
// ray at angle 0 every crossing would have y = centre_y).
double RayAngle(int m, int points);

// One frame: `nodes` has input_nodes points, the first contour_nodes of them the contour in the
// tracker's order (either direction, any start); returns OutputNodeCount() points. Angle mode: node m is
// the farthest crossing of ray m with the closed contour — where the fingers cut the object's image into
// pieces the tracker's contour also runs along the fingers' edges inside the object and across them,
// and the farthest crossing is the outer silhouette (a chord between two boundary nodes stays inside a
// convex outline); a ray that crosses no edge (the centre outside the contour) takes the edge between
// the two nodes whose angles about the centre bracket it. Arc mode: the closed contour, run the way θ
// grows, from its farthest crossing with ray 0, at arc lengths m/M of its perimeter (inner detours
// along the fingers count). Throws InputError when the count is not input_nodes.
std::vector<dataset::Point2> ResampleContour(const std::vector<dataset::Point2>& nodes,
                                             const ContourResampling& resampling);

// Every sample's outputs resampled (node_count becomes OutputNodeCount()); inputs and frames unchanged.
// Throws InputError when samples.node_count is not input_nodes.
SampleSet ResampleSamples(const SampleSet& samples, const ContourResampling& resampling);

}  // namespace softbench::learning
