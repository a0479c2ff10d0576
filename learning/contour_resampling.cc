#include "learning/contour_resampling.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <numeric>

#include "common/error.h"

namespace softbench::learning {

using dataset::Point2;

namespace {

constexpr double kTwoPi = 6.283185307179586476925286766559;

double Cross(double ax, double ay, double bx, double by) { return ax * by - ay * bx; }

// Where the ray from c in direction (dx, dy) crosses the segment a → b; the point of the segment nearest
// the ray's direction when they are (nearly) parallel.
Point2 RayCrossing(const Point2& c, double dx, double dy, const Point2& a, const Point2& b) {
  const double ex = b.x - a.x, ey = b.y - a.y;
  const double denom = Cross(ex, ey, dx, dy);
  double s = 0.5;
  if (std::abs(denom) > 1e-12 * (std::abs(ex) + std::abs(ey) + 1e-300)) {
    s = Cross(c.x - a.x, c.y - a.y, dx, dy) / denom;
  }
  s = std::clamp(s, 0.0, 1.0);
  return {a.x + s * ex, a.y + s * ey};
}

// The farthest point from c along direction theta where the ray crosses the closed polygon
// poly[0..n-1]; false when no edge is crossed. *edge_start is the crossed edge's first node.
bool FarthestRayCrossing(const std::vector<Point2>& poly, int n, const Point2& c, double theta, Point2* crossing,
                         int* edge_start) {
  const double dx = std::cos(theta), dy = std::sin(theta);
  double best_t = -1;
  for (int i = 0; i < n; ++i) {
    const Point2& a = poly[i];
    const Point2& b = poly[(i + 1) % n];
    const double ex = b.x - a.x, ey = b.y - a.y;
    const double denom = Cross(ex, ey, dx, dy);
    if (std::abs(denom) < 1e-12) continue;  // parallel (or a repeated node)
    const double s = Cross(c.x - a.x, c.y - a.y, dx, dy) / denom;
    if (s < 0 || s > 1) continue;
    const Point2 p{a.x + s * ex, a.y + s * ey};
    const double t = (p.x - c.x) * dx + (p.y - c.y) * dy;
    if (t > best_t) best_t = t, *crossing = p, *edge_start = i;
  }
  return best_t >= 0;
}

}  // namespace

double RayAngle(int m, int points) { return kTwoPi * (m + 0.5) / points; }

ResampleMode ParseResampleMode(const std::string& name) {
  if (name == "none") return ResampleMode::kNone;
  if (name == "angle") return ResampleMode::kAngle;
  if (name == "arc") return ResampleMode::kArc;
  throw InputError("resample mode = '" + name + "', expected 'none', 'angle' or 'arc'");
}

const char* ToString(ResampleMode mode) {
  switch (mode) {
    case ResampleMode::kAngle: return "angle";
    case ResampleMode::kArc: return "arc";
    default: return "none";
  }
}

int ContourResampling::OutputNodeCount() const {
  return enabled() ? points + input_nodes - contour_nodes : input_nodes;
}

void ContourResampling::Validate(const std::string& source) const {
  if (!enabled()) return;
  std::vector<std::string> problems;
  if (points < 3) problems.push_back("points = " + std::to_string(points) + ", expected >= 3");
  if (contour_nodes < 3 || contour_nodes > input_nodes) {
    problems.push_back("contour_nodes = " + std::to_string(contour_nodes) + ", expected 3.." +
                       std::to_string(input_nodes) + " (input_nodes)");
  }
  if (!std::isfinite(centre_x) || !std::isfinite(centre_y)) problems.push_back("the centre is not finite");
  if (problems.empty()) return;
  std::string message = source + ": resampling:";
  for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : " ") + problems[i];
  throw InputError(message);
}

Point2 MeanContourCentroid(const SampleSet& samples, int contour_nodes) {
  if (samples.size() == 0 || contour_nodes < 1 || contour_nodes > samples.node_count) {
    throw InputError("contour centroid: " + std::to_string(samples.size()) + " samples of " +
                     std::to_string(samples.node_count) + " nodes, " + std::to_string(contour_nodes) +
                     " contour nodes");
  }
  double x = 0, y = 0;
  for (int s = 0; s < samples.size(); ++s) {
    for (int k = 0; k < contour_nodes; ++k) x += samples.outputs(2 * k, s), y += samples.outputs(2 * k + 1, s);
  }
  const double n = static_cast<double>(samples.size()) * contour_nodes;
  return {x / n, y / n};
}

std::vector<Point2> ResampleContour(const std::vector<Point2>& nodes, const ContourResampling& r) {
  if (static_cast<int>(nodes.size()) != r.input_nodes) {
    throw InputError("resampling: a frame has " + std::to_string(nodes.size()) + " nodes, expected " +
                     std::to_string(r.input_nodes));
  }
  if (!r.enabled()) return nodes;
  const Point2 c{r.centre_x, r.centre_y};
  const int n = r.contour_nodes;
  // The contour as the tracker orders it, closed. Where the fingers cut the object's image into pieces
  // it runs along the fingers' edges inside the object and joins the pieces across them: several
  // crossings per ray, of which the farthest lies on the outer silhouette. A chord between two boundary
  // nodes (a join, or nodes out of order) lies inside the object's convex outline.
  std::vector<Point2> out;
  out.reserve(r.OutputNodeCount());
  if (r.mode == ResampleMode::kAngle) {
    // Fallback for a ray that crosses no edge (the centre outside the contour): the edge between the two
    // nodes whose angles about the centre bracket the ray's.
    std::vector<double> angle(n);
    std::vector<int> order(n);
    std::iota(order.begin(), order.end(), 0);
    for (int i = 0; i < n; ++i) {
      angle[i] = std::atan2(nodes[i].y - c.y, nodes[i].x - c.x);
      if (angle[i] < 0) angle[i] += kTwoPi;
    }
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return angle[a] < angle[b]; });
    for (int m = 0; m < r.points; ++m) {
      const double theta = RayAngle(m, r.points);
      int edge = 0;
      Point2 p;
      if (FarthestRayCrossing(nodes, n, c, theta, &p, &edge)) {
        out.push_back(p);
        continue;
      }
      int b = 0;
      while (b < n && angle[order[b]] < theta) ++b;
      b %= n;
      const int a = (b + n - 1) % n;
      out.push_back(RayCrossing(c, std::cos(theta), std::sin(theta), nodes[order[a]], nodes[order[b]]));
    }
  } else {
    // Arc: the tracker's polygon, oriented so that it runs the way θ grows (positive shoelace sum in
    // image axes), walked from its farthest crossing with ray 0 (the nearest node when no edge crosses).
    double area2 = 0;
    for (int i = 0; i < n; ++i) area2 += Cross(nodes[i].x, nodes[i].y, nodes[(i + 1) % n].x, nodes[(i + 1) % n].y);
    std::vector<Point2> poly(nodes.begin(), nodes.begin() + n);
    if (area2 < 0) std::reverse(poly.begin(), poly.end());
    int edge = 0;
    const double theta0 = RayAngle(0, r.points);
    Point2 start{c.x, c.y};
    const bool found = FarthestRayCrossing(poly, n, c, theta0, &start, &edge);
    if (!found) {
      double best_d = std::numeric_limits<double>::infinity();
      for (int i = 0; i < n; ++i) {
        const double d = std::hypot(poly[i].x - c.x - std::cos(theta0), poly[i].y - c.y - std::sin(theta0));
        if (d < best_d) best_d = d, edge = i;
      }
      start = poly[edge];
    }
    // The closed path: start → poly[edge+1] → … → poly[edge] → start.
    std::vector<Point2> path{start};
    for (int i = 1; i <= n; ++i) path.push_back(poly[(edge + i) % n]);
    path.push_back(start);
    std::vector<double> length(path.size(), 0.0);
    for (size_t i = 1; i < path.size(); ++i) {
      length[i] = length[i - 1] + std::hypot(path[i].x - path[i - 1].x, path[i].y - path[i - 1].y);
    }
    const double perimeter = length.back();
    size_t seg = 1;
    for (int m = 0; m < r.points; ++m) {
      const double target = perimeter * m / r.points;
      while (seg + 1 < path.size() && length[seg] < target) ++seg;
      const double piece = length[seg] - length[seg - 1];
      const double s = piece > 0 ? std::clamp((target - length[seg - 1]) / piece, 0.0, 1.0) : 0.0;
      out.push_back({path[seg - 1].x + s * (path[seg].x - path[seg - 1].x),
                     path[seg - 1].y + s * (path[seg].y - path[seg - 1].y)});
    }
  }
  // Grid points (inside the object) pass through unchanged.
  out.insert(out.end(), nodes.begin() + n, nodes.end());
  return out;
}

SampleSet ResampleSamples(const SampleSet& samples, const ContourResampling& r) {
  if (samples.node_count != r.input_nodes) {
    throw InputError("resampling: the samples have " + std::to_string(samples.node_count) +
                     " nodes, the resampling expects " + std::to_string(r.input_nodes));
  }
  if (!r.enabled()) return samples;
  r.Validate("resampling");
  SampleSet out;
  out.node_count = r.OutputNodeCount();
  out.inputs = samples.inputs;
  out.frames = samples.frames;
  out.outputs.resize(2 * out.node_count, samples.size());
  std::vector<Point2> nodes(samples.node_count);
  for (int s = 0; s < samples.size(); ++s) {
    for (int k = 0; k < samples.node_count; ++k) nodes[k] = {samples.outputs(2 * k, s), samples.outputs(2 * k + 1, s)};
    const std::vector<Point2> resampled = ResampleContour(nodes, r);
    for (int k = 0; k < out.node_count; ++k) out.outputs(2 * k, s) = resampled[k].x, out.outputs(2 * k + 1, s) = resampled[k].y;
  }
  return out;
}

}  // namespace softbench::learning
