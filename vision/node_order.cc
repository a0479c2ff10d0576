#include "vision/node_order.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include <opencv2/imgproc.hpp>

namespace softbench::vision {
namespace {

// One part's closed boundary chain: rows begin .. begin + n - 1 of the points; cum[i] = arc length
// from sample 0 to sample i, cum[n] = the chain's length (closed).
struct Chain {
  int begin = 0, n = 0;
  std::vector<double> cum;
  double length() const { return cum.empty() ? 0 : cum.back(); }
};

Chain MakeChain(const PointMatrix& p, int begin, int end) {
  Chain c;
  c.begin = begin;
  c.n = end - begin;
  c.cum.assign(c.n + 1, 0.0);
  for (int i = 0; i < c.n; ++i) {
    const int a = begin + i, b = begin + (i + 1) % c.n;
    c.cum[i + 1] = c.cum[i] + std::hypot(p(b, 0) - p(a, 0), p(b, 1) - p(a, 1));
  }
  return c;
}

// The chain's point at arc length s (taken modulo the length).
void PointAt(const PointMatrix& p, const Chain& c, double s, float* x, float* y) {
  const double len = c.length();
  if (len <= 0) {
    *x = p(c.begin, 0), *y = p(c.begin, 1);
    return;
  }
  s = std::fmod(s, len);
  if (s < 0) s += len;
  int i = static_cast<int>(std::upper_bound(c.cum.begin(), c.cum.end(), s) - c.cum.begin()) - 1;
  i = std::clamp(i, 0, c.n - 1);
  const double seg = c.cum[i + 1] - c.cum[i];
  const double t = seg > 0 ? (s - c.cum[i]) / seg : 0.0;
  const int a = c.begin + i, b = c.begin + (i + 1) % c.n;
  *x = static_cast<float>(p(a, 0) + t * (p(b, 0) - p(a, 0)));
  *y = static_cast<float>(p(a, 1) + t * (p(b, 1) - p(a, 1)));
}

// Longest strictly increasing subsequence of v (indices into v); among the longest, the one whose
// steps best match `step` per unit of pos (the nodes' block positions: so that of two swapped nodes
// the one nearer its place is kept). O(n^2), run only on sequences that are out of order.
std::vector<int> LongestIncreasing(const std::vector<double>& v, const std::vector<int>& pos, double step,
                                   double min_step) {
  const int n = static_cast<int>(v.size());
  std::vector<int> len(n, 1), prev(n, -1);
  std::vector<double> cost(n, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < i; ++j) {
      if (!(v[i] - v[j] >= std::max(1e-9, min_step * (pos[i] - pos[j])))) continue;
      const double e = v[i] - v[j] - step * (pos[i] - pos[j]);
      const double c = cost[j] + e * e;
      if (len[j] + 1 > len[i] || (len[j] + 1 == len[i] && c < cost[i])) len[i] = len[j] + 1, cost[i] = c, prev[i] = j;
    }
  }
  int end = -1;
  for (int i = 0; i < n; ++i)
    if (end < 0 || len[i] > len[end] || (len[i] == len[end] && cost[i] < cost[end])) end = i;
  std::vector<int> out;
  for (int i = end; i >= 0; i = prev[i]) out.push_back(i);
  std::reverse(out.begin(), out.end());
  return out;
}

// Longest cyclically monotone subsequence of the arc positions `a` (a cyclic sequence, positions in
// [0, len)) in direction d: returns the kept indices in sequence order starting anywhere.
std::vector<int> LongestCyclicRun(const std::vector<double>& a, const std::vector<int>& seq, int block_size,
                                  double len, int d, double min_gap_fraction) {
  const int n = static_cast<int>(a.size());
  if (n <= 1) {
    std::vector<int> all(n);
    std::iota(all.begin(), all.end(), 0);
    return all;
  }
  auto value = [&](int i, int start) {
    double w = d * (a[i] - a[start]);
    w = std::fmod(w, len);
    if (w < 0) w += len;
    return w;
  };
  // Kept nodes must leave room for the nodes between them (in id order): consecutive kept nodes
  // k positions apart in the block lie at least min_step * k apart along the part, so that nodes
  // piled up in one place (e.g. NG nodes that lost their inputs) are spread out again.
  const double min_step = min_gap_fraction * len / std::max(1, block_size);
  auto room = [&](int i, int j, double w) {  // w: arc from i to j in direction d
    const int k = (seq[j] - seq[i] + block_size) % block_size;
    return w >= std::max(1e-9, min_step * (k == 0 ? block_size : k));
  };
  // Fast path: already cyclically monotone (at most one descent, at the wrap) with room everywhere.
  {
    int descents = 0;
    bool ok = true;
    for (int i = 0; i < n && ok; ++i) {
      const int j = (i + 1) % n;
      descents += value(j, 0) <= value(i, 0);
      ok = room(i, j, value(j, i));
    }
    if (ok && descents <= 1) {
      std::vector<int> all(n);
      std::iota(all.begin(), all.end(), 0);
      return all;
    }
  }
  // Every rotation; the values are spread over block positions (seq), so the expected arc step per
  // block position is len / block_size.
  std::vector<int> best;
  double best_cost = 0;
  std::vector<double> v(n);
  const double step = len / std::max(1, block_size);
  // Rotation starts: just after every descent (where a cyclic run can begin) and a few evenly spaced
  // ones, at most kMaxStarts (each an O(n^2) pass).
  constexpr int kMaxStarts = 12;
  std::vector<int> starts;
  for (int i = 0; i < n && static_cast<int>(starts.size()) < kMaxStarts / 2; ++i)
    if (value((i + 1) % n, 0) <= value(i, 0)) starts.push_back((i + 1) % n);
  for (int k = 0; static_cast<int>(starts.size()) < kMaxStarts && k < kMaxStarts; ++k) starts.push_back(k * n / kMaxStarts);
  std::sort(starts.begin(), starts.end());
  starts.erase(std::unique(starts.begin(), starts.end()), starts.end());
  for (int start : starts) {
    // Block positions relative to the start (the kept run's arc steps are compared with step per
    // block position).
    std::vector<int> pos(n);
    for (int j = 0; j < n; ++j) {
      const int i = (start + j) % n;
      v[j] = value(i, start);
      pos[j] = (seq[i] - seq[start] + block_size) % block_size;
    }
    std::vector<int> run = LongestIncreasing(v, pos, step, min_step);
    double c = 0;
    for (size_t r = 1; r < run.size(); ++r) {
      const double e = v[run[r]] - v[run[r - 1]] - step * (pos[run[r]] - pos[run[r - 1]]);
      c += e * e;
    }
    if (run.size() > best.size() || (run.size() == best.size() && c < best_cost)) {
      for (int& r : run) r = (start + r) % n;
      best = std::move(run);
      best_cost = c;
    }
  }
  return best;
}

// Twice the signed area of the closed chain (shoelace).
double TwiceArea(const PointMatrix& p, int begin, int end) {
  double a = 0;
  for (int i = begin; i < end; ++i) {
    const int j = i + 1 < end ? i + 1 : begin;
    a += static_cast<double>(p(i, 0)) * p(j, 1) - static_cast<double>(p(j, 0)) * p(i, 1);
  }
  return a;
}

// Arc positions (along the chain, ascending) of the vertices of the chain simplified to within
// `tolerance` px (Douglas-Peucker on the closed chain).
std::vector<double> OutlineVertices(const PointMatrix& p, const Chain& c, double tolerance) {
  std::vector<cv::Point2f> pts(c.n);
  for (int i = 0; i < c.n; ++i) pts[i] = {p(c.begin + i, 0), p(c.begin + i, 1)};
  std::vector<cv::Point2f> out;
  cv::approxPolyDP(pts, out, tolerance, true);
  // approxPolyDP returns points of the chain; find their indices (in chain order).
  std::vector<double> arcs;
  int j = 0;
  for (const cv::Point2f& q : out) {
    for (int k = 0; k < c.n; ++k, j = (j + 1) % c.n)
      if (pts[j] == q) break;
    arcs.push_back(c.cum[j]);
  }
  std::sort(arcs.begin(), arcs.end());
  arcs.erase(std::unique(arcs.begin(), arcs.end()), arcs.end());
  return arcs;
}

}  // namespace

bool IsThinPart(const PointMatrix& points, const std::vector<int>& part_starts, int p, const NodeOrderParams& params) {
  if (!(params.thin_width_fraction > 0) || p < 1 || p + 1 >= static_cast<int>(part_starts.size())) return false;
  auto width = [&](int q) {
    const int b = part_starts[q], e = part_starts[q + 1];
    if (e - b < 3) return 0.0;
    const Chain c = MakeChain(points, b, e);
    return c.length() > 0 ? std::abs(TwiceArea(points, b, e)) / c.length() : 0.0;
  };
  return width(p) < params.thin_width_fraction * width(0);
}

namespace {

// The chains of the first m parts that have at least two samples.
std::vector<Chain> PartChains(const PointMatrix& points, const std::vector<int>& part_starts, int m) {
  std::vector<Chain> chains;
  for (int p = 0; p < m; ++p) {
    if (part_starts[p + 1] - part_starts[p] >= 2) chains.push_back(MakeChain(points, part_starts[p], part_starts[p + 1]));
  }
  return chains;
}

// Each node's nearest chain sample: its part (label), its index in that part's chain and the
// distance; part_dist[i * m + p] = node i's squared distance to part p (coarse samples only).
struct NearestSamples {
  std::vector<int> label, index;
  std::vector<float> dist;
  std::vector<float> part_dist;
};

NearestSamples FindNearestSamples(const PointMatrix& points, const std::vector<Chain>& chains,
                                  const PointMatrix& nodes) {
  const int K = static_cast<int>(nodes.rows());
  const int m = static_cast<int>(chains.size());
  NearestSamples r;
  r.label.resize(K);
  r.index.resize(K);
  r.dist.resize(K);
  r.part_dist.assign(static_cast<size_t>(K) * m, std::numeric_limits<float>::max());
  // Coarse pass over every kCoarse-th sample, then the samples around the best (chains are 0.5 px
  // apart: the nearest is found to within a pixel at a quarter of the cost).
  constexpr int kCoarse = 4;
  for (int i = 0; i < K; ++i) {
    const float x = nodes(i, 0), y = nodes(i, 1);
    float best = std::numeric_limits<float>::max();
    for (int p = 0; p < m; ++p) {
      const Chain& c = chains[p];
      for (int j = 0; j < c.n; j += kCoarse) {
        const float dx = points(c.begin + j, 0) - x, dy = points(c.begin + j, 1) - y;
        const float d = dx * dx + dy * dy;
        if (d < r.part_dist[i * m + p]) r.part_dist[i * m + p] = d;
        if (d < best) best = d, r.label[i] = p, r.index[i] = j;
      }
    }
    const Chain& c = chains[r.label[i]];
    const int j0 = r.index[i];
    for (int o = -kCoarse + 1; o < kCoarse; ++o) {
      const int j = ((j0 + o) % c.n + c.n) % c.n;
      const float dx = points(c.begin + j, 0) - x, dy = points(c.begin + j, 1) - y;
      const float d = dx * dx + dy * dy;
      if (d < best) best = d, r.index[i] = j;
    }
    r.dist[i] = std::sqrt(best);
  }
  return r;
}

// How many nodes each part's block may hold, and which parts are thin (placed on their outline).
struct BlockLimits {
  std::vector<int> mins, maxs;                // block size bounds per part
  std::vector<std::vector<double>> vertices;  // thin parts: arc positions of their outline's vertices
  std::vector<bool> thin;                     // per part
};

BlockLimits ChooseBlockLimits(const PointMatrix& points, const std::vector<int>& part_starts,
                              const std::vector<Chain>& chains, int K, const NodeOrderParams& params) {
  const int m = static_cast<int>(chains.size());
  double total = 0;
  for (const Chain& c : chains) total += c.length();
  BlockLimits l;
  l.mins.assign(m, 1);
  for (int p = 0; p < m; ++p) {
    const double share = total > 0 ? K * chains[p].length() / total : double(K) / m;
    l.mins[p] = std::max(params.min_block, static_cast<int>(std::lround(params.min_block_fraction * share)));
  }
  // Thin parts (not the largest): as many nodes as their outline has vertices, no more.
  l.maxs.assign(m, K);
  l.vertices.resize(m);
  l.thin.assign(m, false);
  for (int p = 1; p < m; ++p) {
    const Chain& c = chains[p];
    if (!IsThinPart(points, part_starts, p, params)) continue;
    l.thin[p] = true;
    l.vertices[p] = OutlineVertices(points, c, params.thin_tolerance_px);
    const double share = total > 0 ? K * c.length() / total : double(K) / m;
    const int n = std::clamp(static_cast<int>(l.vertices[p].size()), params.min_block,
                             std::max(params.min_block, static_cast<int>(std::lround(share))));
    l.mins[p] = l.maxs[p] = n;
  }
  // Minimums that do not fit: even shares, no thin parts.
  if (std::accumulate(l.mins.begin(), l.mins.end(), 0) > K) {
    std::fill(l.mins.begin(), l.mins.end(), std::max(1, K / m));
    std::fill(l.maxs.begin(), l.maxs.end(), K);
    std::fill(l.thin.begin(), l.thin.end(), false);
  }
  return l;
}

// What the block assignment of step 1 works on.
struct BlockProblem {
  const PointMatrix& points;
  const std::vector<Chain>& chains;
  const PointMatrix& nodes;
  const NearestSamples& near;
  const BlockLimits& limits;
  int K = 0, m = 0;
};

// Score of an impossible split.
constexpr double kNone = -1e300;

// The first block starts where the nodes' labels change (an optimal cut lies at a change unless a
// minimum size binds): at most K starts, usually a few.
std::vector<int> FirstBlockStarts(const BlockProblem& b) {
  const int K = b.K, m = b.m;
  const std::vector<int>& label = b.near.label;
  std::vector<int> cuts;
  for (int i = 0; i < K; ++i)
    if (label[i] != label[(i + K - 1) % K]) cuts.push_back(i);
  // A thin part's block (ending just before a cut, when the largest part's block starts there)
  // may lie where no label changes: round the node nearest to it.
  for (int p = 1; p < m; ++p) {
    if (!b.limits.thin[p]) continue;
    double cx = 0, cy = 0;
    const Chain& c = b.chains[p];
    for (int j = 0; j < c.n; ++j) cx += b.points(c.begin + j, 0), cy += b.points(c.begin + j, 1);
    cx /= std::max(1, c.n), cy /= std::max(1, c.n);
    auto near = [&](int i) {
      return std::sqrt(static_cast<double>(b.near.part_dist[i * m + p])) +
             0.1 * std::hypot(b.nodes(i, 0) - cx, b.nodes(i, 1) - cy);
    };
    int nearest = 0;
    for (int i = 1; i < K; ++i)
      if (near(i) < near(nearest)) nearest = i;
    for (int o = 1; o <= b.limits.maxs[p]; ++o) cuts.push_back((nearest + o) % K);
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  if (cuts.empty()) cuts.push_back(0);
  return cuts;
}

// Mean of each chain's samples.
std::vector<cv::Point2d> ChainCentres(const PointMatrix& points, const std::vector<Chain>& chains) {
  std::vector<cv::Point2d> centre(chains.size());
  for (size_t p = 0; p < chains.size(); ++p) {
    const Chain& c = chains[p];
    for (int j = 0; j < c.n; ++j) centre[p] += cv::Point2d(points(c.begin + j, 0), points(c.begin + j, 1));
    centre[p] *= 1.0 / std::max(1, c.n);
  }
  return centre;
}

// pre[p][t]: score of the ids c0 .. c0 + t - 1 (cyclic) all in part p's block. Score: nodes kept on
// the part they lie on; ties (e.g. a thin part no node lies on yet) broken by the nodes' distances
// to their block's part (at most 0.1 in all, below one node). (For a thin part, plus a tenth of the
// distance to its centre: of nodes equally near it, those facing its middle, so that the largest
// part gives up no nodes round its corners.)
void PrefixScores(const BlockProblem& b, const std::vector<cv::Point2d>& centre, int c0,
                  std::vector<std::vector<double>>* pre) {
  const int K = b.K, m = b.m;
  const double tie = 1e-3 / std::max(1, K);
  for (int p = 0; p < m; ++p) {
    (*pre)[p][0] = 0;
    for (int t = 0; t < K; ++t) {
      const int id = (c0 + t) % K;
      double d = std::sqrt(static_cast<double>(b.near.part_dist[id * m + p]));
      if (b.limits.thin[p]) d += 0.1 * std::hypot(b.nodes(id, 0) - centre[p].x, b.nodes(id, 1) - centre[p].y);
      d = std::min(100.0, d);
      (*pre)[p][t + 1] = (*pre)[p][t] + (b.near.label[id] == p) - tie * d;
    }
  }
}

// Dynamic programme over the blocks in the order perm: best[k][t] = the best score of blocks
// 0..k covering the first t ids (kNone: impossible), from[k][t] = where block k then starts.
void BestSplits(const BlockProblem& b, const std::vector<int>& perm, const std::vector<std::vector<double>>& pre,
                std::vector<std::vector<double>>* best, std::vector<std::vector<int>>* from) {
  const int K = b.K;
  const std::vector<int>& mins = b.limits.mins;
  const std::vector<int>& maxs = b.limits.maxs;
  for (int k = 0; k < b.m; ++k) {
    const int q = perm[k];
    double run_max = kNone;
    int run_arg = -1;
    for (int t = 0; t <= K; ++t) {
      // Block k covers [t', t) with mins[q] <= t - t' <= maxs[q].
      const int tp = t - mins[q];
      if (maxs[q] >= K) {
        if (tp >= 0) {
          const double cand = k == 0 ? (tp == 0 ? 0 : kNone) : (*best)[k - 1][tp];
          if (cand > kNone && cand - pre[q][tp] > run_max) run_max = cand - pre[q][tp], run_arg = tp;
        }
      } else {
        run_max = kNone, run_arg = -1;
        for (int u = std::max(0, t - maxs[q]); u <= tp; ++u) {
          const double cand = k == 0 ? (u == 0 ? 0 : kNone) : (*best)[k - 1][u];
          if (cand > kNone && cand - pre[q][u] > run_max) run_max = cand - pre[q][u], run_arg = u;
        }
      }
      (*best)[k][t] = run_max > kNone ? run_max + pre[q][t] : kNone;
      (*from)[k][t] = run_arg;
    }
  }
}

// Step 1: one cyclically contiguous run of ids per part (node ids per part, in id order, cyclic),
// maximising the nodes already on it, over every first-block start and order of the parts after
// the first.
std::vector<std::vector<int>> AssignBlocks(const BlockProblem& b) {
  const int K = b.K, m = b.m;
  std::vector<std::vector<int>> blocks(m);
  if (m == 1) {
    blocks[0].resize(K);
    std::iota(blocks[0].begin(), blocks[0].end(), 0);
    return blocks;
  }
  std::vector<int> perm(m);
  std::iota(perm.begin(), perm.end(), 0);
  const std::vector<cv::Point2d> centre = ChainCentres(b.points, b.chains);
  std::vector<std::vector<double>> pre(m, std::vector<double>(K + 1));
  std::vector<std::vector<double>> best(m, std::vector<double>(K + 1));
  // Rows sized one by one: copying one std::vector<int>(K + 1) into m rows trips GCC 12's
  // -Wfree-nonheap-object false positive here.
  std::vector<std::vector<int>> from(m);
  for (std::vector<int>& row : from) row.assign(K + 1, 0);
  double best_score = kNone;
  int best_c0 = 0;
  std::vector<int> best_perm = perm, best_cuts;
  const std::vector<int> cuts = FirstBlockStarts(b);
  do {
    for (int c0 : cuts) {
      PrefixScores(b, centre, c0, &pre);
      BestSplits(b, perm, pre, &best, &from);
      if (best[m - 1][K] > best_score) {
        best_score = best[m - 1][K];
        best_c0 = c0;
        best_perm = perm;
        best_cuts.assign(m + 1, 0);
        best_cuts[m] = K;
        for (int k = m - 1; k >= 0; --k) best_cuts[k] = from[k][best_cuts[k + 1]];
      }
    }
  } while (std::next_permutation(perm.begin() + 1, perm.end()));
  for (int k = 0; k < m; ++k)
    for (int t = best_cuts[k]; t < best_cuts[k + 1]; ++t) blocks[best_perm[k]].push_back((best_c0 + t) % K);
  return blocks;
}

// A block's candidate anchors: its nodes lying on its part, within anchor_px.
struct Anchors {
  std::vector<int> seq;     // positions in the block of the candidate nodes
  std::vector<double> arc;  // their arc positions along the part
};

std::vector<Anchors> CollectAnchors(const std::vector<Chain>& chains, const std::vector<std::vector<int>>& blocks,
                                    const NearestSamples& near, const std::vector<bool>& thin, double anchor_px) {
  const int m = static_cast<int>(chains.size());
  std::vector<Anchors> cand(m);
  for (int p = 0; p < m; ++p) {
    if (thin[p]) continue;  // placed on its outline's vertices
    for (int q = 0; q < static_cast<int>(blocks[p].size()); ++q) {
      const int id = blocks[p][q];
      if (near.label[id] == p && near.dist[id] <= anchor_px) {
        cand[p].seq.push_back(q);
        cand[p].arc.push_back(chains[p].cum[near.index[id]]);
      }
    }
  }
  return cand;
}

// Direction: the one in which the candidates' arcs descend least often (ascending runs), summed
// over the blocks; a tie keeps the hint.
int ChooseDirection(const std::vector<Anchors>& cand, int hint) {
  long descents[2] = {0, 0};
  for (const Anchors& a : cand) {
    const int n = static_cast<int>(a.arc.size());
    for (int i = 0; i < n && n > 2; ++i) {
      const double step = a.arc[(i + 1) % n] - a.arc[i];
      descents[0] += step < 0;
      descents[1] += step > 0;
    }
  }
  return descents[0] < descents[1] ? 1 : descents[1] < descents[0] ? -1 : hint;
}

// Arc positions for c nodes on a thin part's outline: its vertices, the longest gaps split while
// there are fewer than c, an even subset when there are more.
std::vector<double> OutlineTargets(const std::vector<double>& vertices, int c, double len) {
  std::vector<double> t = vertices;
  if (t.empty()) t.push_back(0.0);
  while (static_cast<int>(t.size()) < c) {
    int g = 0;
    double gl = -1;
    for (int i = 0; i < static_cast<int>(t.size()); ++i) {
      const double next = i + 1 < static_cast<int>(t.size()) ? t[i + 1] : t[0] + len;
      if (next - t[i] > gl) gl = next - t[i], g = i;
    }
    t.insert(t.begin() + g + 1, t[g] + gl / 2);
  }
  if (static_cast<int>(t.size()) > c) {
    std::vector<double> sub(c);
    for (int i = 0; i < c; ++i) sub[i] = t[static_cast<size_t>(i) * t.size() / c];
    t = std::move(sub);
  }
  return t;
}

// A thin part's block onto its outline's targets in direction d, in the rotation nearest the nodes.
void PlaceOnOutline(const PointMatrix& points, const Chain& chain, const std::vector<double>& vertices,
                    const std::vector<int>& block, int d, PointMatrix* nodes, NodeOrderResult* result) {
  const int c = static_cast<int>(block.size());
  const std::vector<double> t = OutlineTargets(vertices, c, chain.length());
  std::vector<cv::Point2f> target(c);
  for (int i = 0; i < c; ++i) PointAt(points, chain, t[i], &target[i].x, &target[i].y);
  int best_r = 0;
  double best_cost = std::numeric_limits<double>::max();
  for (int r = 0; r < c; ++r) {
    double cost = 0;
    for (int q = 0; q < c; ++q) {
      const cv::Point2f& g = target[((r + d * q) % c + c) % c];
      const double dx = (*nodes)(block[q], 0) - g.x, dy = (*nodes)(block[q], 1) - g.y;
      cost += dx * dx + dy * dy;
    }
    if (cost < best_cost) best_cost = cost, best_r = r;
  }
  for (int q = 0; q < c; ++q) {
    const cv::Point2f& g = target[((best_r + d * q) % c + c) % c];
    if ((*nodes)(block[q], 0) != g.x || (*nodes)(block[q], 1) != g.y) ++result->moved;
    (*nodes)(block[q], 0) = g.x, (*nodes)(block[q], 1) = g.y;
  }
}

// A block's nodes other than its kept anchors: evenly spaced in arc between the kept neighbours
// (no anchor: the block spread round the part from the point nearest its first node).
void PlaceBetweenAnchors(const PointMatrix& points, const Chain& chain, const std::vector<int>& block,
                         const Anchors& cand, const std::vector<int>& kept, int d, PointMatrix* nodes,
                         NodeOrderResult* result) {
  const int c = static_cast<int>(block.size());
  const double len = chain.length();
  // Kept nodes, as (block position, arc), in block order.
  std::vector<std::pair<int, double>> keep;
  for (int k : kept) keep.emplace_back(cand.seq[k], cand.arc[k]);
  std::sort(keep.begin(), keep.end());
  if (keep.empty()) {
    const float x = (*nodes)(block[0], 0), y = (*nodes)(block[0], 1);
    float best = std::numeric_limits<float>::max();
    int j0 = 0;
    for (int j = 0; j < chain.n; ++j) {
      const float dx = points(chain.begin + j, 0) - x, dy = points(chain.begin + j, 1) - y;
      if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, j0 = j;
    }
    keep.emplace_back(0, chain.cum[j0]);
    PointAt(points, chain, chain.cum[j0], &(*nodes)(block[0], 0), &(*nodes)(block[0], 1));
    ++result->moved;
  }
  const int nk = static_cast<int>(keep.size());
  for (int k = 0; k < nk; ++k) {
    const auto [q1, a1] = keep[k];
    const auto [q2, a2] = keep[(k + 1) % nk];
    const int gap = nk == 1 ? c - 1 : (q2 - q1 + c) % c - 1;
    if (gap <= 0) continue;
    double delta = std::fmod(d * (a2 - a1), len);
    if (delta < 0) delta += len;
    if (nk == 1 || delta == 0) delta = len;
    for (int r = 1; r <= gap; ++r) {
      const int id = block[(q1 + r) % c];
      PointAt(points, chain, a1 + d * delta * r / (gap + 1), &(*nodes)(id, 0), &(*nodes)(id, 1));
      ++result->moved;
    }
  }
}

}  // namespace

NodeOrderResult EnforceNodeOrder(const PointMatrix& points, const std::vector<int>& part_starts, PointMatrix* nodes,
                                 int direction_hint, const NodeOrderParams& params) {
  NodeOrderResult result;
  result.direction = direction_hint >= 0 ? 1 : -1;
  const int K = static_cast<int>(nodes->rows());
  int m = std::min(static_cast<int>(part_starts.size()) - 1, std::max(1, params.max_parts));
  if (K < 1 || m < 1 || points.rows() == 0) return result;
  std::vector<Chain> chains = PartChains(points, part_starts, m);
  m = std::min(static_cast<int>(chains.size()), K);
  if (m < 1) return result;
  chains.resize(m);
  const NearestSamples near = FindNearestSamples(points, chains, *nodes);

  // 1. Blocks: one cyclically contiguous run of ids per part, maximising the nodes already on it.
  const BlockLimits limits = ChooseBlockLimits(points, part_starts, chains, K, params);
  const std::vector<std::vector<int>> blocks = AssignBlocks({points, chains, *nodes, near, limits, K, m});

  // 2. Within each block: the nodes on their part forming the longest cyclically monotone run, in
  // the direction that keeps the most nodes over all blocks.
  const std::vector<Anchors> cand = CollectAnchors(chains, blocks, near, limits.thin, params.anchor_px);
  const int d = ChooseDirection(cand, result.direction);
  result.direction = d;
  std::vector<std::vector<int>> kept(m);
  for (int p = 0; p < m; ++p)
    kept[p] = LongestCyclicRun(cand[p].arc, cand[p].seq, static_cast<int>(blocks[p].size()), chains[p].length(), d,
                                params.min_gap_fraction);

  // 3. Every other node: evenly spaced in arc between its kept neighbours; a thin part's block on
  // its outline's vertices.
  for (int p = 0; p < m; ++p) {
    const std::vector<int>& block = blocks[p];
    if (block.empty()) continue;
    ++result.parts;
    for (int id : block) result.relabelled += near.label[id] != p;
    if (limits.thin[p]) {
      ++result.thin_parts;
      result.thin_nodes.insert(result.thin_nodes.end(), block.begin(), block.end());
      PlaceOnOutline(points, chains[p], limits.vertices[p], block, d, nodes, &result);
    } else {
      PlaceBetweenAnchors(points, chains[p], block, cand[p], kept[p], d, nodes, &result);
    }
  }
  return result;
}

}  // namespace softbench::vision
