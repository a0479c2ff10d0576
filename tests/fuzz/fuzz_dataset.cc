// libFuzzer target: the dataset readers (dataset/dataset.h Parse*, what the Read* functions run on a
// file's text). Byte 0 picks the file kind, byte 1 the expected frame count (0 = any), the rest is
// the file's text; corpus files carry the same two-byte prefix (tests/fuzz/README.md).
#include <cstddef>
#include <cstdint>
#include <string>

#include "dataset/dataset.h"
#include "tests/fuzz/fuzz_support.h"

namespace sd = softbench::dataset;

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 2) return 0;
  const int kind = data[0] % 8;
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
    default:
      // track.csv of a dataset whose frame size is known (eval, train, compare): coordinates bounded by it.
      softbench::fuzz::AcceptsOrRejectsCleanly("track.csv", [&] { sd::ParseTrack(text, "track.csv", frames, sd::ImageSize{160, 120}); });
      break;
  }
  return 0;
}
