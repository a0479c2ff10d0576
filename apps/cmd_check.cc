// softbench check: physical sanity figures of a simulated dataset against its exact truth.
#include <cstdio>

#include "apps/commands.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/output_guard.h"
#include "dataset/truth_checks.h"

namespace softbench::apps {

void AddCheckCommand(CLI::App& app) {
  struct Args {
    std::string dataset, json;
    int stride = 1;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "check", "Measure a simulated dataset: deformation, occlusion, sensor behaviour, truth agreement");
  cmd->add_option("DATASET", a->dataset, "Dataset folder")->required();
  cmd->add_option("--json", a->json, "Also write the figures as JSON to this file");
  cmd->add_option("--stride", a->stride, "Check every N-th frame's images")->capture_default_str();
  cmd->callback([a] {
    if (a->stride < 1) throw InputError("--stride = " + std::to_string(a->stride) + ", expected >= 1");
    const std::vector<NamedOutput> outputs = {{"--json", a->json}};
    CheckOutputsSpareInputs(outputs, dataset::DatasetPaths{a->dataset}.Contents());
    CheckOutputFilesWritable(outputs);
    const dataset::TruthReport r = dataset::CheckTruth(a->dataset, a->stride);
    std::fputs(r.ToText().c_str(), stdout);
    if (!a->json.empty()) {
      WriteFileAtomically(a->json, r.ToJson());
      std::printf("%s\n", WrittenLine(outputs).c_str());
    }
  });
}

}  // namespace softbench::apps
