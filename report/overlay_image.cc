#include "report/overlay_image.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace softbench::report {

namespace {

cv::Point ToPixel(const dataset::Point2& p, int scale) {
  // Pixel centres: point (0, 0) is the middle of the first pixel, scaled with it.
  return {int(std::lround((p.x + 0.5) * scale - 0.5)), int(std::lround((p.y + 0.5) * scale - 0.5))};
}

void DrawPolygon(cv::Mat& image, const std::vector<dataset::Point2>& points, int scale, const cv::Scalar& color) {
  std::vector<cv::Point> polygon;
  for (const auto& p : points) {
    if (std::isfinite(p.x) && std::isfinite(p.y)) polygon.push_back(ToPixel(p, scale));
  }
  if (polygon.size() >= 2) cv::polylines(image, polygon, true, color, 2, cv::LINE_AA);
}

}  // namespace

int OverlayScale(int width) { return std::max(1, std::min(4, 640 / std::max(1, width))); }

cv::Mat DrawOverlay(const cv::Mat& frame, const OverlayLayers& layers, int scale) {
  cv::Mat image;
  cv::resize(frame, image, cv::Size(), scale, scale, cv::INTER_NEAREST);
  // Contours under the points, so that markers sitting on the contour stay visible and the contour
  // shows between them.
  const cv::Scalar green(0, 220, 0), magenta(255, 0, 255), cyan(255, 255, 0), red(0, 0, 255), yellow(0, 230, 255);
  DrawPolygon(image, layers.exact_contour, scale, green);
  DrawPolygon(image, layers.predicted_contour, scale, magenta);
  const int radius = std::max(2, scale);
  for (const auto& m : layers.markers) {
    cv::circle(image, ToPixel(m.p, scale), radius, m.visible ? cyan : red, 1, cv::LINE_AA);
  }
  for (const auto& n : layers.tracked_nodes) {
    if (std::isfinite(n.x) && std::isfinite(n.y)) cv::circle(image, ToPixel(n, scale), radius - 1, yellow, cv::FILLED, cv::LINE_AA);
  }
  // Legend of what was drawn, under the label.
  std::vector<std::pair<std::string, cv::Scalar>> legend;
  if (!layers.exact_contour.empty()) legend.push_back({"exact contour", green});
  if (!layers.markers.empty()) legend.push_back({"visible markers", cyan}), legend.push_back({"hidden markers", red});
  if (!layers.tracked_nodes.empty()) legend.push_back({"tracked nodes", yellow});
  if (!layers.predicted_contour.empty()) legend.push_back({"predicted contour", magenta});
  int y = 20;
  cv::putText(image, layers.label, {8, y}, cv::FONT_HERSHEY_SIMPLEX, 0.55, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  for (const auto& [text, color] : legend) {
    y += 18;
    cv::putText(image, text, {8, y}, cv::FONT_HERSHEY_SIMPLEX, 0.5, color, 1, cv::LINE_AA);
  }
  return image;
}

PredictionPicture DrawPrediction(const std::filesystem::path& root, const dataset::DatasetInfo& info, int frame,
                                 const std::vector<dataset::Point2>& predicted) {
  const dataset::DatasetPaths paths{root};
  const cv::Mat image = cv::imread(paths.Frame(frame).string(), cv::IMREAD_COLOR);
  if (image.empty()) throw InputError(paths.Frame(frame).string() + ": missing or unreadable frame");
  PredictionPicture picture;
  OverlayLayers layers;
  layers.predicted_contour = predicted;
  layers.label = "frame " + std::to_string(frame);
  if (info.has_truth) {
    layers.exact_contour = dataset::ReadContours(paths.Contours(), info.frame_count)[frame];
    if (!layers.exact_contour.empty()) {
      picture.error = learning::CompareToPolygon(predicted, layers.exact_contour);
      layers.label += fmt::format(": predicted {:.2f} px mean, {:.2f} px Hausdorff", picture.error->mean_px,
                                  picture.error->hausdorff_px);
    }
  }
  picture.image = DrawOverlay(image, layers, OverlayScale(info.width));
  return picture;
}

}  // namespace softbench::report
