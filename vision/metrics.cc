#include "vision/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "common/error.h"

namespace softbench::vision {

PixelErrorCounts CountPixelErrors(const cv::Mat& result, const cv::Mat& truth) {
  if (result.size() != truth.size() || result.type() != CV_8UC1 || truth.type() != CV_8UC1) {
    throw InputError("pixel error: result " + std::to_string(result.cols) + "x" + std::to_string(result.rows) +
                     " and truth " + std::to_string(truth.cols) + "x" + std::to_string(truth.rows) +
                     " masks must be 8-bit single-channel of the same size");
  }
  PixelErrorCounts c;
  c.pixels = static_cast<long>(result.total());
  for (int y = 0; y < result.rows; ++y) {
    const uchar* r = result.ptr<uchar>(y);
    const uchar* t = truth.ptr<uchar>(y);
    for (int x = 0; x < result.cols; ++x) {
      const bool ro = r[x] != 0, to = t[x] != 0;
      c.object_wrong += to && !ro;
      c.background_wrong += ro && !to;
    }
  }
  return c;
}

void PixelErrorMeter::Add(const PixelErrorCounts& c) {
  wrong_ += static_cast<double>(c.object_wrong + c.background_wrong);
  pixels_ += static_cast<double>(c.pixels);
  ++frames_;
}

double PixelErrorMeter::E() const { return pixels_ > 0 ? wrong_ / pixels_ : 0; }

int NearestPart(const cv::Point2d& p, const std::vector<Polygon>& parts) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(parts.size()); ++i) {
    if (parts[i].empty()) continue;
    const double d = ProjectOntoPolygon(p, parts[i]).distance;
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

std::vector<Polygon> GroupByNearestPart(const std::vector<cv::Point2d>& nodes_in_order,
                                        const std::vector<Polygon>& parts) {
  std::vector<Polygon> out(parts.size());
  for (const cv::Point2d& p : nodes_in_order) {
    const int k = NearestPart(p, parts);
    if (k >= 0) out[k].push_back(p);
  }
  return out;
}

double Diameter(const Polygon& p) {
  double d = 0;
  for (size_t i = 0; i < p.size(); ++i)
    for (size_t j = i + 1; j < p.size(); ++j) d = std::max(d, std::hypot(p[i].x - p[j].x, p[i].y - p[j].y));
  return d;
}

NodeRoles ClassifyNodes(const std::vector<dataset::Point2>& nodes, const Polygon& exact_contour,
                        double max_distance_px) {
  NodeRoles roles;
  std::vector<std::pair<double, int>> on;
  for (int i = 0; i < static_cast<int>(nodes.size()); ++i) {
    const PolygonProjection q = ProjectOntoPolygon({nodes[i].x, nodes[i].y}, exact_contour);
    if (q.distance <= max_distance_px) {
      on.emplace_back(q.arc, i);
    } else {
      roles.interior.push_back(i);
    }
  }
  std::sort(on.begin(), on.end());
  for (const auto& [arc, i] : on) roles.contour.push_back(i);
  return roles;
}

int CountOrderSwaps(const std::vector<cv::Point2d>& nodes_in_order, const Polygon& contour) {
  const int k = static_cast<int>(nodes_in_order.size());
  if (k < 3) return 0;
  std::vector<double> s(k);
  for (int i = 0; i < k; ++i) s[i] = ProjectOntoPolygon(nodes_in_order[i], contour).arc;
  // A cyclically increasing sequence has exactly one descent (at the wrap); decreasing has k - 1.
  int descents = 0;
  for (int i = 0; i < k; ++i) descents += s[(i + 1) % k] < s[i];
  return std::max(0, std::min(descents, k - descents) - 1);
}

int CountOrderSwaps(const std::vector<cv::Point2d>& nodes_in_order, const std::vector<Polygon>& parts) {
  const std::vector<Polygon> groups = GroupByNearestPart(nodes_in_order, parts);
  int swaps = 0;
  for (size_t p = 0; p < parts.size(); ++p) swaps += CountOrderSwaps(groups[p], parts[p]);
  return swaps;
}

MarkerErrorMeter::MarkerErrorMeter(const std::vector<dataset::Point2>& nodes, const std::vector<int>& node_ids,
                                   const std::vector<dataset::LabeledPoint>& markers, double max_pair_px) {
  if (markers.empty()) throw InputError("per-marker error: no marker on the first frame");
  const bool gated = std::isfinite(max_pair_px);
  for (int id : node_ids) {
    const dataset::Point2& p = nodes.at(id);
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (const dataset::LabeledPoint& m : markers) {
      if (gated && !m.visible) continue;
      const double d = std::hypot(m.p.x - p.x, m.p.y - p.y);
      if (d < best_d) best_d = d, best = m.id;
    }
    if (best < 0 || (gated && best_d > max_pair_px)) continue;  // no rim marker under this node
    node_ids_.push_back(id);
    marker_id_.push_back(best);
    for (const dataset::LabeledPoint& m : markers)
      if (m.id == best) offset0_.emplace_back(p.x - m.p.x, p.y - m.p.y);
  }
}

double MarkerErrorMeter::Add(const std::vector<dataset::Point2>& nodes,
                             const std::vector<dataset::LabeledPoint>& markers) {
  double sum = 0;
  int n = 0;
  for (size_t i = 0; i < node_ids_.size(); ++i) {
    const dataset::LabeledPoint* m = nullptr;
    for (const dataset::LabeledPoint& c : markers)
      if (c.id == marker_id_[i]) {
        m = &c;
        break;
      }
    // A contour node follows the outline; a marker that left it (hidden, or turned in onto the top
    // face: truth/markers.csv on_outline) is not where any contour node could be.
    if (!m || !m->on_outline || node_ids_[i] >= static_cast<int>(nodes.size())) continue;
    const dataset::Point2& p = nodes[node_ids_[i]];
    sum += std::hypot(m->p.x - p.x, m->p.y - p.y);
    displacement_sum_ += std::hypot(p.x - m->p.x - offset0_[i].x, p.y - m->p.y - offset0_[i].y);
    ++n;
  }
  const double mean = n ? sum / n : std::numeric_limits<double>::quiet_NaN();
  per_frame_.push_back(mean);
  sum_ += sum;
  count_ += n;
  return mean;
}

double MarkerErrorMeter::DisplacementMean() const {
  return count_ ? displacement_sum_ / count_ : std::numeric_limits<double>::quiet_NaN();
}

double MarkerErrorMeter::Mean() const {
  return count_ ? sum_ / count_ : std::numeric_limits<double>::quiet_NaN();
}

namespace {
double MeanFinite(std::vector<double>::const_iterator a, std::vector<double>::const_iterator b) {
  double s = 0;
  int n = 0;
  for (; a != b; ++a)
    if (std::isfinite(*a)) s += *a, ++n;
  return n ? s / n : std::numeric_limits<double>::quiet_NaN();
}
}  // namespace

double MarkerErrorMeter::MeanOfFirst(int frames) const {
  const int k = std::min<int>(frames, static_cast<int>(per_frame_.size()));
  return MeanFinite(per_frame_.begin(), per_frame_.begin() + k);
}

double MarkerErrorMeter::MeanOfLast(int frames) const {
  const int k = std::min<int>(frames, static_cast<int>(per_frame_.size()));
  return MeanFinite(per_frame_.end() - k, per_frame_.end());
}

}  // namespace softbench::vision
