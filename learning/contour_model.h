#pragma once
// One object's deformation model (Cretu et al. 2012, Sec. II-C): the trained network with the input and
// output ranges it was trained with, so that it maps raw interaction parameters (P1..P3 encoder counts,
// F1..F3 strain counts) straight to contour nodes in pixels. A folder of saved models is the database
// of object models (learning/model_store.h).
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "dataset/dataset.h"
#include "learning/contour_resampling.h"
#include "learning/mlp.h"
#include "learning/normalization.h"
#include "learning/samples.h"
#include "learning/scg_trainer.h"

namespace softbench::learning {

// Where a model came from, stored in its file.
struct TrainingProvenance {
  std::string dataset;          // dataset folder the samples came from (train stores it absolute)
  std::string track;            // track file the contours came from (train stores it absolute)
  std::string grid;             // grid points appended as extra nodes; empty when none
  std::string split = "random"; // "random" or "cycle"
  int skip_cycles = 0;          // leading squeeze cycles left out (the object settling into the hand)
  uint64_t seed = 0;            // seed of the split and the initial weights
  int epochs = 0;               // SCG iterations done
  std::string status;           // how training ended (ToString(ScgStatus))
  double train_mse = 0;         // MSE on normalised outputs, training set
  double test_mse = 0;          // MSE on normalised outputs, test set (NaN when there is none)
  int train_samples = 0;        // number of training samples
  int test_samples = 0;         // number of test samples
  double seconds = 0;           // wall time of training, s
};

struct ContourModel {
  std::string object;                  // object name (dataset.json `object`)
  int node_count = 0;                  // tracked contour nodes K; the network has 2K outputs
  Mlp network;                         // 6 → hidden → 2K, on normalised values
  Normalization input_normalization;   // p1..f3 ranges of the training set
  Normalization output_normalization;  // node x/y ranges of the training set, px
  TrainingProvenance training;
  std::string software_version;        // software that trained it
  // How each frame's tracked nodes were turned into the network's K output nodes (kNone: as they are).
  // Part of what the outputs mean: `compare` resamples its reference nodes the same way.
  ContourResampling resampling;

  // Throws InputError naming `source` and listing every inconsistency between the fields.
  void Validate(const std::string& source) const;

  // Contours (2K × N, px: x0, y0, x1, y1, …) for raw inputs (6 × N).
  Eigen::MatrixXd Predict(const Eigen::MatrixXd& raw_inputs) const;
  // One contour as points, for raw inputs p1, p2, p3, f1, f2, f3.
  std::vector<dataset::Point2> PredictContour(const Eigen::VectorXd& raw_inputs) const;
};

// The allocation-free path for a control loop: buffers are sized once for `model` (which must outlive
// the predictor). Not thread-safe; give each thread its own.
class ContourPredictor {
 public:
  explicit ContourPredictor(const ContourModel& model);
  // x0, y0, x1, y1, … in px for raw inputs p1..f3 (6 values). The reference stays valid until the next
  // call.
  const Eigen::VectorXd& Predict(const Eigen::Ref<const Eigen::VectorXd>& raw_inputs);

 private:
  const ContourModel& model_;
  Eigen::VectorXd x_, hidden_, y_;
};

struct TrainOptions {
  int hidden = 40;          // hidden tanh units, 1..10000 (the paper uses 30–50)
  uint64_t seed = 1;        // initial weights
  ScgOptions scg;           // epochs, goal, early stopping
  ConstantVariablePolicy constant_policy = ConstantVariablePolicy::kReject;
  // An output coordinate whose training range is narrower than this (px) is normalised as if its range
  // were this wide, centred on it (0: plain min–max). Min–max alone would weigh a node that moves 0.1 px
  // 100× more than one that moves 1 px: sub-pixel jitter of nodes the fingers never move would dominate
  // the error that training minimises and reports.
  double min_output_span_px = 1.0;
  // The same for the inputs, in their raw units (encoder / strain counts; 0: plain min–max). A strain
  // gauge whose fingertip never touches the object reads offset + noise (a range of ~10 counts): min–max
  // would spread that noise over the whole [0, 1] input range and the network would fit it.
  double min_input_span = 0;

  void Validate() const;  // throws InputError listing every problem
};

struct TrainOutcome {
  ContourModel model;                 // provenance filled with epochs, status, MSEs, sample counts
  ScgResult scg;                      // full SCG result with error histories (normalised MSE)
  std::vector<std::string> warnings;  // e.g. constant variables mapped to 0.5
};

// Fits the normalisation to `train`, initialises the weights from options.seed and trains by SCG with
// `test` as the held-out set (may be empty: then no test error and no early stopping). The model's
// object and the provenance's dataset/track/split are left for the caller. Throws InputError on bad
// options, mismatched node counts, or NaN/constant variables (FitNormalization).
TrainOutcome TrainContourModel(const SampleSet& train, const SampleSet& test,
                               const TrainOptions& options, const ScgMonitor& monitor = {});

// MSE of the model on `samples` on normalised outputs, the paper's error measure.
double NormalizedMse(const ContourModel& model, const SampleSet& samples);

// How far the contours of (nearly) the same inputs disagree: over every pair of samples whose inputs,
// normalised with the model's input ranges, lie within `radius` of each other (Euclidean, 6-D), half the
// mean squared difference of their outputs. For contours = f(inputs) + noise it estimates the noise
// variance (the error no function of the six inputs can go below) plus the change of f across the
// pairs' input distances: an upper estimate that falls towards the noise variance as `radius` shrinks
// (long_blue_sponge's exact markers: 1.7e-4 at 0.02, 7e-5 at 0.005, and a network reached 5.5e-5 train /
// 8.5e-5 test). A recording whose object ends a squeeze elsewhere than it started (a ball that rolls, a
// sponge that walks out of the grasp) has a high floor at every radius: the same inputs, other contours.
struct RepeatabilityFloor {
  int pairs = 0;              // sample pairs within the radius
  double normalized_mse = 0;  // on the model's normalised outputs, comparable to the MSE (NaN: no pair)
  double rms_px = 0;          // the same as a root mean square in px (NaN: no pair)
};
RepeatabilityFloor EstimateRepeatabilityFloor(const ContourModel& model, const SampleSet& samples,
                                              double radius = 0.02);
// Root mean square error of the model's contours on `samples`, px (per coordinate).
double RmsErrorPx(const ContourModel& model, const SampleSet& samples);

}  // namespace softbench::learning
