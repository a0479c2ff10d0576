#include "vision/neural_gas.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>

#include "common/error.h"
#include "common/seeded_random.h"

namespace softbench::vision {

void NeuralGasParams::Validate() const {
  std::ostringstream p;
  if (!(lambda_initial > 0)) p << "\n  lambda_initial = " << lambda_initial << ", expected > 0";
  if (!(lambda_final > 0 && lambda_final <= lambda_initial))
    p << "\n  lambda_final = " << lambda_final << ", expected in (0, lambda_initial]";
  if (!(epsilon_initial > 0 && epsilon_initial <= 1))
    p << "\n  epsilon_initial = " << epsilon_initial << ", expected in (0, 1]";
  if (!(epsilon_final > 0 && epsilon_final <= epsilon_initial))
    p << "\n  epsilon_final = " << epsilon_final << ", expected in (0, epsilon_initial]";
  if (!(steps_per_node > 0)) p << "\n  steps_per_node = " << steps_per_node << ", expected > 0";
  if (min_steps < 1) p << "\n  min_steps = " << min_steps << ", expected >= 1";
  if (epochs < 1) p << "\n  epochs = " << epochs << ", expected >= 1";
  if (max_samples < 0) p << "\n  max_samples = " << max_samples << ", expected >= 0";
  if (!p.str().empty()) throw InputError("neural gas parameters:" + p.str());
}

NeuralGas::NeuralGas(PointMatrix initial_nodes, const NeuralGasParams& params) : params_(params) {
  params_.Validate();
  set_nodes(std::move(initial_nodes));
}

void NeuralGas::set_nodes(PointMatrix nodes) {
  if (nodes.rows() < 1 || nodes.cols() < 1) {
    throw InputError("neural gas: " + std::to_string(nodes.rows()) + " initial nodes of dimension " +
                     std::to_string(nodes.cols()) + ", expected at least 1 node of dimension >= 1");
  }
  if (!nodes.allFinite()) throw InputError("neural gas: initial nodes contain NaN or infinity");
  nodes_ = std::move(nodes);
}

double NeuralGas::Fit(const PointMatrix& samples, uint64_t run_index) {
  const int dim = static_cast<int>(nodes_.cols());
  if (samples.rows() < 1) throw InputError("neural gas: no input samples");
  if (samples.cols() != dim) {
    throw InputError("neural gas: samples of dimension " + std::to_string(samples.cols()) +
                     ", expected " + std::to_string(dim) + " like the nodes");
  }
  return params_.mode == NeuralGasMode::kBatch ? FitBatch(samples) : FitOnline(samples, run_index);
}

namespace {
// Ranks beyond kCut * lambda get a weight below exp(-kCut) < 1% of the winner's: skipped, so
// each input costs r distances plus the insertion of a few nearest nodes, not a full sort.
constexpr double kCut = 5.0;
// Below this many nodes a plain scan is as fast as the grid.
constexpr int kGridMinNodes = 24;

// Distances from v to the r nodes in `w` into dist; the kmax nearest node ids, nearest first, into
// order (ties broken by the lower id). Returns the distance to the nearest.
inline float RankNearest(const float* v, const float* w, int r, int dim, int kmax, float* dist, int* order) {
  int found = 0;
  for (int i = 0; i < r; ++i) {
    const float* wi = w + static_cast<size_t>(i) * dim;
    float s = 0;
    for (int k = 0; k < dim; ++k) {
      const float d = v[k] - wi[k];
      s += d * d;
    }
    dist[i] = s;
    if (found == kmax && s >= dist[order[kmax - 1]]) continue;
    int pos = found < kmax ? found++ : kmax - 1;
    while (pos > 0 && dist[order[pos - 1]] > s) {
      order[pos] = order[pos - 1];
      --pos;
    }
    order[pos] = i;
  }
  return dist[order[0]];
}

// Uniform grid over 2-D nodes, for the nearest nodes of an input without scanning every node: the
// batch epochs would otherwise cost inputs x nodes, which grows with the square of the contour length.
// Each cell keeps the list of nodes in its 3x3 neighbourhood, so most queries are one short loop.
class NodeGrid {
 public:
  // Cells span the first two coordinates; distances use all `dim` (>= 2), so a node outside the 3x3
  // neighbourhood is still at least a cell away and the exactness test below holds.
  void Build(const float* w, int r, int dim) {
    w_ = w;
    r_ = r;
    dim_ = dim;
    float x0 = w[0], x1 = w[0], y0 = w[1], y1 = w[1];
    for (int i = 1; i < r; ++i) {
      x0 = std::min(x0, w[dim * i]), x1 = std::max(x1, w[dim * i]);
      y0 = std::min(y0, w[dim * i + 1]), y1 = std::max(y1, w[dim * i + 1]);
    }
    // About one or two nodes per cell along a contour.
    cell_ = std::max(1.0f, 0.5f * std::sqrt(std::max(1.0f, x1 - x0) * std::max(1.0f, y1 - y0) / r));
    ox_ = x0 - cell_;
    oy_ = y0 - cell_;
    nx_ = static_cast<int>((x1 - x0) / cell_) + 3;
    ny_ = static_cast<int>((y1 - y0) / cell_) + 3;
    // Nodes per cell, then per 3x3 neighbourhood (counting sort twice).
    const size_t cells = static_cast<size_t>(nx_) * ny_;
    std::vector<int> count(cells, 0);
    cell_of_.resize(r);
    for (int i = 0; i < r; ++i) ++count[cell_of_[i] = Cell(w[dim * i], w[dim * i + 1])];
    start_.assign(cells + 1, 0);
    for (int cy = 0; cy < ny_; ++cy)
      for (int cx = 0; cx < nx_; ++cx) {
        int n = 0;
        for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
          for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) n += count[y * nx_ + x];
        start_[cy * nx_ + cx + 1] = n;
      }
    for (size_t c = 1; c <= cells; ++c) start_[c] += start_[c - 1];
    ids_.resize(start_[cells]);
    std::vector<int> fill(start_.begin(), start_.end() - 1);
    for (int i = 0; i < r; ++i) {
      const int cx = cell_of_[i] % nx_, cy = cell_of_[i] / nx_;
      for (int y = std::max(0, cy - 1); y <= std::min(ny_ - 1, cy + 1); ++y)
        for (int x = std::max(0, cx - 1); x <= std::min(nx_ - 1, cx + 1); ++x) ids_[fill[y * nx_ + x]++] = i;
    }
  }

  // The kmax nearest nodes to v, nearest first, in order/od; returns how many were found (>= 1). The
  // winner is exact: when the nearest node of the 3x3 neighbourhood is farther than one cell (so a
  // node outside could be nearer), every node is scanned. Lower ranks come from the neighbourhood
  // (nodes beyond it are more than a cell away and would get negligible weights).
  int Rank(const float* v, int kmax, int* order, float* od) const {
    const int cx = static_cast<int>(std::floor((v[0] - ox_) / cell_));
    const int cy = static_cast<int>(std::floor((v[1] - oy_) / cell_));
    if (cx >= 0 && cy >= 0 && cx < nx_ && cy < ny_) {
      const int c = cy * nx_ + cx;
      const int found = Scan(v, &ids_[0] + start_[c], start_[c + 1] - start_[c], kmax, order, od);
      if (found > 0 && od[0] <= cell_ * cell_) return found;
    }
    all_.resize(r_);
    for (int i = 0; i < r_; ++i) all_[i] = i;
    return Scan(v, all_.data(), r_, kmax, order, od);
  }

 private:
  int Scan(const float* v, const int* ids, int n, int kmax, int* order, float* od) const {
    int found = 0;
    for (int k = 0; k < n; ++k) {
      const int i = ids[k];
      const float* wi = w_ + static_cast<size_t>(i) * dim_;
      float d = 0;
      for (int c = 0; c < dim_; ++c) d += (v[c] - wi[c]) * (v[c] - wi[c]);
      if (found == kmax && (d > od[kmax - 1] || (d == od[kmax - 1] && i > order[kmax - 1]))) continue;
      int pos = found < kmax ? found++ : kmax - 1;
      while (pos > 0 && (od[pos - 1] > d || (od[pos - 1] == d && order[pos - 1] > i))) {
        order[pos] = order[pos - 1];
        od[pos] = od[pos - 1];
        --pos;
      }
      order[pos] = i;
      od[pos] = d;
    }
    return found;
  }
  int Cell(float x, float y) const {
    const int cx = std::clamp(static_cast<int>((x - ox_) / cell_), 0, nx_ - 1);
    const int cy = std::clamp(static_cast<int>((y - oy_) / cell_), 0, ny_ - 1);
    return cy * nx_ + cx;
  }
  const float* w_ = nullptr;
  int r_ = 0, dim_ = 2;
  float cell_ = 1, ox_ = 0, oy_ = 0;
  int nx_ = 1, ny_ = 1;
  std::vector<int> start_, ids_, cell_of_;
  mutable std::vector<int> all_;
};

}  // namespace

double NeuralGas::FitBatch(const PointMatrix& samples) {
  const int r = static_cast<int>(nodes_.rows());
  const int dim = static_cast<int>(nodes_.cols());
  const int n = static_cast<int>(samples.rows());
  const int stride = params_.max_samples > 0 ? std::max(1, (n + params_.max_samples - 1) / params_.max_samples) : 1;
  const int epochs = params_.epochs;
  std::vector<float> dist(r);
  std::vector<int> order(r);
  acc_.resize(r, dim);
  weight_.resize(r);
  NodeGrid grid;
  double last_error = 0;
  for (int e = 0; e < epochs; ++e) {
    // Range and step size decay over the epochs (Martinetz 1993, eq. 13).
    const double frac = epochs > 1 ? static_cast<double>(e) / (epochs - 1) : 1.0;
    const double lambda = params_.lambda_initial * std::pow(params_.lambda_final / params_.lambda_initial, frac);
    const double epsilon = params_.epsilon_initial * std::pow(params_.epsilon_final / params_.epsilon_initial, frac);
    const int kmax = std::min(r, 1 + static_cast<int>(kCut * lambda));
    float h[64];
    const int kh = std::min(kmax, 64);
    for (int k = 0; k < kh; ++k) h[k] = static_cast<float>(std::exp(-k / lambda));
    acc_.setZero();
    std::fill(weight_.begin(), weight_.end(), 0.f);
    double err = 0;
    long used = 0;
    // Every input votes for its ranked nodes with weight exp(-k / lambda) (eq. 12 summed over inputs).
    // Nodes are found through a grid on their first two coordinates (exact winner).
    const bool use_grid = dim >= 2 && r >= kGridMinNodes;
    if (use_grid) grid.Build(nodes_.data(), r, dim);
    for (int j = 0; j < n; j += stride, ++used) {
      const float* v = samples.data() + static_cast<size_t>(j) * dim;
      int kfound = kh;
      if (use_grid) {
        kfound = grid.Rank(v, kh, order.data(), dist.data());
        err += dist[0];
      } else {
        err += RankNearest(v, nodes_.data(), r, dim, kh, dist.data(), order.data());
      }
      for (int k = 0; k < kfound; ++k) {
        float* a = acc_.data() + static_cast<size_t>(order[k]) * dim;
        for (int c = 0; c < dim; ++c) a[c] += h[k] * v[c];
        weight_[order[k]] += h[k];
      }
    }
    // Each node moves a fraction epsilon towards the weighted mean of its inputs.
    for (int i = 0; i < r; ++i) {
      if (weight_[i] <= 0) continue;
      float* wi = nodes_.data() + static_cast<size_t>(i) * dim;
      const float* a = acc_.data() + static_cast<size_t>(i) * dim;
      for (int c = 0; c < dim; ++c) wi[c] += static_cast<float>(epsilon) * (a[c] / weight_[i] - wi[c]);
    }
    last_error = err / static_cast<double>(used);
  }
  return last_error;
}

double NeuralGas::FitOnline(const PointMatrix& samples, uint64_t run_index) {
  const int r = static_cast<int>(nodes_.rows());
  const int dim = static_cast<int>(nodes_.cols());
  const int n = static_cast<int>(samples.rows());
  const long t_max = std::max<long>(params_.min_steps, std::lround(params_.steps_per_node * r));
  SeededRandom rng(params_.seed ^ (0xD1B54A32D192ED03ull * (run_index + 1)));

  std::vector<float> dist(r);
  std::vector<int> order(r);
  float* w = nodes_.data();
  const float* data = samples.data();
  const double lambda_ratio = params_.lambda_final / params_.lambda_initial;
  const double epsilon_ratio = params_.epsilon_final / params_.epsilon_initial;
  const long tail_start = t_max - std::max<long>(1, t_max / 10);
  double tail_error = 0;
  const double lambda_step = std::pow(lambda_ratio, 1.0 / static_cast<double>(t_max));
  const double epsilon_step = std::pow(epsilon_ratio, 1.0 / static_cast<double>(t_max));
  double lambda_t = params_.lambda_initial;
  double epsilon_t = params_.epsilon_initial;
  for (long t = 0; t < t_max; ++t) {
    // Exponentially decaying range and step size (Martinetz 1993, eq. 13).
    // (kept as running products: one exp per step instead of two pows).
    const double lambda = lambda_t;
    const double epsilon = epsilon_t;
    lambda_t *= lambda_step;
    epsilon_t *= epsilon_step;
    const float* v = data + static_cast<size_t>(rng.Index(n)) * dim;

    // Ranks of the nearest kmax nodes (k_i of eq. 12).
    const int kmax = std::min(r, 1 + static_cast<int>(kCut * lambda));
    RankNearest(v, w, r, dim, kmax, dist.data(), order.data());
    if (t >= tail_start) tail_error += dist[order[0]];

    // Move each ranked node towards the input (eq. 12).
    const double decay = std::exp(-1.0 / lambda);
    double h_k = epsilon;
    for (int k = 0; k < kmax; ++k, h_k *= decay) {
      const float h = static_cast<float>(h_k);
      float* wi = w + static_cast<size_t>(order[k]) * dim;
      for (int c = 0; c < dim; ++c) wi[c] += h * (v[c] - wi[c]);
    }
  }
  return tail_error / static_cast<double>(t_max - tail_start);
}

}  // namespace softbench::vision
