// libFuzzer target: the dataset readers (dataset/dataset.h Parse*, what the Read* functions run on a
// file's text; dataset/manifest.h ParseManifest; dataset/recorded_sensors.h ParseRecordedSensors, the
// sensor CSV of `softbench import`). Byte 0 picks the file kind, byte 1 the expected frame count
// (0 = any; the frame rate for the recorded sensors), the rest is the file's text; corpus files carry
// the same two-byte prefix (tests/fuzz/README.md).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "dataset/dataset.h"
#include "dataset/manifest.h"
#include "dataset/recorded_sensors.h"
#include "tests/fuzz/fuzz_support.h"

namespace sd = softbench::dataset;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const int kind = data[0] % 10;
  const int frames = data[1] == 0 ? -1 : data[1];
  const std::string text(reinterpret_cast<const char*>(data) + 2, size - 2);
  const int frame_count = frames < 0 ? 8 : frames;  // contours and points need one
  switch (kind) {
    case 0:
      softbench::fuzz::AcceptsOrRejectsCleanly("dataset.json", [&] {
        // What was read must write back and read again the same.
        const sd::DatasetInfo info = sd::ParseInfo(text, "dataset.json");
        if (sd::InfoToJson(sd::ParseInfo(sd::InfoToJson(info), "dataset.json")) != sd::InfoToJson(info)) std::abort();
      });
      break;
    case 1:
      softbench::fuzz::AcceptsOrRejectsCleanly("sensors.csv", [&] { sd::ParseSensors(text, "sensors.csv", frames); });
      break;
    case 2:
      softbench::fuzz::AcceptsOrRejectsCleanly("track.csv", [&] {
        const sd::Track track = sd::ParseTrack(text, "track.csv", frames);
        const sd::Track again = sd::ParseTrack(sd::TrackToCsv(track), "track.csv", frames);
        if (again.node_count != track.node_count || again.frames.size() != track.frames.size()) std::abort();
      });
      break;
    case 3:
      softbench::fuzz::AcceptsOrRejectsCleanly("contours.csv", [&] { sd::ParseContours(text, "contours.csv", frame_count); });
      break;
    case 4:
      softbench::fuzz::AcceptsOrRejectsCleanly("markers.csv", [&] { sd::ParseLabeledPoints(text, "markers.csv", frame_count); });
      break;
    case 5:
      softbench::fuzz::AcceptsOrRejectsCleanly("state.csv", [&] { sd::ParseState(text, "state.csv", frames); });
      break;
    case 6:
      softbench::fuzz::AcceptsOrRejectsCleanly("grid.csv", [&] { sd::ParseLabeledPoints(text, "grid.csv", frame_count); });
      break;
    case 7:
      // track.csv of a dataset whose frame size is known (eval, train, compare): coordinates bounded by it.
      softbench::fuzz::AcceptsOrRejectsCleanly("track.csv", [&] { sd::ParseTrack(text, "track.csv", frames, sd::ImageSize{160, 120}); });
      break;
    case 8:
      softbench::fuzz::AcceptsOrRejectsCleanly("manifest.sha256", [&] {
        // What was read must write back the same lines (generate and import write them with ManifestLine).
        const std::vector<sd::ManifestEntry> entries = sd::ParseManifest(text, "manifest.sha256");
        std::string again;
        for (const sd::ManifestEntry& e : entries) again += sd::ManifestLine(e.path, e.sha256);
        const std::vector<sd::ManifestEntry> reread = sd::ParseManifest(again, "manifest.sha256");
        if (reread.size() != entries.size()) std::abort();
        for (size_t i = 0; i < entries.size(); ++i) {
          if (reread[i].path != entries[i].path || reread[i].sha256 != entries[i].sha256) std::abort();
        }
      });
      break;
    default:
      // The sensor CSV of a recording, at 0.25..64 frames/s (import refuses a rate <= 0 before reading it).
      softbench::fuzz::AcceptsOrRejectsCleanly("s.csv", [&] {
        const double fps = (data[1] + 1) / 4.0;
        const std::vector<sd::SensorSample> rows = sd::ParseRecordedSensors(text, "s.csv", fps);
        for (const sd::SensorSample& r : rows) {
          if (!std::isfinite(r.time_s)) std::abort();
        }
        // import writes these rows as the dataset's sensors.csv: the dataset readers must take them.
        try {
          sd::ParseSensors(sd::SensorsToCsv(rows), "sensors.csv", static_cast<int>(rows.size()));
        } catch (const softbench::InputError& e) {
          std::fprintf(stderr, "import would write a sensors.csv its readers refuse: %s\n", e.what());
          std::abort();
        }
      });
      break;
  }
  return 0;
}
