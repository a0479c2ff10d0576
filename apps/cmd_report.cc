// softbench report: one self-contained HTML page of a dataset and of the results that lie in it
// (track, eval, check): flags -> report/dataset_report.h -> the page, written atomically.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "apps/commands.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/output_guard.h"
#include "report/dataset_report.h"

namespace softbench::apps {

namespace {
namespace fs = std::filesystem;

struct ReportArgs {
  std::string dataset;
  std::string out;         // default DATASET/report.html
  std::string model;       // optional: predicted contours
  std::string track;       // default DATASET/track.csv when present
  std::string eval_json;   // default DATASET/eval.json when present
  std::string per_frame;   // default DATASET/eval-per-frame.csv when present
  std::string check_json;  // default DATASET/check.json when present
};

void Run(const ReportArgs& a) {
  const auto started = std::chrono::steady_clock::now();
  std::error_code ec;
  if (!fs::is_directory(a.dataset, ec)) throw InputError(a.dataset + ": no such dataset folder");
  const fs::path root = a.dataset;
  report::ReportFiles files;
  files.dataset = root;
  files.track = report::ResultFile(a.track, root, "track.csv");
  files.eval_json = report::ResultFile(a.eval_json, root, "eval.json");
  files.per_frame = report::ResultFile(a.per_frame, root, "eval-per-frame.csv");
  files.check_json = report::ResultFile(a.check_json, root, "check.json");
  files.model = a.model;
  const std::string out = a.out.empty() ? (root / "report.html").string() : a.out;

  // Outputs never overwrite inputs, and a bad --out is found before the work.
  const std::vector<NamedOutput> outputs = {{"--out", out}};
  CheckOutputsSpareInputs(outputs, report::ReportInputPaths(files));
  CheckOutputFilesWritable(outputs);

  const report::ReportInputs inputs = report::ReadReportInputs(files);
  const report::ReportPage page = report::MakeReportPage(inputs);
  WriteFileAtomically(out, page.html);

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  std::printf("report of %s: %zu plots and the frame %d overlay%s, %.1f MB, %.1f s\n", a.dataset.c_str(), page.plots,
              inputs.deepest, inputs.info.has_truth ? "" : " (a recording: no truth parts)", page.html.size() / 1e6,
              seconds);
  std::printf("%s\n", WrittenLine(outputs).c_str());
}

}  // namespace

void AddReportCommand(CLI::App& app) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand("report", "One HTML page of a dataset: sensors, truth, tracking and evaluation plots");
  cmd->add_option("DATASET", a->dataset, "Dataset folder")->required();
  cmd->add_option("--out", a->out, "HTML file to write (default: DATASET/report.html)");
  cmd->add_option("--model", a->model, "Model JSON: draw its contour predicted from the sensors");
  cmd->add_option("--track", a->track, "track.csv to plot (default: DATASET/track.csv when present)");
  cmd->add_option("--eval-json", a->eval_json, "eval --json output (default: DATASET/eval.json when present)");
  cmd->add_option("--per-frame", a->per_frame, "eval --per-frame CSV (default: DATASET/eval-per-frame.csv when present)");
  cmd->add_option("--check-json", a->check_json, "check --json output (default: DATASET/check.json when present)");
  cmd->callback([a] { Run(*a); });
}

}  // namespace softbench::apps
