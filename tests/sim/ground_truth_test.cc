// The ground-truth helpers that need no MuJoCo scene: occlusion by the object's own surface.
#include "sim/ground_truth.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

namespace softbench::sim {
namespace {

// A flat surface 1 m from a camera of focal length 300 px: a point of a body of radius 5 cm may lie
// sqrt(2 · 0.05 · 0.75 · 1 / 300) = 15.8 mm behind the surface drawn at its pixel before it counts
// as hidden; a sharper body (1 mm radius) allows only 2.2 mm.
TEST(GroundTruthTest, SurfaceInFrontHidesAPointOnlyBeyondTheLimbsDepthSpan) {
  const cv::Mat depth(20, 20, CV_32F, cv::Scalar(1.0f));
  const dataset::Point2 p{10.3, 9.6};
  EXPECT_FALSE(HiddenBySurfaceInFront(depth, p, 1.0, 0.05, 300));    // on the surface
  EXPECT_FALSE(HiddenBySurfaceInFront(depth, p, 1.015, 0.05, 300));  // within the limb's span
  EXPECT_TRUE(HiddenBySurfaceInFront(depth, p, 1.017, 0.05, 300));
  EXPECT_TRUE(HiddenBySurfaceInFront(depth, p, 1.003, 0.001, 300));
  EXPECT_FALSE(HiddenBySurfaceInFront(depth, p, 1.002, 0.001, 300));
  // Nothing nearer: a point in front of the drawn surface, or outside the image, is not hidden.
  EXPECT_FALSE(HiddenBySurfaceInFront(depth, p, 0.9, 0.05, 300));
  EXPECT_FALSE(HiddenBySurfaceInFront(depth, {-3, 5}, 2.0, 0.05, 300));
  EXPECT_FALSE(HiddenBySurfaceInFront(depth, {5, 20.6}, 2.0, 0.05, 300));
}

}  // namespace
}  // namespace softbench::sim
