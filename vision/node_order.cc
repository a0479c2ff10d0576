#include "vision/node_order.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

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

}  // namespace

NodeOrderResult EnforceNodeOrder(const PointMatrix& points, const std::vector<int>& part_starts, PointMatrix* nodes,
                                 int direction_hint, const NodeOrderParams& params) {
  NodeOrderResult result;
  result.direction = direction_hint >= 0 ? 1 : -1;
  const int K = static_cast<int>(nodes->rows());
  int m = std::min(static_cast<int>(part_starts.size()) - 1, std::max(1, params.max_parts));
  if (K < 1 || m < 1 || points.rows() == 0) return result;
  std::vector<Chain> chains;
  for (int p = 0; p < m; ++p) {
    if (part_starts[p + 1] - part_starts[p] >= 2) chains.push_back(MakeChain(points, part_starts[p], part_starts[p + 1]));
  }
  m = std::min(static_cast<int>(chains.size()), K);
  if (m < 1) return result;
  chains.resize(m);

  // Each node's nearest chain sample (part, index, distance).
  std::vector<int> label(K), index(K);
  std::vector<float> dist(K);
  // Coarse pass over every kCoarse-th sample, then the samples around the best (chains are 0.5 px
  // apart: the nearest is found to within a pixel at a quarter of the cost).
  constexpr int kCoarse = 4;
  for (int i = 0; i < K; ++i) {
    const float x = (*nodes)(i, 0), y = (*nodes)(i, 1);
    float best = std::numeric_limits<float>::max();
    for (int p = 0; p < m; ++p) {
      const Chain& c = chains[p];
      for (int j = 0; j < c.n; j += kCoarse) {
        const float dx = points(c.begin + j, 0) - x, dy = points(c.begin + j, 1) - y;
        const float d = dx * dx + dy * dy;
        if (d < best) best = d, label[i] = p, index[i] = j;
      }
    }
    const Chain& c = chains[label[i]];
    const int j0 = index[i];
    for (int o = -kCoarse + 1; o < kCoarse; ++o) {
      const int j = ((j0 + o) % c.n + c.n) % c.n;
      const float dx = points(c.begin + j, 0) - x, dy = points(c.begin + j, 1) - y;
      const float d = dx * dx + dy * dy;
      if (d < best) best = d, index[i] = j;
    }
    dist[i] = std::sqrt(best);
  }

  // 1. Blocks: one cyclically contiguous run of ids per part, maximising the nodes already on it.
  double total = 0;
  for (const Chain& c : chains) total += c.length();
  std::vector<int> mins(m, 1);
  for (int p = 0; p < m; ++p) {
    const double share = total > 0 ? K * chains[p].length() / total : double(K) / m;
    mins[p] = std::max(params.min_block, static_cast<int>(std::lround(params.min_block_fraction * share)));
  }
  if (std::accumulate(mins.begin(), mins.end(), 0) > K) std::fill(mins.begin(), mins.end(), std::max(1, K / m));
  std::vector<std::vector<int>> blocks(m);  // node ids per part, in id order (cyclic)
  if (m == 1) {
    blocks[0].resize(K);
    std::iota(blocks[0].begin(), blocks[0].end(), 0);
  } else {
    std::vector<int> perm(m);
    std::iota(perm.begin(), perm.end(), 0);
    constexpr int kNone = std::numeric_limits<int>::min() / 4;
    std::vector<std::vector<int>> pre(m, std::vector<int>(K + 1));
    std::vector<std::vector<int>> best(m, std::vector<int>(K + 1)), from(m, std::vector<int>(K + 1));
    int best_score = kNone, best_c0 = 0;
    std::vector<int> best_perm = perm, best_cuts;
    // The first block starts where the nodes' labels change (an optimal cut lies at a change unless
    // a minimum size binds): at most K starts, usually a few.
    std::vector<int> cuts;
    for (int i = 0; i < K; ++i)
      if (label[i] != label[(i + K - 1) % K]) cuts.push_back(i);
    if (cuts.empty()) cuts.push_back(0);
    do {
      for (int c0 : cuts) {
        for (int p = 0; p < m; ++p) {
          pre[p][0] = 0;
          for (int t = 0; t < K; ++t) pre[p][t + 1] = pre[p][t] + (label[(c0 + t) % K] == p);
        }
        for (int k = 0; k < m; ++k) {
          const int q = perm[k];
          int run_max = kNone, run_arg = -1;
          for (int t = 0; t <= K; ++t) {
            // Block k covers [t', t) with t - t' >= mins[q].
            const int tp = t - mins[q];
            if (tp >= 0) {
              const int cand = k == 0 ? (tp == 0 ? 0 : kNone) : best[k - 1][tp];
              if (cand > kNone && cand - pre[q][tp] > run_max) run_max = cand - pre[q][tp], run_arg = tp;
            }
            best[k][t] = run_max > kNone ? run_max + pre[q][t] : kNone;
            from[k][t] = run_arg;
          }
        }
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
  }

  // 2. Within each block: the nodes on their part forming the longest cyclically monotone run, in
  // the direction that keeps the most nodes over all blocks.
  struct Anchors {
    std::vector<int> seq;     // positions in the block of the candidate nodes
    std::vector<double> arc;  // their arc positions along the part
  };
  std::vector<Anchors> cand(m);
  for (int p = 0; p < m; ++p) {
    for (int q = 0; q < static_cast<int>(blocks[p].size()); ++q) {
      const int id = blocks[p][q];
      if (label[id] == p && dist[id] <= params.anchor_px) {
        cand[p].seq.push_back(q);
        cand[p].arc.push_back(chains[p].cum[index[id]]);
      }
    }
  }
  // Direction: the one in which the candidates' arcs descend least often (ascending runs), summed
  // over the blocks; a tie keeps the hint.
  long descents[2] = {0, 0};
  for (int p = 0; p < m; ++p) {
    const int n = static_cast<int>(cand[p].arc.size());
    for (int i = 0; i < n && n > 2; ++i) {
      const double step = cand[p].arc[(i + 1) % n] - cand[p].arc[i];
      descents[0] += step < 0;
      descents[1] += step > 0;
    }
  }
  const int d = descents[0] < descents[1] ? 1 : descents[1] < descents[0] ? -1 : result.direction;
  result.direction = d;
  std::vector<std::vector<int>> kept(m);
  for (int p = 0; p < m; ++p)
    kept[p] = LongestCyclicRun(cand[p].arc, cand[p].seq, static_cast<int>(blocks[p].size()), chains[p].length(), d,
                                params.min_gap_fraction);

  // 3. Every other node: evenly spaced in arc between its kept neighbours.
  for (int p = 0; p < m; ++p) {
    const std::vector<int>& block = blocks[p];
    const int c = static_cast<int>(block.size());
    if (c == 0) continue;
    ++result.parts;
    const Chain& chain = chains[p];
    const double len = chain.length();
    for (int id : block) result.relabelled += label[id] != p;
    // Kept nodes, as (block position, arc), in block order.
    std::vector<std::pair<int, double>> keep;
    for (int k : kept[p]) keep.emplace_back(cand[p].seq[k], cand[p].arc[k]);
    std::sort(keep.begin(), keep.end());
    if (keep.empty()) {
      // No node on this part: spread the block round it from the point nearest its first node.
      const float x = (*nodes)(block[0], 0), y = (*nodes)(block[0], 1);
      float best = std::numeric_limits<float>::max();
      int j0 = 0;
      for (int j = 0; j < chain.n; ++j) {
        const float dx = points(chain.begin + j, 0) - x, dy = points(chain.begin + j, 1) - y;
        if (dx * dx + dy * dy < best) best = dx * dx + dy * dy, j0 = j;
      }
      keep.emplace_back(0, chain.cum[j0]);
      PointAt(points, chain, chain.cum[j0], &(*nodes)(block[0], 0), &(*nodes)(block[0], 1));
      ++result.moved;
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
        ++result.moved;
      }
    }
  }
  return result;
}

}  // namespace softbench::vision
