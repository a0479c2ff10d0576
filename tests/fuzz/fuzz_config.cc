// libFuzzer target: the run-configuration files, each through the function its command runs on the
// file's text, and the JSON entry point they (and the scene, dataset.json and model readers) share.
// Byte 0 picks the reader, the rest is the file's text; corpus files carry the same one-byte prefix
// (tests/fuzz/README.md):
//   0  sweep file (sim/sweep.h ParseSweep, what LoadSweep runs for `generate --sweep`; scene names are
//      looked up in the source tree's scenes/, paths relative to the working folder)
//   1  suite file (experiments/regress_suite.h ParseSuite, `regress`)
//   2  baseline file (experiments/regress_suite.h ParseBaseline, `regress`), compared with the ci suite
//   3  common/json_input.h ParseJson itself (a syntax error is an InputError naming the file)
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include <nlohmann/json.hpp>

#include "experiments/regress_suite.h"
#include "common/json_input.h"
#include "sim/sweep.h"
#include "tests/fuzz/fuzz_support.h"

namespace {
namespace regress = softbench::experiments::regress;
using nlohmann::json;

const regress::Suite& CiSuite() {
  static const regress::Suite suite = regress::LoadSuite(std::string(SOFTBENCH_SOURCE_DIR) + "/suites/ci.json");
  return suite;
}

// Metric values equal, NaN (null) included.
bool SameResults(const regress::Results& a, const regress::Results& b) {
  if (a.size() != b.size()) return false;
  for (auto i = a.begin(), j = b.begin(); i != a.end(); ++i, ++j) {
    if (i->first != j->first || i->second.size() != j->second.size()) return false;
    for (auto m = i->second.begin(), n = j->second.begin(); m != i->second.end(); ++m, ++n) {
      if (m->first != n->first) return false;
      if (!(m->second == n->second || (std::isnan(m->second) && std::isnan(n->second)))) return false;
    }
  }
  return true;
}

void Sweep(const std::string& text) {
  softbench::fuzz::AcceptsOrRejectsCleanly("fuzz_sweep.json", [&] {
    const softbench::sim::Sweep sweep =
        softbench::sim::ParseSweep(text, "fuzz_sweep.json", std::string(SOFTBENCH_SOURCE_DIR) + "/scenes");
    if (sweep.jobs.empty()) std::abort();
    // A sweep it accepts runs the values the file states, not a conversion of them.
    const json j = json::parse(text);
    for (const softbench::sim::SweepJob& job : sweep.jobs) {
      if (j.contains("frames") && static_cast<double>(job.frames) != j["frames"].get<double>()) std::abort();
      if (j.contains("fps") && job.fps != j["fps"].get<double>()) std::abort();
    }
  });
}

void Suite(const std::string& text) {
  softbench::fuzz::AcceptsOrRejectsCleanly("fuzz_suite.json", [&] {
    const regress::Suite suite = regress::ParseSuite(text, "fuzz_suite.json");
    // What regress does with it before the slow work: the cases, a tolerance for every metric, and
    // an empty baseline written for it must read back.
    regress::Results results;
    for (const regress::Case& c : suite.Cases()) {
      for (const std::string& key : suite.MetricKeys()) {
        suite.ToleranceOf(key);
        results[c.Id()][key] = 1.0;
      }
    }
    const regress::Baseline b = regress::ParseBaseline(regress::BaselineToJson(suite, results), "fuzz_suite.json");
    if (b.suite != suite.name || !SameResults(b.results, results)) std::abort();
  });
}

void Baseline(const std::string& text) {
  softbench::fuzz::AcceptsOrRejectsCleanly("fuzz_baseline.json", [&] {
    regress::Baseline b = regress::ParseBaseline(text, "fuzz_baseline.json");
    // Written again (--update-baseline keeps the cases not run), it reads back the same.
    const regress::Baseline again =
        regress::ParseBaseline(regress::BaselineToJson(CiSuite(), {}, b.results), "fuzz_baseline.json");
    if (!SameResults(again.results, b.results)) std::abort();
    // Compared with a run that measured the same values, as regress does for the ci suite.
    b.suite = CiSuite().name;
    const std::vector<regress::Row> rows = regress::Compare(CiSuite(), b, b.results);
    regress::FormatTable(rows);
    regress::ToJUnitXml(CiSuite(), rows, {});
  });
}

void Json(const std::string& text) {
  softbench::fuzz::AcceptsOrRejectsCleanly("fuzz.json", [&] {
    // A syntax error or a number too large for a double is an InputError like any other rejection.
    softbench::JsonForMessage(softbench::ParseJson(text, "fuzz.json"));
  });
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  CiSuite();
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size < 1) return 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  switch (data[0] % 4) {
    case 0: Sweep(text); break;
    case 1: Suite(text); break;
    case 2: Baseline(text); break;
    default: Json(text); break;
  }
  return 0;
}
