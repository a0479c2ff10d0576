#include "vision/growing_neural_gas.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "common/error.h"
#include "common/seeded_random.h"

namespace softbench::vision {
namespace {

// Squared Euclidean distance between two dim-vectors.
inline float SquaredDistance(const float* a, const float* b, int dim) {
  float s = 0;
  for (int k = 0; k < dim; ++k) {
    const float d = a[k] - b[k];
    s += d * d;
  }
  return s;
}

// The network while it grows. Edges are an age matrix (-1 = no edge): GNG networks stay small
// (tens to a few hundred nodes), so a dense matrix beats any adjacency structure.
class Network {
 public:
  Network(int dim, int capacity) : dim_(dim), cap_(capacity) {
    w_.resize(static_cast<size_t>(cap_) * dim_);
    err_.assign(cap_, 0.0);
    age_.assign(static_cast<size_t>(cap_) * cap_, -1);
  }
  int size() const { return n_; }
  float* w(int i) { return &w_[static_cast<size_t>(i) * dim_]; }
  const float* w(int i) const { return &w_[static_cast<size_t>(i) * dim_]; }
  double& error(int i) { return err_[i]; }
  int& age(int i, int j) { return age_[static_cast<size_t>(i) * cap_ + j]; }

  int Add(const float* pos, double error) {
    const int i = n_++;
    std::copy(pos, pos + dim_, w(i));
    err_[i] = error;
    for (int j = 0; j < n_; ++j) age(i, j) = age(j, i) = -1;
    return i;
  }
  void Connect(int i, int j) { age(i, j) = age(j, i) = 0; }
  void Disconnect(int i, int j) { age(i, j) = age(j, i) = -1; }
  bool HasEdges(int i) {
    for (int j = 0; j < n_; ++j)
      if (age(i, j) >= 0) return true;
    return false;
  }
  // Removes node i by moving the last node into its slot.
  void Remove(int i) {
    const int last = n_ - 1;
    if (i != last) {
      std::copy(w(last), w(last) + dim_, w(i));
      err_[i] = err_[last];
      for (int j = 0; j < n_; ++j) {
        age(i, j) = age(last, j);
        age(j, i) = age(j, last);
      }
      age(i, i) = -1;
    }
    for (int j = 0; j < n_; ++j) age(last, j) = age(j, last) = -1;
    --n_;
  }

 private:
  int dim_;
  int cap_;
  int n_ = 0;
  std::vector<float> w_;
  std::vector<double> err_;
  std::vector<int> age_;
};

// Step 0: two nodes at two distinct random inputs (distinct when the data allow it).
void AddFirstTwoNodes(const PointMatrix& samples, SeededRandom* rng, Network* net) {
  const int n = static_cast<int>(samples.rows());
  const int dim = static_cast<int>(samples.cols());
  auto sample = [&](int i) { return samples.data() + static_cast<size_t>(i) * dim; };
  const int a = rng->Index(n);
  int b = rng->Index(n);
  for (int tries = 0; tries < 32 && SquaredDistance(sample(a), sample(b), dim) == 0; ++tries)
    b = rng->Index(n);
  net->Add(sample(a), 0);
  net->Add(sample(b), 0);
}

// Step 2: the nearest node s1 and the second-nearest s2, with their squared distances.
struct Winners {
  int s1 = -1, s2 = -1;
  float d1 = std::numeric_limits<float>::max(), d2 = std::numeric_limits<float>::max();
};
Winners FindWinners(Network& net, const float* x, int dim) {
  Winners r;
  for (int i = 0; i < net.size(); ++i) {
    const float d = SquaredDistance(net.w(i), x, dim);
    if (d < r.d1) {
      r.d2 = r.d1, r.s2 = r.s1;
      r.d1 = d, r.s1 = i;
    } else if (d < r.d2) {
      r.d2 = d, r.s2 = i;
    }
  }
  return r;
}

// Steps 3-5 (without the error): age the winner's edges, move it by eb and its neighbours by en.
void MoveWinnerAndNeighbours(Network* net, int s1, const float* x, int dim, float eb, float en) {
  float* w1 = net->w(s1);
  for (int k = 0; k < dim; ++k) w1[k] += eb * (x[k] - w1[k]);
  for (int j = 0; j < net->size(); ++j) {
    int& age = net->age(s1, j);
    if (age < 0) continue;
    ++age;
    net->age(j, s1) = age;
    float* wj = net->w(j);
    for (int k = 0; k < dim; ++k) wj[k] += en * (x[k] - wj[k]);
  }
}

// Step 7: drop the winner's edges older than max_edge_age, then nodes left without edges (never
// below two nodes). Only nodes that just lost an edge can have become isolated; scanning them in
// descending order keeps the indices of the rest valid (Remove moves the last node into the freed
// slot, and last_win follows it). `dropped` is scratch space kept across steps.
void DropOldEdges(Network* net, int s1, int max_edge_age, std::vector<int>* dropped, std::vector<long>* last_win) {
  dropped->clear();
  for (int j = 0; j < net->size(); ++j) {
    if (net->age(s1, j) > max_edge_age) {
      net->Disconnect(s1, j);
      dropped->push_back(j);
    }
  }
  for (auto it = dropped->rbegin(); it != dropped->rend() && net->size() > 2; ++it) {
    if (!net->HasEdges(*it)) {
      (*last_win)[*it] = (*last_win)[net->size() - 1];
      net->Remove(*it);
    }
  }
}

// Step 8's insertion: a node halfway between the node q of largest error and its neighbour f of
// largest error, their errors scaled by alpha; nothing when q has no neighbour.
void InsertNode(Network* net, int dim, double alpha, long step, std::vector<long>* last_win) {
  int q = 0;
  for (int i = 1; i < net->size(); ++i)
    if (net->error(i) > net->error(q)) q = i;
  int f = -1;
  for (int j = 0; j < net->size(); ++j) {
    if (net->age(q, j) >= 0 && (f < 0 || net->error(j) > net->error(f))) f = j;
  }
  if (f < 0) return;
  std::vector<float> mid(dim);
  for (int k = 0; k < dim; ++k) mid[k] = 0.5f * (net->w(q)[k] + net->w(f)[k]);
  net->Disconnect(q, f);
  net->error(q) *= alpha;
  net->error(f) *= alpha;
  const int r = net->Add(mid.data(), net->error(q));
  (*last_win)[r] = step;
  net->Connect(q, r);
  net->Connect(r, f);
}

// Dead units: no win in the last `window` steps (kept at two nodes at least).
void RemoveDeadNodes(Network* net, long step, long window, std::vector<long>* last_win) {
  for (int j = net->size() - 1; j >= 0 && net->size() > 2; --j) {
    if (step - (*last_win)[j] >= window) {
      (*last_win)[j] = (*last_win)[net->size() - 1];
      net->Remove(j);
    }
  }
}

// Nodes, edges (i < j) and errors of the network into the result.
void ExportNetwork(Network& net, int dim, GrowingNeuralGasResult* result) {
  result->nodes.resize(net.size(), dim);
  result->errors.resize(net.size());
  for (int i = 0; i < net.size(); ++i) {
    std::copy(net.w(i), net.w(i) + dim, result->nodes.row(i).data());
    result->errors[i] = net.error(i);
    for (int j = i + 1; j < net.size(); ++j)
      if (net.age(i, j) >= 0) result->edges.emplace_back(i, j);
  }
}

}  // namespace

void GrowingNeuralGasParams::Validate() const {
  std::ostringstream p;
  if (max_nodes < 2) p << "\n  max_nodes = " << max_nodes << ", expected >= 2";
  if (lambda < 1) p << "\n  lambda = " << lambda << ", expected >= 1";
  if (!(epsilon_b > 0 && epsilon_b <= 1)) p << "\n  epsilon_b = " << epsilon_b << ", expected in (0, 1]";
  if (!(epsilon_n >= 0 && epsilon_n <= epsilon_b))
    p << "\n  epsilon_n = " << epsilon_n << ", expected in [0, epsilon_b]";
  if (max_edge_age < 1) p << "\n  max_edge_age = " << max_edge_age << ", expected >= 1";
  if (!(alpha > 0 && alpha <= 1)) p << "\n  alpha = " << alpha << ", expected in (0, 1]";
  if (!(beta >= 0 && beta < 1)) p << "\n  beta = " << beta << ", expected in [0, 1)";
  if (!(target_error >= 0)) p << "\n  target_error = " << target_error << ", expected >= 0";
  if (settle_steps < 0) p << "\n  settle_steps = " << settle_steps << ", expected >= 0";
  if (max_steps < 1) p << "\n  max_steps = " << max_steps << ", expected >= 1";
  if (!p.str().empty()) throw InputError("growing neural gas parameters:" + p.str());
}

GrowingNeuralGasResult TrainGrowingNeuralGas(const PointMatrix& samples,
                                             const GrowingNeuralGasParams& params) {
  params.Validate();
  const int n = static_cast<int>(samples.rows());
  const int dim = static_cast<int>(samples.cols());
  if (n < 2 || dim < 1) {
    throw InputError("growing neural gas: " + std::to_string(n) + " samples of dimension " +
                     std::to_string(dim) + ", expected at least 2 samples of dimension >= 1");
  }
  if (!samples.allFinite()) throw InputError("growing neural gas: samples contain NaN or infinity");

  SeededRandom rng(params.seed);
  Network net(dim, params.max_nodes);
  const float* data = samples.data();
  auto sample = [&](int i) { return data + static_cast<size_t>(i) * dim; };
  AddFirstTwoNodes(samples, &rng, &net);

  const float eb = static_cast<float>(params.epsilon_b);
  const float en = static_cast<float>(params.epsilon_n);
  const double decay = 1.0 - params.beta;
  bool growing = true;
  long settle_left = params.settle_steps;
  double window_error = 0;  // sum of squared winner distances since the last insertion time
  GrowingNeuralGasResult result;
  result.stop = GngStop::kMaxSteps;
  long step = 0;
  std::vector<int> dropped;
  std::vector<long> last_win(params.max_nodes, 0);  // step of each node's last win
  while (step < params.max_steps) {
    ++step;
    // Step 1: draw an input signal.
    const float* x = sample(rng.Index(n));
    const Winners win = FindWinners(net, x, dim);

    // Steps 3-5: accumulate the winner's error, age its edges, move it and its neighbours.
    net.error(win.s1) += win.d1;
    window_error += win.d1;
    last_win[win.s1] = step;
    MoveWinnerAndNeighbours(&net, win.s1, x, dim, eb, en);

    // Step 6: connect winner and runner-up with a fresh edge.
    net.Connect(win.s1, win.s2);
    DropOldEdges(&net, win.s1, params.max_edge_age, &dropped, &last_win);

    // Step 8: every lambda steps, check the stop rule, then insert between the worst node and its
    // worst neighbour.
    if (growing && step % params.lambda == 0) {
      result.mean_error = window_error / params.lambda;
      window_error = 0;
      if (params.target_error > 0 && result.mean_error < params.target_error) {
        growing = false;
        result.stop = GngStop::kTargetError;
      } else if (net.size() >= params.max_nodes) {
        growing = false;
        result.stop = GngStop::kNodeBudget;
      } else {
        InsertNode(&net, dim, params.alpha, step, &last_win);
      }
    }

    // Step 9: decay every error.
    for (int i = 0; i < net.size(); ++i) net.error(i) *= decay;

    if (!growing && settle_left-- <= 0) break;
  }

  // Dead units: no win during the settle steps (or the last lambda steps without settling).
  if (params.remove_dead_nodes) {
    RemoveDeadNodes(&net, step, std::max<long>(params.settle_steps, params.lambda), &last_win);
  }
  result.steps = step;
  ExportNetwork(net, dim, &result);
  return result;
}

}  // namespace softbench::vision
