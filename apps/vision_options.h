#pragma once
// The tracker settings as flags of `track` and `eval` (vision/tracker_settings.h holds the settings,
// their ranges and how they become ContourTrackerParams).
#include <CLI/CLI.hpp>

#include "vision/tracker_settings.h"

namespace softbench::apps {

// Registers the vision::TrackerSettings options on a subcommand, each with its range.
void AddVisionFlags(CLI::App* cmd, vision::TrackerSettings* f);

}  // namespace softbench::apps
