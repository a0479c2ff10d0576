#pragma once
// Exact ground truth from the simulator's state and segmentation renders: the camera's projection,
// the visible-object mask, its boundary polygon and the object's rim and grid material points.
#include <array>
#include <opencv2/core.hpp>
#include <vector>

#include "dataset/dataset.h"

namespace softbench::sim {

// A pinhole camera in OpenCV convention (x right, y down, z forward), pixels with the origin at the
// top-left pixel's centre.
struct PinholeCamera {
  double fx = 0, fy = 0, cx = 0, cy = 0;
  std::array<double, 3> position{};  // optical centre, world, m
  std::array<double, 9> rotation{};  // camera-to-world, row-major

  // From a MuJoCo camera (frame x right, y up, looking along −z) rendered at width×height.
  static PinholeCamera FromMujoco(const double cam_pos[3], const double cam_mat[9], double fovy_deg,
                                  int width, int height);
  // Pixel of a world point; `depth_m` (optional) gets its distance along the optical axis.
  dataset::Point2 Project(const double world[3], double* depth_m = nullptr) const;
};

// 255 where `segment_ids` (from OffscreenRenderer::DecodeSegmentIds) is one of `object_ids`.
cv::Mat MaskFromSegmentIds(const cv::Mat& segment_ids, const std::vector<int>& object_ids);

// Picks up to `max_markers` rim points evenly along the silhouette of the object at rest: among the
// projected candidate material points, those within `tolerance_px` of the silhouette boundary, one
// per angular bin about the silhouette centroid (the outermost in each bin), in angular order.
// Returns candidate indices.
std::vector<int> SelectRimPoints(const std::vector<dataset::Point2>& projected_candidates,
                                 const cv::Mat& silhouette, int max_markers, double tolerance_px);

// True when the surface drawn at point `p`'s pixel (`depth_m`: each pixel's distance along the
// optical axis, m) lies nearer the camera than the point (`point_depth_m`) by more than the depth a
// curved surface of radius `radius_m` can span across the 0.75 px between a point and its pixel's
// centre, sqrt(2 R s) with s that distance in metres at the point's depth (`focal_px`: the camera's
// focal length). A point on the limb of a body of that radius is not hidden by the surface just
// inside it; a point dented in under the bulge above it, or low on a block's side wall, is.
bool HiddenBySurfaceInFront(const cv::Mat& depth_m, const dataset::Point2& p, double point_depth_m, double radius_m,
                            double focal_px);

// Distance from each point to the nearest boundary pixel centre of `mask`, px.
std::vector<double> DistanceToBoundary(const std::vector<dataset::Point2>& points, const cv::Mat& mask);

}  // namespace softbench::sim
