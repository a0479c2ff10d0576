// Dataset subcommands that neither simulate nor track: `import` (a real recording made into a dataset)
// and `verify` (every file against the dataset's manifest). Thin layers over vision/recording_import.h
// and dataset/manifest.h.
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "apps/commands.h"
#include "common/csv.h"
#include "common/error.h"
#include "dataset/manifest.h"
#include "vision/recording_export.h"
#include "vision/recording_import.h"

namespace softbench::apps {
namespace {

void RunImport(const vision::ImportOptions& o) {
  const vision::ImportSummary s = vision::ImportRecording(o);
  for (const vision::FrameGap& g : s.gaps) {
    std::fprintf(stderr, "warning: %s: damaged video, %s missing; left out with their sensor rows\n",
                 o.input.string().c_str(), vision::GapText(g).c_str());
  }
  std::printf("%s: %d frames %dx%d at %s fps, recording without truth/ (track it, then train on it)\n",
              o.out.string().c_str(), s.frames, s.width, s.height, FormatCsvNumber(o.fps).c_str());
}

// Lists what is missing or damaged; throws std::runtime_error (exit 1) when anything is, InputError
// (exit 2) when the dataset or its manifest cannot be read.
void RunVerify(const std::string& dataset) {
  const dataset::ManifestCheck check = dataset::VerifyDataset(dataset);
  for (const std::string& f : check.missing) std::printf("missing  %s\n", f.c_str());
  for (const std::string& f : check.damaged) std::printf("damaged  %s (SHA-256 differs from manifest.sha256)\n", f.c_str());
  if (!check.unlisted.empty()) {
    std::printf("note: %zu file(s) not in the manifest (added later?), e.g. %s\n", check.unlisted.size(),
                check.unlisted.front().c_str());
  }
  const size_t bad = check.missing.size() + check.damaged.size();
  if (bad > 0) {
    throw std::runtime_error(dataset + ": " + std::to_string(bad) + " file(s) missing or damaged (listed above)");
  }
  std::printf("%s: %d files checked, all as written\n", dataset.c_str(), check.checked);
}

}  // namespace

void AddDatasetCommands(CLI::App& app) {
  auto import = std::make_shared<vision::ImportOptions>();
  auto input = std::make_shared<std::string>(), sensors = std::make_shared<std::string>(),
       out = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand(
      "import", "Make a real recording (a video or a folder of PNG/JPEG frames, plus its sensor CSV) into a "
                "dataset without truth/ that track and train read (docs/dataset.md)");
  cmd->add_option("input", *input, "A video file or a folder of PNG/JPEG frames (natural name order)")->required();
  cmd->add_option("--sensors", *sensors,
                  "Sensor CSV, one row per frame: p1,p2,p3 (finger encoder counts), f1,f2,f3 (strain "
                  "counts); optional frame, time_s, spread")
      ->required();
  cmd->add_option("--fps", import->fps, "Camera frames per second")->required();
  cmd->add_option("--out", *out, "Dataset folder to write")->required();
  cmd->add_option("--object", import->object, "Object name in dataset.json; default the input's name");
  cmd->add_flag("--allow-gaps", import->allow_gaps,
                "A video that lost frames (damaged): leave them and their sensor rows out, with a warning "
                "(default: an error naming them)");
  cmd->add_flag("--force", import->force, "Replace a non-empty output folder");
  cmd->callback([=] {
    vision::ImportOptions o = *import;
    o.input = *input;
    o.sensors = *sensors;
    o.out = *out;
    RunImport(o);
  });

  auto exp = std::make_shared<vision::ExportOptions>();
  auto exp_dataset = std::make_shared<std::string>(), jpeg = std::make_shared<std::string>(),
       video = std::make_shared<std::string>();
  CLI::App* export_cmd = app.add_subcommand(
      "export", "Write a dataset's frames as a camera recording would give them: a folder of JPEG files "
                "(--jpeg DIR) or a video file (--video FILE); track reads either (docs/dataset.md)");
  export_cmd->add_option("DATASET", *exp_dataset, "Dataset folder")->required();
  CLI::Option* jpeg_opt = export_cmd->add_option("--jpeg", *jpeg, "Folder of NNNNNN.jpg files to write");
  CLI::Option* video_opt = export_cmd->add_option("--video", *video, "Video file to write (.mp4, .avi, .mkv)");
  jpeg_opt->excludes(video_opt);
  export_cmd->add_option("--quality", exp->jpeg_quality, "JPEG quality 1..100")->capture_default_str();
  export_cmd->add_option("--codec", exp->codec, "Video codec: h264, mpeg4, mjpg, ffv1 (lossless)")->capture_default_str();
  export_cmd->add_flag("--force", exp->force, "Replace a --jpeg folder that softbench wrote");
  export_cmd->add_flag("--quiet", [exp](int64_t) { exp->progress = false; }, "No progress bar");
  export_cmd->callback([=] {
    if (jpeg->empty() == video->empty()) throw InputError("export: give --jpeg DIR or --video FILE");
    vision::ExportOptions o = *exp;
    o.dataset = *exp_dataset;
    o.format = jpeg->empty() ? vision::ExportFormat::kVideo : vision::ExportFormat::kJpegFolder;
    o.out = jpeg->empty() ? *video : *jpeg;
    const vision::ExportSummary s = vision::ExportFrames(o);
    std::printf("wrote %s: %d frames (%s)\n", o.out.string().c_str(), s.frames, s.codec.c_str());
  });

  auto dataset = std::make_shared<std::string>();
  CLI::App* verify = app.add_subcommand(
      "verify", "Check every file of a dataset against its manifest.sha256: exit 0 all as written, 1 missing or "
                "damaged files (listed), 2 unreadable input");
  verify->add_option("DATASET", *dataset, "Dataset folder")->required();
  verify->callback([dataset] { RunVerify(*dataset); });
}

}  // namespace softbench::apps
