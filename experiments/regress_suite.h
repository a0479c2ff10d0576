#pragma once
// `softbench regress` (docs/regress.md): the suite file (what to run), the baseline file (the numbers
// a run is held to), and the comparison of a run's metrics with the baseline within per-metric
// tolerances, printed as a table and as JUnit XML. No simulation here: experiments/regress_run.h
// runs the suite's cases and hands their numbers to these functions.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "vision/tracker_settings.h"

namespace softbench::experiments::regress {

inline constexpr const char* kSuiteFormat = "softbench-suite";
inline constexpr const char* kBaselineFormat = "softbench-regress-baseline";
inline constexpr int kFormatVersion = 1;
// Most cases a suite may hold (scenes x seeds x frames x sizes), as a sweep's jobs.
inline constexpr size_t kMaxCases = 100000;

// The methods a suite may run, as named in the suite file.
inline constexpr const char* kMethods[] = {"ng", "chan-vese", "hsv"};

// How far a metric may move before it counts as better or worse: max(abs, rel * |baseline|), in the
// metric's unit. `why` says where the margin comes from (a suite file must give it).
struct Tolerance {
  double abs = 0;   // >= 0
  double rel = 0;   // >= 0, fraction of the baseline value
  std::string why;  // non-empty
  double Of(double baseline) const;
};

// The learning step of a suite: the network trained on the NG-tracked dataset, kept small so the
// suite stays fast.
struct LearningSettings {
  int hidden = 8;              // hidden tanh units, >= 1
  int epochs = 300;            // SCG epochs, >= 1
  std::string split = "cycle"; // "cycle" (whole squeeze cycles held out) or "random"
  uint64_t seed = 1;           // split and initial weights
};

// One dataset of a suite: a scene at one seed, length and size.
struct Case {
  std::string scene;  // scene name (scenes/NAME.json) or path
  uint64_t seed = 1;
  int frames = 0;
  int width = 0, height = 0;
  std::string Id() const;  // "round_ball/seed1/120f/160x120"
};

struct Suite {
  std::filesystem::path source;  // the suite file
  std::string name;
  std::string description;
  std::vector<std::string> scenes;   // >= 1
  std::vector<uint64_t> seeds;       // >= 1
  std::vector<int> frames;           // >= 1 each, each >= 2
  std::vector<std::pair<int, int>> sizes;  // width, height
  std::vector<std::string> methods;  // subset of kMethods, >= 1
  vision::TrackerSettings tracker;               // tracker overrides ("tracker"), as the track flags
  LearningSettings learning;         // ("learning")
  std::map<std::string, Tolerance> tolerances;  // metric name ("E") or method.metric ("hsv.E")

  // scenes x seeds x frames x sizes, in that nesting order.
  std::vector<Case> Cases() const;
  // The metric keys ("ng.hausdorff_mean_px", …) a run of this suite measures per case, in table order.
  std::vector<std::string> MetricKeys() const;
  // The tolerance of metric key "method.metric": the suite's "method.metric" entry, else its "metric".
  // Throws InputError naming the suite file when there is none.
  const Tolerance& ToleranceOf(const std::string& key) const;
};

// Reads and checks a suite file. Throws InputError naming the file and the field ("suites/ci.json:
// methods[1] = 'ng2', expected one of ng, chan-vese, hsv").
Suite LoadSuite(const std::filesystem::path& path);
// The same on the file's text (what LoadSuite runs after reading `path`; `path` names it in errors).
Suite ParseSuite(const std::string& text, const std::filesystem::path& path);

// Metric values of a run: case id -> metric key -> value (NaN: not measurable, stored as null).
using Results = std::map<std::string, std::map<std::string, double>>;

struct Baseline {
  std::filesystem::path source;
  std::string suite;                            // the suite's name
  std::string software_version;                 // of the run that wrote it
  std::map<std::string, Tolerance> tolerances;  // override the suite's (optional)
  Results results;
};

// Reads and checks a baseline file. Throws InputError naming the file and the field.
Baseline LoadBaseline(const std::filesystem::path& path);
// The same on the file's text.
Baseline ParseBaseline(const std::string& text, const std::filesystem::path& path);
// The baseline file text for `results` of `suite` (sorted keys, fixed precision: the same numbers give
// the same bytes). `keep`: results of cases not run this time (a --scene subset) are carried over.
std::string BaselineToJson(const Suite& suite, const Results& results, const Results& keep = {});

enum class Verdict { kSame, kBetter, kWorse, kNew };
const char* ToString(Verdict v);

struct Row {
  std::string case_id;
  std::string metric;       // "ng.hausdorff_mean_px"
  double baseline = 0;      // NaN: null in the baseline
  double now = 0;           // NaN: not measurable now
  double tolerance = 0;
  std::string why;          // the tolerance's reason
  Verdict verdict = Verdict::kSame;
};

// Every metric of `now` against `baseline`; lower is better for every metric. A value within the
// tolerance is the same; a metric that became unmeasurable (null) is worse, one that became
// measurable is better; one without a baseline value is new (not a failure). Tolerances: the
// baseline's, else the suite's. Throws InputError when the baseline is of another suite or has no
// result for any case run.
std::vector<Row> Compare(const Suite& suite, const Baseline& baseline, const Results& now);

// A fixed-width table: case, metric, baseline, now, delta, tolerance, verdict; then the worse rows
// again with their reasons.
std::string FormatTable(const std::vector<Row>& rows);
// JUnit XML: one <testsuite> per case, one <testcase> per metric, <failure> for each worse metric.
// `seconds`: wall time per case id.
std::string ToJUnitXml(const Suite& suite, const std::vector<Row>& rows, const std::map<std::string, double>& seconds);

}  // namespace softbench::experiments::regress
