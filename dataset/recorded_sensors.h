#pragma once
// The sensor CSV of a real recording, as `softbench import` takes it (docs/dataset.md, "Importing a
// recording"): one row per camera frame, in frame order, with the hand's raw readings.
#include <filesystem>
#include <string>
#include <vector>

#include "dataset/dataset.h"

namespace softbench::dataset {

// Columns a recorded sensor CSV must have: finger motor encoder counts and raw strain-gauge counts.
inline const std::vector<std::string> kRecordedSensorColumns = {"p1", "p2", "p3", "f1", "f2", "f3"};

// Reads it. Required: p1, p2, p3 (finger encoder counts), f1, f2, f3 (strain counts), finite numbers
// within +-kMaxSensorCounts (as the dataset's own sensors.csv; so is `spread`).
// Optional: `frame` (then 0, 1, 2, … in order), `time_s` (default frame / fps; finite, increasing),
// `spread` (spread encoder counts, default 0). Other columns are ignored. Throws InputError naming
// the file, the line and the column ("s.csv line 4: column frame = 5, expected 2").
std::vector<SensorSample> ParseRecordedSensors(const std::string& csv_text, const std::string& source, double fps);
std::vector<SensorSample> ReadRecordedSensors(const std::filesystem::path& path, double fps);

}  // namespace softbench::dataset
