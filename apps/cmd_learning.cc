// The learning subcommands: train, predict, models (docs/learning.md). Each is a thin layer over
// learning/: it reads files, calls the library, prints results. Bad input throws InputError (exit 2).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>

#include "apps/commands.h"
#include "apps/flag_checks.h"
#include "common/atomic_output.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/number_list.h"
#include "common/output_guard.h"
#include "common/progress_bar.h"
#include "dataset/dataset.h"
#include "dataset/image_file.h"
#include "learning/comparison.h"
#include "learning/contour_metrics.h"
#include "learning/contour_model.h"
#include "learning/model_store.h"
#include "learning/prediction_io.h"
#include "learning/samples.h"
#include "learning/training_data.h"
#include "learning/training_report.h"
#include "report/overlay_image.h"

namespace softbench::apps {

namespace {

namespace fs = std::filesystem;
using learning::ContourModel;

// ---- train -------------------------------------------------------------------------------------

// The command line's defaults where they differ from the library's: a run to convergence.
learning::TrainOptions CommandLineTrainOptions() {
  learning::TrainOptions o;
  o.scg.max_epochs = 20000;
  o.min_input_span = 50;
  return o;
}

struct TrainFlags {
  std::string dataset;
  std::string track;
  std::string grid;
  std::string split = "random";
  uint64_t seed = 1;  // of the split and the initial weights
  bool allow_constant = false;
  int skip_cycles = 0;
  std::string resample = "none";
  learning::ResampleRequest resampling;  // its points and contour nodes; the mode from `resample`
  learning::TrainOptions options = CommandLineTrainOptions();
  std::string out;
};

// A relative --track or --grid is looked up in the current folder first, then in the dataset folder.
fs::path ResolveInDataset(const TrainFlags& flags, const std::string& name) {
  const fs::path dataset(flags.dataset), path(name);
  std::error_code ec;  // a name too long for the system is looked up as missing (the reader then says so)
  if (path.is_relative() && !fs::exists(path, ec) && fs::exists(dataset / path, ec)) return dataset / path;
  return path;
}

fs::path ResolveTrack(const TrainFlags& flags) {
  if (flags.track.empty()) return fs::path(flags.dataset) / "track.csv";
  return ResolveInDataset(flags, flags.track);
}

std::string Sci(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.3g", v);
  return buffer;
}

void RunTrain(const TrainFlags& flags) {
  // Read the recording (sensors → inputs, tracked contour → outputs) and split it 3/4 train, 1/4 test:
  // at random, or by whole squeeze cycles (a truly unseen test set).
  const fs::path track_path = ResolveTrack(flags);
  const fs::path grid_path = flags.grid.empty() ? fs::path() : ResolveInDataset(flags, flags.grid);
  learning::ResampleRequest resample = flags.resampling;
  resample.mode = learning::ParseResampleMode(flags.resample);
  const learning::TrainTestSets sets =
      learning::LoadTrainTestSets(flags.dataset, track_path, learning::ParseSplitMode(flags.split),
                                  flags.seed, learning::kTestFraction, grid_path, flags.skip_cycles, resample);
  const dataset::DatasetInfo& info = sets.info;
  const learning::SampleSet& train = sets.train;
  const learning::SampleSet& test = sets.test;

  learning::TrainOptions options = flags.options;
  options.seed = flags.seed;
  options.constant_policy = flags.allow_constant ? learning::ConstantVariablePolicy::kMapToHalf
                                                 : learning::ConstantVariablePolicy::kReject;
  options.Validate();
  if (flags.out.empty() && !IsSafePathComponent(info.object)) {
    throw InputError(dataset::DatasetPaths{flags.dataset}.Info().string() + ": object = '" + info.object +
                     "' cannot name the model file (expected " + kSafePathComponentRule + "); give --out");
  }
  const fs::path out = flags.out.empty() ? fs::path(info.object + ".json") : fs::path(flags.out);
  std::vector<fs::path> inputs = dataset::DatasetPaths{flags.dataset}.Contents();
  inputs.insert(inputs.end(), {track_path, grid_path});
  CheckOutputSparesInputs(out, inputs, "--out");
  // A model database is a folder of model files (`softbench models DIR`): make it on first use, before
  // the training time is spent.
  if (const fs::path parent = out.parent_path(); !parent.empty()) {
    std::error_code ec;
    if (!fs::is_directory(parent, ec) && (!fs::create_directories(parent, ec) || ec)) {
      throw InputError(out.string() + ": cannot open for writing");
    }
  }

  // Train with a progress bar showing the current errors.
  ProgressBar bar(options.scg.max_epochs, "train");
  const learning::ScgMonitor monitor = [&](const learning::ScgProgress& p) {
    if (p.epoch % 25 == 0) bar.Update(p.epoch, "mse train " + Sci(p.train_error) + " test " + Sci(p.test_error));
    return true;
  };
  learning::TrainOutcome outcome = learning::TrainContourModel(train, test, options, monitor);
  bar.Finish("mse train " + Sci(outcome.scg.train_error) + " test " + Sci(outcome.scg.test_error));
  PrintWarnings(outcome.warnings);

  ContourModel& model = outcome.model;
  model.object = info.object;
  // Absolute paths, so the training set can be rebuilt from the model file anywhere (compare).
  model.training.dataset = fs::weakly_canonical(fs::absolute(flags.dataset)).string();
  model.training.track = fs::weakly_canonical(fs::absolute(track_path)).string();
  if (!grid_path.empty()) model.training.grid = fs::weakly_canonical(fs::absolute(grid_path)).string();
  model.training.split = flags.split;
  model.training.skip_cycles = flags.skip_cycles;
  model.resampling = sets.resampling;
  learning::SaveModel(out, model);

  std::fputs(learning::TrainingReport(sets, model, flags.split, flags.seed, flags.skip_cycles).c_str(), stdout);
  std::printf("wrote %s\n", out.string().c_str());
}

// ---- predict -----------------------------------------------------------------------------------

struct PredictFlags {
  std::string model;
  std::string p;
  std::string f;
  std::string csv;
  std::string out;
  std::optional<int> nodes;  // require a model of this node count
  std::string dataset;       // with `frame`: the reading of that frame of this dataset
  std::optional<int> frame;
  std::string picture;       // with `dataset`: the frame with the predicted (and exact) contour drawn
};

// Fig. 12 of the paper as a picture (report::DrawPrediction), and the prediction's error on the terminal.
void DrawPrediction(const PredictFlags& flags, const dataset::DatasetInfo& info,
                    const std::vector<dataset::Point2>& predicted) {
  const report::PredictionPicture picture = report::DrawPrediction(flags.dataset, info, *flags.frame, predicted);
  if (picture.error) {
    std::printf("frame %d: predicted contour %.3f px mean, %.3f px Hausdorff from the exact one\n", *flags.frame,
                picture.error->mean_px, picture.error->hausdorff_px);
  }
  dataset::WriteImageFile(flags.picture, picture.image);
  std::printf("picture: %s\n", flags.picture.c_str());
}

void RunPredict(const PredictFlags& flags) {
  const bool from_dataset = !flags.dataset.empty();
  const bool single = !flags.p.empty() || !flags.f.empty() || from_dataset;
  const int sources = (!flags.p.empty() || !flags.f.empty()) + !flags.csv.empty() + from_dataset;
  if (sources != 1) {
    throw InputError("predict: give one of --p and --f (one reading), --csv (many rows) or --dataset with --frame "
                     "(a recorded frame's reading)");
  }
  if (from_dataset != flags.frame.has_value()) {
    throw InputError(from_dataset ? "predict: --dataset needs --frame N" : "predict: --frame needs --dataset DIR");
  }
  if (!flags.picture.empty() && !from_dataset) {
    throw InputError("predict: --picture needs --dataset and --frame (the frame to draw on)");
  }
  if (single && !from_dataset && (flags.p.empty() || flags.f.empty())) {
    throw InputError(std::string("predict: ") + (flags.p.empty() ? "--p" : "--f") +
                     " is missing (one reading needs both --p P1,P2,P3 and --f F1,F2,F3)");
  }
  // Inputs first, so a malformed flag is reported before the model file is even opened.
  std::vector<fs::path> inputs_read = {flags.model, flags.csv};
  if (from_dataset) {
    const std::vector<fs::path> contents = dataset::DatasetPaths{flags.dataset}.Contents();
    inputs_read.insert(inputs_read.end(), contents.begin(), contents.end());
  }
  CheckOutputsSpareInputs({{"--out", flags.out}, {"--picture", flags.picture}}, inputs_read);
  Eigen::MatrixXd inputs;
  std::vector<int> frames;
  std::optional<dataset::DatasetInfo> info;
  if (from_dataset) {
    const dataset::DatasetPaths paths{flags.dataset};
    info = dataset::ReadInfo(paths.Info());
    if (*flags.frame < 0 || *flags.frame >= info->frame_count) {
      throw InputError("--frame = " + std::to_string(*flags.frame) + ", expected 0.." +
                       std::to_string(info->frame_count - 1) + " (the frames of " + flags.dataset + ")");
    }
    inputs = learning::InputsOf(dataset::ReadSensors(paths.Sensors(), info->frame_count)[*flags.frame]);
  } else if (single) {
    const std::vector<double> p = ParseNumberList("--p", flags.p, 3, "P1,P2,P3 finger encoder counts");
    const std::vector<double> f = ParseNumberList("--f", flags.f, 3, "F1,F2,F3 strain counts");
    inputs.resize(learning::kInputCount, 1);
    inputs << p[0], p[1], p[2], f[0], f[1], f[2];
  } else {
    learning::SensorReadings readings = learning::ReadSensorReadingsCsv(flags.csv);
    inputs = std::move(readings.inputs);
    frames = std::move(readings.frames);
  }

  const ContourModel model = learning::LoadModel(flags.model, flags.nodes.value_or(-1));
  PrintWarnings(learning::OutsideTrainingRange(model, inputs));
  const Eigen::MatrixXd contours = model.Predict(inputs);
  const std::string text = learning::PredictionCsv(contours, model.node_count, single ? nullptr : &frames);
  if (!flags.picture.empty()) DrawPrediction(flags, *info, learning::ContourColumn(contours, 0));
  if (flags.out.empty()) {
    if (!flags.picture.empty()) return;  // the picture was asked for, not the numbers on the terminal
    std::fputs(text.c_str(), stdout);
  } else {
    WriteFileAtomically(flags.out, text);
    std::printf("wrote %s (%lld contour%s of %d nodes)\n", flags.out.c_str(),
                static_cast<long long>(contours.cols()), contours.cols() == 1 ? "" : "s",
                model.node_count);
  }
}

// ---- models ------------------------------------------------------------------------------------

void RunModels(const std::string& dir) {
  const std::vector<learning::ModelListing> listings = learning::ListModels(dir);
  if (listings.empty()) {
    std::printf("no model files (*.json) in %s\n", dir.c_str());
    return;
  }
  int invalid = 0;
  for (const learning::ModelListing& l : listings) {
    std::printf("%s\n", learning::FormatListing(l).c_str());
    invalid += l.valid ? 0 : 1;
  }
  if (invalid > 0) std::fprintf(stderr, "warning: %d of %zu model files are invalid\n", invalid, listings.size());
}

}  // namespace

void AddLearningCommands(CLI::App& app) {
  // train
  auto train_flags = std::make_shared<TrainFlags>();
  CLI::App* train = app.add_subcommand(
      "train", "Train a contour model (6 -> hidden tanh -> 2K) by scaled conjugate gradient on a "
               "dataset's sensors.csv and a track.csv, and save it as a model file");
  train->add_option("dataset", train_flags->dataset, "Dataset folder (dataset.json, sensors.csv)")
      ->required();
  train->add_option("--track", train_flags->track,
                    "Tracked contour (frame,node,x,y[,status]); default DATASET/track.csv; a relative "
                    "path not found here is looked up in DATASET. A simulated dataset's "
                    "truth/markers.csv works too: exact markers as a perfect tracker");
  train->add_option("--grid", train_flags->grid,
                    "Grid points appended to every frame as extra nodes (frame,id,x,y,visible, e.g. a "
                    "simulated dataset's truth/grid.csv, or a track.csv of grid nodes)");
  train->add_option("--hidden", train_flags->options.hidden, "Hidden tanh units (paper: 30-50)")
      ->capture_default_str();
  train->add_option("--epochs", train_flags->options.scg.max_epochs, "Maximum SCG epochs (full-batch iterations)")
      ->capture_default_str();
  train->add_option("--goal", train_flags->options.scg.goal_error,
                    "Stop once the training MSE (normalised outputs) is at most this; 0 = run all epochs")
      ->capture_default_str();
  train->add_option("--split", train_flags->split,
                    "3/4 train, 1/4 test: 'random' samples or whole squeeze 'cycle's (unseen grasps)")
      ->check(CLI::IsMember({"random", "cycle"}))
      ->capture_default_str();
  train->add_option("--seed", train_flags->seed, "Seed of the split and the initial weights")
      ->capture_default_str();
  train->add_option("--early-stop", train_flags->options.scg.max_test_failures,
                    "Stop when the test MSE has not improved for this many epochs and keep the best "
                    "weights; 0 = off")
      ->capture_default_str();
  train->add_flag("--allow-constant", train_flags->allow_constant,
                  "Map a variable that is constant in the training set to 0.5 (with a warning) instead "
                  "of rejecting it");
  train->add_option("--skip-cycles", train_flags->skip_cycles,
                    "Leave out the frames of the first N squeeze cycles (the object settling into the hand: "
                    "its rest pose after the first squeeze is not the one before)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  train->add_option("--min-output-span", train_flags->options.min_output_span_px,
                    "Normalise a contour coordinate whose training range is narrower than this many px as "
                    "if it were this wide (0 = plain min-max: sub-pixel jitter of still nodes then dominates "
                    "the MSE)")
      ->check(CLI::Range(0.0, 1e5))
      ->capture_default_str();
  train->add_option("--min-input-span", train_flags->options.min_input_span,
                    "Normalise an input whose training range is narrower than this many counts as if it were "
                    "this wide (a strain gauge that never touches reads offset + noise, ~10 counts; 0 = plain "
                    "min-max, which spreads that noise over the whole input range)")
      ->check(CLI::Range(0.0, 1e8))
      ->capture_default_str();
  train->add_option("--resample", train_flags->resample,
                    "Resample every frame's contour before learning: 'angle' = where rays at fixed angles from "
                    "a fixed centre (the training set's mean contour centroid) cross it, 'arc' = fixed arc "
                    "positions from the ray at angle 0, 'none' = the tracked nodes as they are (tracker nodes "
                    "slide along the contour, so node k is not one material point); stored in the model, "
                    "compare resamples its references the same way")
      ->check(CLI::IsMember({"none", "angle", "arc"}))
      ->capture_default_str();
  train->add_option("--resample-points", train_flags->resampling.points, "Resampled contour nodes (with --resample)")
      ->check(CLI::Range(3, 100000))
      ->capture_default_str();
  train->add_option("--contour-nodes", train_flags->resampling.contour_nodes,
                    "With --resample: the first N track nodes lie on the contour, the rest (grid points) are "
                    "passed through; 0 = every node of the track file")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  train->add_option("--out", train_flags->out, "Model file to write; default OBJECT.json");
  train->callback([train_flags] { RunTrain(*train_flags); });

  // predict
  auto predict_flags = std::make_shared<PredictFlags>();
  CLI::App* predict = app.add_subcommand(
      "predict", "Predict contours with a model: one reading (--p, --f, or --dataset with --frame), or many rows "
                 "(--csv); --picture draws the prediction over the frame");
  predict->add_option("model", predict_flags->model, "Model file")->required();
  predict->add_option("--p", predict_flags->p, "P1,P2,P3 finger encoder counts");
  predict->add_option("--f", predict_flags->f, "F1,F2,F3 strain-gauge counts");
  predict->add_option("--csv", predict_flags->csv,
                      "CSV with columns p1,p2,p3,f1,f2,f3 [,frame] (a sensors.csv works); writes "
                      "frame,node,x,y");
  predict->add_option("--dataset", predict_flags->dataset,
                      "With --frame: predict from that frame's reading in this dataset's sensors.csv");
  predict->add_option("--frame", predict_flags->frame, "The frame of --dataset")->check(FiniteIn(0, 1e9));
  predict->add_option("--picture", predict_flags->picture,
                      "With --dataset: draw the predicted contour (and the exact one, when the dataset has truth) "
                      "over the frame (Fig. 12 of the paper)");
  predict->add_option("--out", predict_flags->out, "Contour CSV to write; default stdout");
  predict->add_option("--nodes", predict_flags->nodes,
                      "Require a model of this many nodes (e.g. the tracker's node count)")
      ->check(FiniteIn(1, 1e6));
  predict->callback([predict_flags] { RunPredict(*predict_flags); });

  // models
  auto models_dir = std::make_shared<std::string>();
  CLI::App* models = app.add_subcommand("models", "List the model files of a model database folder");
  models->add_option("dir", *models_dir, "Folder of model files")->required();
  models->callback([models_dir] { RunModels(*models_dir); });
}

}  // namespace softbench::apps
