#include "vision/node_projection.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace softbench::vision {
namespace {

// Where a node lies on the chains: its nearest chain point and that point's part; -1 when the node is
// farther than max_px from every chain.
struct ChainPosition {
  int index = -1;
  int part = -1;
};

// The chain points bucketed in square cells of `cell` px: every point within that distance of a query
// lies in the 3 x 3 cells around it.
class ChainGrid {
 public:
  ChainGrid(const PointMatrix& pts, float cell) : pts_(pts), cell_(cell) {
    x_min_ = pts.col(0).minCoeff(), y_min_ = pts.col(1).minCoeff();
    cols_ = static_cast<int>((pts.col(0).maxCoeff() - x_min_) / cell) + 1;
    rows_ = static_cast<int>((pts.col(1).maxCoeff() - y_min_) / cell) + 1;
    head_.assign(static_cast<size_t>(cols_) * rows_, -1);
    next_.assign(pts.rows(), -1);
    for (int j = 0; j < pts.rows(); ++j) {
      const int c = static_cast<int>((pts(j, 0) - x_min_) / cell);
      const int r = static_cast<int>((pts(j, 1) - y_min_) / cell);
      int& h = head_[static_cast<size_t>(r) * cols_ + c];
      next_[j] = h;
      h = j;
    }
  }

  // The chain point nearest (x, y) within the cell size (squared distance in *d2), or -1.
  int Nearest(float x, float y, float* d2) const {
    int best = -1;
    float best_d = cell_ * cell_;
    const int c0 = static_cast<int>(std::floor((x - x_min_) / cell_));
    const int r0 = static_cast<int>(std::floor((y - y_min_) / cell_));
    for (int r = std::max(r0 - 1, 0); r <= std::min(r0 + 1, rows_ - 1); ++r)
      for (int c = std::max(c0 - 1, 0); c <= std::min(c0 + 1, cols_ - 1); ++c)
        for (int j = head_[static_cast<size_t>(r) * cols_ + c]; j >= 0; j = next_[j]) {
          const float dx = pts_(j, 0) - x, dy = pts_(j, 1) - y;
          const float d = dx * dx + dy * dy;
          // Ties go to the lowest index, whatever order the cells are visited in.
          if (d < best_d || (d == best_d && (best < 0 || j < best))) best_d = d, best = j;
        }
    *d2 = best_d;
    return best;
  }

 private:
  const PointMatrix& pts_;
  float cell_, x_min_ = 0, y_min_ = 0;
  int cols_ = 0, rows_ = 0;
  std::vector<int> head_, next_;
};

// Step 1: each node moved towards its nearest point of the chains (the nearest chain point, then the
// nearer of its two chain segments) until within slack_px. Returns where each node lies on the chains.
std::vector<ChainPosition> MoveTowardsChains(const PointMatrix& pts, const std::vector<int>& starts,
                                             const NodeProjectionParams& params, PointMatrix* nodes_out) {
  PointMatrix& nodes = *nodes_out;
  const int K = static_cast<int>(nodes.rows());
  std::vector<int> point_part(pts.rows(), 0);
  for (size_t p = 0; p + 1 < starts.size(); ++p)
    for (int j = starts[p]; j < starts[p + 1]; ++j) point_part[j] = static_cast<int>(p);
  const ChainGrid grid(pts, params.max_px);
  std::vector<ChainPosition> on_chain(K);
  for (int i = 0; i < K; ++i) {
    const float x = nodes(i, 0), y = nodes(i, 1);
    float best_d = 0;
    const int best = grid.Nearest(x, y, &best_d);
    if (best < 0) continue;  // far from every chain: leave it
    const int part = point_part[best];
    const int a = starts[part], b = starts[part + 1];
    on_chain[i] = {best, part};
    float qx = pts(best, 0), qy = pts(best, 1);
    if (b - a >= 3) {
      for (int nb : {best > a ? best - 1 : b - 1, best + 1 < b ? best + 1 : a}) {
        const float ax = pts(nb, 0) - pts(best, 0), ay = pts(nb, 1) - pts(best, 1);
        const float len2 = ax * ax + ay * ay;
        if (len2 <= 0) continue;
        const float t = std::clamp(((x - pts(best, 0)) * ax + (y - pts(best, 1)) * ay) / len2, 0.f, 1.f);
        const float px = pts(best, 0) + t * ax, py = pts(best, 1) + t * ay;
        const float d = (px - x) * (px - x) + (py - y) * (py - y);
        if (d < best_d) best_d = d, qx = px, qy = py;
      }
    }
    // Within the chain's own quantisation a node is already on the contour; only the excess is removed.
    const float d = std::sqrt(best_d);
    if (d <= params.slack_px) continue;
    const float u = (d - params.slack_px) / d;
    nodes(i, 0) = x + u * (qx - x);
    nodes(i, 1) = y + u * (qy - y);
  }
  return on_chain;
}

// Largest distance of the chain (part `part`) between chain indices iu and iv from the chord
// (x0, y0)-(x1, y1), and the step along the chain where it is; {0, -1} for no part, or when the two are
// fewer than 3 or more than a quarter of the part's points apart (not neighbours).
std::pair<float, int> ChordDeviation(const PointMatrix& pts, const std::vector<int>& starts, float x0, float y0,
                                     int iu, float x1, float y1, int iv, int part) {
  std::pair<float, int> r{0.f, -1};
  if (part < 0) return r;
  const int a = starts[part], n = starts[part + 1] - a;
  const int ja = iu - a, jb = iv - a;
  const int fwd = ((jb - ja) % n + n) % n, bwd = n - fwd;
  const int steps = std::min(fwd, bwd), dir = fwd <= bwd ? 1 : -1;
  if (steps < 3 || steps > n / 4) return r;
  const float cx = x1 - x0, cy = y1 - y0, clen = std::hypot(cx, cy);
  if (clen <= 0) return r;
  for (int t = 1; t < steps; ++t) {
    const int j = a + ((ja + dir * t) % n + n) % n;
    const float dev = std::fabs((pts(j, 0) - x0) * cy - (pts(j, 1) - y0) * cx) / clen;
    if (dev > r.first) r = {dev, t * dir};
  }
  return r;
}

// Step 2, corners: between two id-neighbours on one part the chain may turn a corner that the chord
// between them cuts (by up to spacing / 2 sqrt 2 at a right angle). When it cuts by more than
// corner_px, the one of the two nodes nearer along the chain to the chain's farthest point is put
// there, if that leaves both of its chords closer to the chain than before: a move along the contour
// between its neighbours (the order holds), at most half a node spacing.
void MoveOntoCorners(const PointMatrix& pts, const std::vector<int>& starts, const NodeProjectionParams& params,
                     std::vector<ChainPosition>* on_chain_io, PointMatrix* nodes_out) {
  PointMatrix& nodes = *nodes_out;
  std::vector<ChainPosition>& on_chain = *on_chain_io;
  const int K = static_cast<int>(nodes.rows());
  auto same_part = [&](int u, int v) {
    return on_chain[u].part >= 0 && on_chain[u].part == on_chain[v].part ? on_chain[u].part : -1;
  };
  auto dev_between = [&](int u, int v, float ux, float uy, int iu) {
    return ChordDeviation(pts, starts, ux, uy, iu, nodes(v, 0), nodes(v, 1), on_chain[v].index, same_part(u, v))
        .first;
  };
  for (int i = 0; i < K; ++i) {
    const int k = (i + 1) % K;
    const int part = same_part(i, k);
    if (part < 0) continue;
    const auto [worst, step] = ChordDeviation(pts, starts, nodes(i, 0), nodes(i, 1), on_chain[i].index, nodes(k, 0),
                                              nodes(k, 1), on_chain[k].index, part);
    if (worst <= params.corner_px) continue;
    const int a = starts[part], n = starts[part + 1] - a;
    const int j = a + ((on_chain[i].index - a + step) % n + n) % n;
    const int steps = std::abs(((on_chain[k].index - on_chain[i].index) % n + n) % n);
    const int total = std::min(steps, n - steps);
    const int mover = 2 * std::abs(step) <= total ? i : k;
    const int fixed = mover == i ? k : i;
    const int other = mover == i ? (i + K - 1) % K : (k + 1) % K;
    // Both chords of the mover, before and after.
    const float before =
        std::max(worst, dev_between(mover, other, nodes(mover, 0), nodes(mover, 1), on_chain[mover].index));
    const float after = std::max(dev_between(mover, fixed, pts(j, 0), pts(j, 1), j),
                                 dev_between(mover, other, pts(j, 0), pts(j, 1), j));
    if (after >= before) continue;
    nodes(mover, 0) = pts(j, 0);
    nodes(mover, 1) = pts(j, 1);
    on_chain[mover].index = j;
  }
}

}  // namespace

void ProjectNodesOntoChains(const PointMatrix& points, const std::vector<int>& part_starts, PointMatrix* nodes,
                            const NodeProjectionParams& params) {
  if (points.rows() < 2 || part_starts.size() < 2) return;
  std::vector<ChainPosition> on_chain = MoveTowardsChains(points, part_starts, params, nodes);
  MoveOntoCorners(points, part_starts, params, &on_chain, nodes);
}

}  // namespace softbench::vision
