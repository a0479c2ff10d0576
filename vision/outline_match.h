#pragma once
// Is the object back in its first-frame outline? The tracker's drift correction (ContourTracker,
// `realign_px`) asks this of every fitted frame: a neural gas on a closed contour has almost no force
// along it, so a shift of the nodes along the rim that a squeeze causes outlasts the squeeze; once the
// outline is the first frame's again, the first frame's nodes are the right ones. (This is the
// template-update rule of Matthews, Ishikawa and Baker, "The template update problem", PAMI 2004:
// follow the current frame, but fall back on the first template wherever it still fits.)
#include <optional>

#include <opencv2/core.hpp>

#include "geometry/hausdorff.h"

#include "vision/growing_neural_gas.h"  // PointMatrix

namespace softbench::vision {

// Length (px) of the closed chain of rows begin .. end - 1 of `points` (the last row joins the first).
double ClosedChainLength(const PointMatrix& points, int begin, int end);

class OutlineMatcher {
 public:
  OutlineMatcher() = default;
  // Reference outline: the closed chain of rows begin .. end - 1 of `points` (px, in an image of
  // `size`), enclosing `area_px` object pixels.
  OutlineMatcher(const PointMatrix& points, int begin, int end, int area_px, cv::Size size);

  bool empty() const { return !distance_.has_value(); }
  // Largest distance (px, to within the pixel grid's 0.5 px) from a point of the chain (rows begin ..
  // end - 1) to the reference outline: the directed Hausdorff distance (eq. 3) between their pixels,
  // geometry::DirectedPointSetHausdorff; infinity for a point outside the image.
  double Distance(const PointMatrix& points, int begin, int end) const;
  // The chain lies within tolerance_px of the reference outline everywhere and its area differs from
  // the reference's by at most the band that allows (tolerance_px x the reference's length): the same
  // outline, not a small loop inside the band.
  bool Matches(const PointMatrix& points, int begin, int end, int area_px, double tolerance_px) const;

 private:
  std::optional<geometry::PixelDistanceMap> distance_;  // each pixel's distance to the reference outline
  int area_px_ = 0;
  double length_px_ = 0;
};

}  // namespace softbench::vision
