#pragma once
// Each subcommand of the `softbench` program registers itself here: a thin layer that parses flags and
// calls library code. A command reports bad input by throwing softbench::InputError (exit code 2).
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace softbench::apps {

// Each on its own line on stderr: "warning: ...".
inline void PrintWarnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) std::fprintf(stderr, "warning: %s\n", w.c_str());
}

void AddScenesCommand(CLI::App& app);    // apps/cmd_scenes.cc
void AddGenerateCommand(CLI::App& app);  // apps/cmd_generate.cc: generate (one scene or a sweep's shard)
void AddSweepMergeCommand(CLI::App& app);  // apps/cmd_generate.cc: sweep-merge
void AddCheckCommand(CLI::App& app);    // apps/cmd_check.cc
void AddDatasetCommands(CLI::App& app);  // apps/cmd_dataset.cc: import, export, verify
void AddSheetCommand(CLI::App& app);    // apps/cmd_sheet.cc
void AddVisionCommands(CLI::App& app);   // apps/cmd_vision.cc: track, eval
void AddLearningCommands(CLI::App& app); // apps/cmd_learning.cc: train, predict, models
void AddReportCommand(CLI::App& app);    // apps/cmd_report.cc: report (an HTML page of a dataset)
void AddCompareCommand(CLI::App& app);   // apps/cmd_compare.cc: compare (needs sim)
void AddRegressCommand(CLI::App& app);   // apps/cmd_regress.cc: regress (needs sim)
void AddMaterialCommand(CLI::App& app);  // apps/cmd_material.cc: material (needs sim)
void AddStressCommand(CLI::App& app);    // apps/cmd_stress.cc: stress (needs sim)
void AddLearnCurveCommand(CLI::App& app);  // apps/cmd_learn_curve.cc: learn-curve (needs sim)

}  // namespace softbench::apps
