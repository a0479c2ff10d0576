// The vision subcommands: `track` (segment and follow an object's contour through a recording) and
// `eval` (the paper's Tables II and III on a dataset with exact ground truth). A thin layer over
// vision/: it reads files, calls the library, prints results. Bad input throws InputError (exit 2).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>


#include "apps/commands.h"
#include "apps/stop_signal.h"
#include "apps/vision_options.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/output_guard.h"
#include "dataset/dataset.h"
#include "vision/contour_tracker.h"
#include "vision/dataset_evaluation.h"
#include "vision/evaluation_report.h"
#include "vision/frame_source.h"
#include "vision/track_recording.h"

namespace softbench::apps {
namespace {
namespace fs = std::filesystem;
using vision::ContourTrackerParams;

struct TrackFlags {
  std::string input;
  std::string method = "ng";
  std::string out;
  bool allow_gaps = false;
  vision::TrackerSettings vision;
};

struct EvalFlags {
  std::string dataset;
  int contour_nodes = 0;
  std::string track;
  std::string json;
  std::string per_frame;
  std::string overlay;
  bool force = false;
  bool no_chan_vese = false;
  int frames = 0;
  vision::TrackerSettings vision;
};

// ---------------------------------------------------------------------------------------------
// track

void RunTrack(const TrackFlags& flags) {
  vision::FrameSource source(flags.input, vision::FrameSourceOptions{flags.allow_gaps});
  const bool is_dataset = source.kind() == vision::InputKind::kDataset;
  ContourTrackerParams params = vision::MakeParams(flags.vision, source.info());
  PrintWarnings(vision::IgnoredSettings(flags.vision, params));
  if (flags.method == "chan-vese") params.method = vision::TrackMethod::kChanVese;
  const fs::path out = !flags.out.empty() ? fs::path(flags.out)
                       : is_dataset       ? fs::path(flags.input) / "track.csv"
                                          : fs::path("track.csv");
  // The recording is never overwritten: a dataset's files and folders, or the video / image folder.
  const std::vector<fs::path> inputs =
      is_dataset ? dataset::DatasetPaths{flags.input}.Contents() : std::vector<fs::path>{flags.input};
  CheckOutputSparesInputs(out, inputs, "--out");
  std::optional<cv::Rect> hsv_rect;
  if (flags.method == "hsv") hsv_rect = vision::HsvRectangle(flags.vision, flags.input, is_dataset);
  // Streamed, so memory stays flat however long the recording; track.csv appears only when complete.
  // Ctrl-C stops after the frame in progress and removes the partial file.
  AtomicFileWriter track_csv(out);
  track_csv.Write(dataset::TrackCsvHeader());
  InstallStopHandlers();
  const vision::RecordingTrack result = vision::TrackRecording(
      source, params, hsv_rect, true, [&](int frame, const dataset::TrackFrame& nodes, int node_count) {
        if (StopRequested()) {
          throw Interrupted("track stopped at frame " + std::to_string(frame) + "; nothing written to " +
                                out.string() + " (it is written only when complete)",
                            StopExitCode());
        }
        track_csv.Write(dataset::TrackFrameToCsv(frame, nodes, node_count));
      });
  track_csv.Commit();
  // Frames a damaged video lost are not in track.csv: its rows number the frames that remain.
  for (const vision::FrameGap& g : source.gaps()) {
    std::fprintf(stderr, "warning: %s: damaged video, %s missing; %s numbers the frames that remain 0, 1, 2, ...\n",
                 flags.input.c_str(), vision::GapText(g).c_str(), out.string().c_str());
  }

  std::fputs(vision::TrackSummary(result, out.string(), flags.method).c_str(), stdout);
}

// ---------------------------------------------------------------------------------------------
// eval

void RunEval(const EvalFlags& flags) {
  const fs::path root = flags.dataset;
  std::optional<dataset::DatasetInfo> info_of_root;
  {
    const vision::FrameSource probe(root);
    if (probe.kind() != vision::InputKind::kDataset) {
      throw InputError(flags.dataset + ": not a dataset folder (no dataset.json); eval needs exact ground truth");
    }
    info_of_root = probe.info();
  }
  vision::EvaluationOptions options;
  options.params = vision::MakeParams(flags.vision, info_of_root);
  PrintWarnings(vision::IgnoredSettings(flags.vision, options.params));
  options.frames = flags.frames;
  options.contour_nodes = flags.contour_nodes;
  options.chan_vese = !flags.no_chan_vese;
  if (!flags.vision.hsv_rect.empty()) options.hsv_rect = vision::ParseRect("--hsv-rect", flags.vision.hsv_rect);
  if (!flags.track.empty()) {
    fs::path t = flags.track;
    std::error_code ec;  // a name too long for the system is looked up as missing (the reader then says so)
    if (!fs::exists(t, ec) && fs::exists(root / t, ec)) t = root / t;
    options.track = t;
  }
  // Nothing eval writes may replace the dataset, its frames or the track it scores.
  std::vector<fs::path> inputs = dataset::DatasetPaths{root}.Contents();
  inputs.push_back(options.track);
  const std::vector<NamedOutput> outputs = {
      {"--overlay", flags.overlay}, {"--json", flags.json}, {"--per-frame", flags.per_frame}};
  CheckOutputsSpareInputs(outputs, inputs);
  CheckOutputFilesWritable({outputs[1], outputs[2]});  // --overlay is made (a staging folder) right here
  std::unique_ptr<AtomicOutputDir> overlay;
  if (!flags.overlay.empty()) {
    overlay = std::make_unique<AtomicOutputDir>(flags.overlay, flags.force);
    options.overlay_dir = overlay->staging();
  }
  const vision::DatasetEvaluation ev = vision::EvaluateDataset(root, options);
  PrintWarnings(ev.warnings);
  if (overlay) overlay->Commit();
  std::fputs(vision::EvaluationTable(ev, root.filename().string()).c_str(), stdout);
  if (!flags.json.empty()) {
    const std::string source = ev.given_track ? flags.track : std::string("softbench ng tracker");
    WriteFileAtomically(flags.json, vision::EvaluationToJson(ev, root.string(), source).dump(2) + "\n");
  }
  if (!flags.per_frame.empty()) WriteFileAtomically(flags.per_frame, vision::PerFrameCsv(ev));
  if (const std::string wrote = WrittenLine(outputs); !wrote.empty()) std::printf("%s\n", wrote.c_str());
}

}  // namespace

void AddVisionCommands(CLI::App& app) {
  auto track_flags = std::make_shared<TrackFlags>();
  CLI::App* track = app.add_subcommand(
      "track", "Segment the object by colour (first-frame GNG) and follow its contour with a neural gas; "
               "write track.csv (frame,node,x,y,status: 0 fitted, 1 held, 2 lost)");
  track->add_option("input", track_flags->input, "A dataset folder, a folder of PNG/JPEG frames, or a video file")
      ->required();
  track->add_option("--method", track_flags->method,
                    "ng (proposed), chan-vese (level set on the same pre-segmented frames), hsv (colour "
                    "from --hsv-rect, then NG)")
      ->check(CLI::IsMember({"ng", "chan-vese", "hsv"}))
      ->capture_default_str();
  track->add_option("--out", track_flags->out, "track.csv to write; default INPUT/track.csv for a dataset, else "
                                               "./track.csv");
  track->add_flag("--allow-gaps", track_flags->allow_gaps,
                  "A video that lost frames (damaged): track the frames that remain, with a warning naming "
                  "the lost ones (default: an error)");
  AddVisionFlags(track, &track_flags->vision);
  track->callback([track_flags] { RunTrack(*track_flags); });

  auto eval_flags = std::make_shared<EvalFlags>();
  CLI::App* eval = app.add_subcommand(
      "eval", "Score segmentation (pixel error E, proposed vs classical HSV) and tracking (Hausdorff, time: "
              "NG vs Chan-Vese; per-marker error) against a dataset's exact ground truth");
  eval->add_option("dataset", eval_flags->dataset, "Dataset folder")->required();
  eval->add_option("--track", eval_flags->track,
                   "Evaluate this track.csv instead of running the NG tracker (times are then not reported); "
                   "a relative path not found here is looked up in DATASET");
  eval->add_option("--contour-nodes", eval_flags->contour_nodes,
                   "With --track: nodes 0..K-1 are the contour nodes (as `track` prints); default: the "
                   "nodes within 2.5 px of the exact contour on frame 0");
  eval->add_option("--json", eval_flags->json, "Write the results as JSON to this file");
  eval->add_option("--per-frame", eval_flags->per_frame,
                   "Write one CSV row per frame (exact and segmented parts, Hausdorff of NG, Chan-Vese and of "
                   "the segmentation's boundary points, order swaps, per-marker mean) to this file");
  eval->add_option("--overlay", eval_flags->overlay,
                   "Write every frame with its nodes drawn, and trajectories.png, to this folder");
  eval->add_flag("--force", eval_flags->force, "Replace a non-empty --overlay folder");
  eval->add_flag("--no-chan-vese", eval_flags->no_chan_vese, "Skip the Chan-Vese baseline");
  eval->add_option("--frames", eval_flags->frames, "Evaluate only the first N frames (0 = all)");
  AddVisionFlags(eval, &eval_flags->vision);
  eval->callback([eval_flags] { RunEval(*eval_flags); });
}

}  // namespace softbench::apps
