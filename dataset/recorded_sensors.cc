#include "dataset/recorded_sensors.h"

#include <algorithm>
#include <cmath>

#include "common/atomic_output.h"
#include "common/csv.h"
#include "common/error.h"

namespace softbench::dataset {

std::vector<SensorSample> ParseRecordedSensors(const std::string& text, const std::string& source, double fps) {
  const CsvTable t = ParseCsv(text, source, kRecordedSensorColumns);
  auto optional_column = [&](const char* name) {
    const auto it = std::find(t.columns.begin(), t.columns.end(), name);
    return it == t.columns.end() ? -1 : static_cast<int>(it - t.columns.begin());
  };
  const int c_frame = optional_column("frame"), c_time = optional_column("time_s"), c_spread = optional_column("spread");
  const int c_p[3] = {t.Column("p1", source), t.Column("p2", source), t.Column("p3", source)};
  const int c_f[3] = {t.Column("f1", source), t.Column("f2", source), t.Column("f3", source)};
  if (t.rows.empty()) throw InputError(source + ": no rows (expected one per frame)");

  std::vector<SensorSample> samples;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const std::vector<double>& row = t.rows[r];
    const std::string where = source + " line " + std::to_string(r + 2);  // line 1 is the header
    SensorSample s;
    s.frame = static_cast<int>(r);
    // Row r is frame r: a frame column may only confirm it (a gap or a reordering is someone's mistake).
    if (c_frame >= 0 && row[c_frame] != static_cast<double>(r)) {
      throw InputError(where + ": column frame = " + FormatCsvNumber(row[c_frame]) + ", expected " + std::to_string(r));
    }
    s.time_s = c_time >= 0 ? row[c_time] : r / fps;
    if (c_time >= 0 && r > 0 && !(s.time_s > samples.back().time_s)) {
      throw InputError(where + ": column time_s = " + FormatCsvNumber(s.time_s) + ", expected more than " +
                       FormatCsvNumber(samples.back().time_s) + " (the previous row's)");
    }
    // The bound the dataset's own sensors.csv reader holds them to (import writes that file from them).
    for (int c : {c_p[0], c_p[1], c_p[2], c_spread, c_f[0], c_f[1], c_f[2]}) {
      if (c >= 0 && !(std::fabs(row[c]) <= kMaxSensorCounts)) {
        throw InputError(where + ": column " + t.columns[c] + " = " + FormatCsvNumber(row[c]) + ", expected within +-" +
                         FormatCsvNumber(kMaxSensorCounts) + " counts");
      }
    }
    for (int i = 0; i < 3; ++i) {
      s.finger_counts[i] = row[c_p[i]];
      s.strain_counts[i] = row[c_f[i]];
    }
    s.spread_counts = c_spread >= 0 ? row[c_spread] : 0;
    samples.push_back(s);
  }
  return samples;
}

std::vector<SensorSample> ReadRecordedSensors(const std::filesystem::path& path, double fps) {
  return ParseRecordedSensors(ReadFile(path), path.string(), fps);
}

}  // namespace softbench::dataset
