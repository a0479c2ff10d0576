#include "sim/ground_truth.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <opencv2/imgproc.hpp>

namespace softbench::sim {

PinholeCamera PinholeCamera::FromMujoco(const double pos[3], const double mat[9], double fovy_deg,
                                        int width, int height) {
  PinholeCamera c;
  // OpenGL maps the vertical field of view onto the image height; pixels are square.
  c.fy = 0.5 * height / std::tan(0.5 * fovy_deg * M_PI / 180.0);
  c.fx = c.fy;
  c.cx = 0.5 * width - 0.5;
  c.cy = 0.5 * height - 0.5;
  c.position = {pos[0], pos[1], pos[2]};
  // MuJoCo camera axes (columns of cam_xmat): x right, y up, z backward. OpenCV's: x, −y, −z.
  for (int r = 0; r < 3; ++r) {
    c.rotation[3 * r + 0] = mat[3 * r + 0];
    c.rotation[3 * r + 1] = -mat[3 * r + 1];
    c.rotation[3 * r + 2] = -mat[3 * r + 2];
  }
  return c;
}

dataset::Point2 PinholeCamera::Project(const double w[3], double* depth_m) const {
  const double d[3] = {w[0] - position[0], w[1] - position[1], w[2] - position[2]};
  // Camera coordinates = R^T (world − position).
  double pc[3];
  for (int i = 0; i < 3; ++i) pc[i] = rotation[i] * d[0] + rotation[3 + i] * d[1] + rotation[6 + i] * d[2];
  if (depth_m) *depth_m = pc[2];
  return {cx + fx * pc[0] / pc[2], cy + fy * pc[1] / pc[2]};
}

cv::Mat MaskFromSegmentIds(const cv::Mat& ids, const std::vector<int>& object_ids) {
  // A lookup table over the (few thousand at most) segment ids keeps this one pass per pixel.
  const int max_id = object_ids.empty() ? 0 : *std::max_element(object_ids.begin(), object_ids.end());
  std::vector<unsigned char> is_object(max_id + 1, 0);
  for (int id : object_ids) {
    if (id >= 0) is_object[id] = 255;
  }
  cv::Mat mask(ids.size(), CV_8U, cv::Scalar(0));
  for (int y = 0; y < ids.rows; ++y) {
    const int* src = ids.ptr<int>(y);
    unsigned char* dst = mask.ptr<unsigned char>(y);
    for (int x = 0; x < ids.cols; ++x) {
      if (src[x] >= 0 && src[x] <= max_id) dst[x] = is_object[src[x]];
    }
  }
  return mask;
}

namespace {

// Boundary pixels of a binary mask: set pixels with at least one unset 4-neighbour.
std::vector<cv::Point> BoundaryPixels(const cv::Mat& mask) {
  std::vector<cv::Point> boundary;
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      if (!mask.at<unsigned char>(y, x)) continue;
      const bool edge = x == 0 || y == 0 || x == mask.cols - 1 || y == mask.rows - 1 ||
                        !mask.at<unsigned char>(y, x - 1) || !mask.at<unsigned char>(y, x + 1) ||
                        !mask.at<unsigned char>(y - 1, x) || !mask.at<unsigned char>(y + 1, x);
      if (edge) boundary.push_back({x, y});
    }
  }
  return boundary;
}

}  // namespace

std::vector<double> DistanceToBoundary(const std::vector<dataset::Point2>& points, const cv::Mat& mask) {
  const std::vector<cv::Point> boundary = BoundaryPixels(mask);
  std::vector<double> distances;
  distances.reserve(points.size());
  for (const dataset::Point2& p : points) {
    double best = std::numeric_limits<double>::infinity();
    for (const cv::Point& b : boundary) best = std::min(best, std::hypot(p.x - b.x, p.y - b.y));
    distances.push_back(best);
  }
  return distances;
}

bool HiddenBySurfaceInFront(const cv::Mat& depth_m, const dataset::Point2& p, double point_depth_m, double radius_m,
                            double focal_px) {
  constexpr double kSubPixelReach_px = 0.75;  // a point lies at most ~0.71 px from its pixel's centre
  const int x = static_cast<int>(std::lround(p.x)), y = static_cast<int>(std::lround(p.y));
  if (x < 0 || y < 0 || x >= depth_m.cols || y >= depth_m.rows) return false;
  const double margin_m = std::sqrt(2 * radius_m * kSubPixelReach_px * point_depth_m / focal_px);
  return depth_m.at<float>(y, x) < point_depth_m - margin_m;
}

std::vector<int> SelectRimPoints(const std::vector<dataset::Point2>& projected, const cv::Mat& silhouette,
                                 int max_markers, double tolerance_px) {
  const cv::Moments mo = cv::moments(silhouette, true);
  if (mo.m00 <= 0) return {};
  const double gx = mo.m10 / mo.m00, gy = mo.m01 / mo.m00;
  const std::vector<double> distance = DistanceToBoundary(projected, silhouette);
  // One marker per angular bin: the candidate farthest from the centroid (the true rim).
  std::vector<int> best(max_markers, -1);
  std::vector<double> best_radius(max_markers, -1);
  for (size_t v = 0; v < projected.size(); ++v) {
    if (distance[v] > tolerance_px) continue;
    const double dx = projected[v].x - gx, dy = projected[v].y - gy;
    const double angle = std::atan2(dy, dx) + M_PI;  // 0..2π
    const int bin = std::min(max_markers - 1, static_cast<int>(angle / (2 * M_PI) * max_markers));
    const double r = std::hypot(dx, dy);
    if (r > best_radius[bin]) {
      best_radius[bin] = r;
      best[bin] = static_cast<int>(v);
    }
  }
  std::vector<int> chosen;
  for (int v : best) {
    if (v >= 0) chosen.push_back(v);
  }
  return chosen;
}

}  // namespace softbench::sim
