#include "experiments/regress_suite.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <regex>
#include <set>

#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/markup_escape.h"
#include "common/json_input.h"
#include "common/version.h"

namespace softbench::experiments::regress {
namespace {
namespace fs = std::filesystem;
using nlohmann::json;

// The metrics of each method, in table order. Lower is better for all of them.
struct MetricSpec {
  const char* method;
  const char* name;
};
constexpr MetricSpec kMetrics[] = {
    {"ng", "E"},                          // pixel error of the GNG-colour segmentation (eq. 1)
    {"ng", "hausdorff_mean_px"},          // NG contour vs exact contour, mean over frames (eqs. 2-3)
    {"ng", "hausdorff_max_px"},           // ... worst frame
    {"ng", "marker_mean_px"},             // per-marker error of the NG nodes
    {"ng", "lost_frames"},                // frames the NG tracker lost
    {"ng", "prediction_test_px"},         // network trained on the NG track: test-set contour error
    {"chan-vese", "hausdorff_mean_px"},   // Chan-Vese contour vs exact contour
    {"chan-vese", "hausdorff_max_px"},
    {"chan-vese", "lost_frames"},
    {"hsv", "E"},                         // pixel error of the classical HSV segmentation
};

std::string Dump(const json& v) { return JsonForMessage(v); }

// The text of one JSON file, or InputError naming it.
std::string ReadJsonFile(const fs::path& path, const char* what) {
  std::error_code ec;  // a name too long for the system is no such file either (not a filesystem_error)
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string() + ": no such " + std::string(what) + " file");
  return ReadFile(path, kMaxJsonFileBytes);
}

// Parses one JSON file's text, or InputError naming the file.
json ParseText(const std::string& text, const fs::path& path) {
  try {
    return ParseJson(text, path.string());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number too large for a double
    throw InputError(path.string() + ": not valid JSON (" + e.what() + ")");
  }
}

// Field access that names the file and the field in every error.
class Fields {
 public:
  Fields(const json& object, std::string file, std::string prefix)
      : object_(object), file_(std::move(file)), prefix_(std::move(prefix)) {
    if (!object_.is_object()) Fail("", object_, "an object");
  }
  bool Has(const std::string& key) const { return object_.contains(key); }
  const json& At(const std::string& key) const {
    if (!object_.contains(key)) throw InputError(file_ + ": " + Name(key) + " is missing");
    return object_.at(key);
  }
  [[noreturn]] void Fail(const std::string& key, const json& v, const std::string& expected) const {
    throw InputError(file_ + ": " + (key.empty() && prefix_.empty() ? std::string("the document") : Name(key)) +
                     " = " + Dump(v) + ", expected " + expected);
  }
  std::string Name(const std::string& key) const {
    return prefix_.empty() ? key : key.empty() ? prefix_ : prefix_ + "." + key;
  }
  std::string String(const std::string& key) const {
    const json& v = At(key);
    if (!v.is_string()) Fail(key, v, "a string");
    return v.get<std::string>();
  }
  std::string String(const std::string& key, const std::string& fallback) const {
    return Has(key) ? String(key) : fallback;
  }
  double Number(const std::string& key, double lo, double hi) const {
    const json& v = At(key);
    if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) {
      Fail(key, v, "a number in [" + Short(lo) + ", " + Short(hi) + "]");
    }
    return v.get<double>();
  }
  long long Integer(const std::string& key, long long lo, long long hi) const { return IntegerOf(key, At(key), lo, hi); }
  long long IntegerOf(const std::string& name, const json& v, long long lo, long long hi) const {
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi) {
      Fail(name, v, "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    }
    return v.get<long long>();
  }
  // A list, or one value standing for a list of one.
  std::vector<json> List(const std::string& key) const {
    const json& v = At(key);
    std::vector<json> items = v.is_array() ? v.get<std::vector<json>>() : std::vector<json>{v};
    if (items.empty()) Fail(key, v, "at least one value");
    return items;
  }
  void OnlyKnown(const std::set<std::string>& known) const {
    for (const auto& [key, value] : object_.items()) {
      if (known.count(key)) continue;
      std::string list;
      for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
      throw InputError(file_ + ": unknown field " + Name(key) + ", expected one of " + list);
    }
  }
  const json& object() const { return object_; }
  const std::string& file() const { return file_; }

  static std::string Short(double v) {
    char b[32];
    std::snprintf(b, sizeof(b), "%g", v);
    return b;
  }

 private:
  const json& object_;
  std::string file_, prefix_;
};

void CheckFormat(const Fields& f, const char* format) {
  if (f.Has("format") && f.String("format") != format) f.Fail("format", f.At("format"), std::string("\"") + format + "\"");
  if (f.Has("version") && f.Integer("version", 0, 1000) != kFormatVersion) {
    f.Fail("version", f.At("version"), std::to_string(kFormatVersion));
  }
}

// A metric key's parts are known: "E", "hsv.E", …
bool KnownToleranceKey(const std::string& key) {
  for (const MetricSpec& m : kMetrics) {
    if (key == m.name || key == std::string(m.method) + "." + m.name) return true;
  }
  return false;
}

std::map<std::string, Tolerance> ReadTolerances(const Fields& parent) {
  std::map<std::string, Tolerance> out;
  const Fields all(parent.At("tolerances"), parent.file(), parent.Name("tolerances"));
  for (const auto& [key, value] : all.object().items()) {
    if (!KnownToleranceKey(key)) {
      std::string list;
      for (const MetricSpec& m : kMetrics) {
        if (list.find(std::string(m.name) + ",") == std::string::npos) list += std::string(m.name) + ", ";
      }
      throw InputError(parent.file() + ": unknown metric " + all.Name(key) + ", expected one of " + list +
                       "optionally prefixed by a method (\"hsv.E\")");
    }
    const Fields t(value, parent.file(), all.Name(key));
    t.OnlyKnown({"abs", "rel", "why"});
    Tolerance tol;
    if (t.Has("abs")) tol.abs = t.Number("abs", 0, 1e9);
    if (t.Has("rel")) tol.rel = t.Number("rel", 0, 1e3);
    tol.why = t.String("why");
    if (tol.why.empty()) t.Fail("why", t.At("why"), "a reason for this tolerance");
    out[key] = tol;
  }
  return out;
}

std::string Num(double v, const char* fmt = "%.5g") {
  if (!std::isfinite(v)) return "-";
  char b[32];
  std::snprintf(b, sizeof(b), fmt, v);
  return b;
}

json ResultsToJson(const Results& results) {
  json j = json::object();
  for (const auto& [id, metrics] : results) {
    json m = json::object();
    for (const auto& [key, v] : metrics) m[key] = std::isfinite(v) ? json(v) : json(nullptr);
    j[id] = m;
  }
  return j;
}

// A suite's "tracker" object: the track flags' names and ranges (vision/tracker_settings.h).
vision::TrackerSettings ParseTracker(const Fields& t, const std::string& file) {
  t.OnlyKnown({"roi", "hsv_rect", "tolerance", "grid", "node_spacing", "max_nodes", "motion_threshold", "median",
               "restore", "arc_weight", "ng_epochs", "shade_min_value", "close", "node_order", "project_nodes",
               "realign", "seed"});
  const auto number = [&](const char* name, vision::SettingRange r) { return t.Number(name, r.min, r.max); };
  const auto integer = [&](const char* name, vision::SettingRange r) {
    return static_cast<int>(t.Integer(name, r.min, r.max));
  };
  const auto on_off = [&](const char* name, std::string* value) {
    *value = t.String(name);
    if (*value != "on" && *value != "off") t.Fail(name, t.At(name), "on or off");
  };
  vision::TrackerSettings v;
  if (t.Has("roi")) v.roi = t.String("roi");
  if (t.Has("hsv_rect")) v.hsv_rect = t.String("hsv_rect");
  if (t.Has("tolerance")) v.tolerance = t.String("tolerance");
  if (t.Has("grid")) {
    v.grid = t.String("grid");
    if (v.grid != "auto" && v.grid != "on" && v.grid != "off") t.Fail("grid", t.At("grid"), "auto, on or off");
  }
  if (t.Has("node_spacing")) v.node_spacing = number("node_spacing", vision::kNodeSpacingRange);
  if (t.Has("max_nodes")) v.max_nodes = integer("max_nodes", vision::kMaxNodesRange);
  if (t.Has("motion_threshold")) v.motion_threshold = integer("motion_threshold", vision::kMotionThresholdRange);
  if (t.Has("median")) v.median = integer("median", vision::kMedianRange);
  if (t.Has("restore")) v.restore = integer("restore", vision::kRestoreRange);
  if (t.Has("arc_weight")) v.arc_weight = number("arc_weight", vision::kArcWeightRange);
  if (t.Has("ng_epochs")) v.ng_epochs = integer("ng_epochs", vision::kNgEpochsRange);
  if (t.Has("shade_min_value")) v.shade_min_value = number("shade_min_value", vision::kShadeMinValueRange);
  if (t.Has("close")) v.close = integer("close", vision::kCloseRange);
  if (t.Has("node_order")) on_off("node_order", &v.node_order);
  if (t.Has("project_nodes")) on_off("project_nodes", &v.project_nodes);
  if (t.Has("realign")) v.realign = number("realign", vision::kRealignRange);
  if (t.Has("seed")) v.seed = static_cast<uint64_t>(t.Integer("seed", 0, 1LL << 53));
  try {
    vision::MakeParams(v, std::nullopt);
  } catch (const InputError& e) {
    throw InputError(file + ": tracker: " + e.what());
  }
  return v;
}

}  // namespace

double Tolerance::Of(double baseline) const {
  return std::max(abs, std::isfinite(baseline) ? rel * std::fabs(baseline) : 0.0);
}

std::string Case::Id() const {
  return scene + "/seed" + std::to_string(seed) + "/" + std::to_string(frames) + "f/" + std::to_string(width) + "x" +
         std::to_string(height);
}

std::vector<Case> Suite::Cases() const {
  std::vector<Case> cases;
  for (const std::string& scene : scenes) {
    for (uint64_t seed : seeds) {
      for (int n : frames) {
        for (const auto& [w, h] : sizes) cases.push_back({scene, seed, n, w, h});
      }
    }
  }
  return cases;
}

std::vector<std::string> Suite::MetricKeys() const {
  std::vector<std::string> keys;
  for (const MetricSpec& m : kMetrics) {
    if (std::find(methods.begin(), methods.end(), m.method) != methods.end()) {
      keys.push_back(std::string(m.method) + "." + m.name);
    }
  }
  return keys;
}

const Tolerance& Suite::ToleranceOf(const std::string& key) const {
  if (auto it = tolerances.find(key); it != tolerances.end()) return it->second;
  const std::string metric = key.substr(key.find('.') + 1);
  if (auto it = tolerances.find(metric); it != tolerances.end()) return it->second;
  throw InputError(source.string() + ": tolerances." + metric + " is missing (metric " + key +
                   " is measured; give {\"abs\": …, \"rel\": …, \"why\": \"…\"})");
}

Suite LoadSuite(const fs::path& path) { return ParseSuite(ReadJsonFile(path, "suite"), path); }

Suite ParseSuite(const std::string& text, const fs::path& path) {
  const json doc = ParseText(text, path);
  const std::string file = path.string();
  const Fields f(doc, file, "");
  f.OnlyKnown({"format", "version", "name", "description", "scenes", "seeds", "frames", "sizes", "methods",
               "tracker", "learning", "tolerances"});
  CheckFormat(f, kSuiteFormat);
  Suite s;
  s.source = path;
  s.name = f.String("name");
  if (!std::regex_match(s.name, std::regex("[A-Za-z0-9_.-]+"))) {
    f.Fail("name", f.At("name"), "letters, digits, '_', '.' or '-'");
  }
  s.description = f.String("description", "");

  // What to run: scenes x seeds x frames x sizes, and the methods.
  const auto scenes = f.List("scenes");
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string name = "scenes[" + std::to_string(i) + "]";
    if (!scenes[i].is_string() || scenes[i].get<std::string>().empty()) f.Fail(name, scenes[i], "a scene name");
    s.scenes.push_back(scenes[i].get<std::string>());
  }
  if (f.Has("seeds")) {
    const auto seeds = f.List("seeds");
    for (size_t i = 0; i < seeds.size(); ++i) {
      s.seeds.push_back(static_cast<uint64_t>(f.IntegerOf("seeds[" + std::to_string(i) + "]", seeds[i], 0, 1LL << 53)));
    }
  } else {
    s.seeds = {1};
  }
  const auto frames = f.List("frames");
  for (size_t i = 0; i < frames.size(); ++i) {
    s.frames.push_back(static_cast<int>(f.IntegerOf("frames[" + std::to_string(i) + "]", frames[i], 2, 100000)));
  }
  const auto sizes = f.List("sizes");
  for (size_t i = 0; i < sizes.size(); ++i) {
    const std::string name = "sizes[" + std::to_string(i) + "]";
    std::smatch m;
    const std::string text = sizes[i].is_string() ? sizes[i].get<std::string>() : "";
    if (!std::regex_match(text, m, std::regex("([0-9]{1,4})x([0-9]{1,4})"))) {
      f.Fail(name, sizes[i], "\"WIDTHxHEIGHT\", e.g. \"160x120\"");
    }
    const int w = std::stoi(m[1]), h = std::stoi(m[2]);
    if (w < 16 || h < 16 || w > 640 || h > 480) f.Fail(name, sizes[i], "a size from 16x16 up to 640x480");
    s.sizes.emplace_back(w, h);
  }
  // Cases() lists them all before anything runs: a list pasted too long must not exhaust memory.
  const double cases = double(s.scenes.size()) * double(s.seeds.size()) * double(s.frames.size()) * double(s.sizes.size());
  if (cases > kMaxCases) {
    throw InputError(file + ": " + FormatCsvNumber(cases) + " cases (scenes x seeds x frames x sizes), expected at most " +
                     std::to_string(kMaxCases));
  }
  const auto methods = f.List("methods");
  for (size_t i = 0; i < methods.size(); ++i) {
    const std::string name = "methods[" + std::to_string(i) + "]";
    const std::string m = methods[i].is_string() ? methods[i].get<std::string>() : "";
    if (std::find(std::begin(kMethods), std::end(kMethods), m) == std::end(kMethods)) {
      f.Fail(name, methods[i], "one of ng, chan-vese, hsv");
    }
    if (std::find(s.methods.begin(), s.methods.end(), m) != s.methods.end()) f.Fail(name, methods[i], "no repeat");
    s.methods.push_back(m);
  }

  // Tracker overrides: the names of the track flags, checked as the flags are.
  if (f.Has("tracker")) s.tracker = ParseTracker(Fields(f.At("tracker"), file, "tracker"), file);

  // The learning step.
  if (f.Has("learning")) {
    const Fields l(f.At("learning"), file, "learning");
    l.OnlyKnown({"hidden", "epochs", "split", "seed"});
    if (l.Has("hidden")) s.learning.hidden = static_cast<int>(l.Integer("hidden", 1, 10000));
    if (l.Has("epochs")) s.learning.epochs = static_cast<int>(l.Integer("epochs", 1, 10000000));
    if (l.Has("split")) {
      s.learning.split = l.String("split");
      if (s.learning.split != "cycle" && s.learning.split != "random") l.Fail("split", l.At("split"), "cycle or random");
    }
    if (l.Has("seed")) s.learning.seed = static_cast<uint64_t>(l.Integer("seed", 0, 1LL << 53));
  }

  // A tolerance for every metric measured.
  s.tolerances = ReadTolerances(f);
  for (const std::string& key : s.MetricKeys()) s.ToleranceOf(key);
  return s;
}

Baseline LoadBaseline(const fs::path& path) { return ParseBaseline(ReadJsonFile(path, "baseline"), path); }

Baseline ParseBaseline(const std::string& text, const fs::path& path) {
  const json doc = ParseText(text, path);
  const std::string file = path.string();
  const Fields f(doc, file, "");
  f.OnlyKnown({"format", "version", "suite", "software_version", "note", "tolerances", "results"});
  CheckFormat(f, kBaselineFormat);
  Baseline b;
  b.source = path;
  b.suite = f.String("suite");
  b.software_version = f.String("software_version", "");
  if (f.Has("tolerances")) b.tolerances = ReadTolerances(f);
  const Fields results(f.At("results"), file, "results");
  for (const auto& [id, metrics] : results.object().items()) {
    const Fields m(metrics, file, "results." + id);
    for (const auto& [key, value] : m.object().items()) {
      if (!KnownToleranceKey(key) || key.find('.') == std::string::npos) {
        throw InputError(file + ": unknown metric " + m.Name(key) + ", expected method.metric (e.g. ng.E)");
      }
      if (value.is_null()) {
        b.results[id][key] = NAN;
      } else if (value.is_number()) {
        b.results[id][key] = value.get<double>();
      } else {
        m.Fail(key, value, "a number or null");
      }
    }
  }
  return b;
}

std::string BaselineToJson(const Suite& suite, const Results& results, const Results& keep) {
  Results all = keep;
  for (const auto& [id, metrics] : results) all[id] = metrics;
  json j;
  j["format"] = kBaselineFormat;
  j["version"] = kFormatVersion;
  j["suite"] = suite.name;
  j["software_version"] = kSoftwareVersion;
  j["note"] = "written by softbench regress --update-baseline; tolerances are in the suite file " +
              suite.source.filename().string() + " (a \"tolerances\" object here would override them)";
  j["results"] = ResultsToJson(all);
  return j.dump(2) + "\n";
}

const char* ToString(Verdict v) {
  switch (v) {
    case Verdict::kSame: return "same";
    case Verdict::kBetter: return "better";
    case Verdict::kWorse: return "WORSE";
    case Verdict::kNew: return "new";
  }
  return "?";
}

std::vector<Row> Compare(const Suite& suite, const Baseline& baseline, const Results& now) {
  if (baseline.suite != suite.name) {
    throw InputError(baseline.source.string() + ": suite = \"" + baseline.suite + "\", expected \"" + suite.name +
                     "\" (the baseline of another suite)");
  }
  std::vector<Row> rows;
  int matched = 0;
  for (const auto& [id, metrics] : now) {
    const auto b_case = baseline.results.find(id);
    for (const std::string& key : suite.MetricKeys()) {
      const auto it = metrics.find(key);
      if (it == metrics.end()) continue;
      Row r;
      r.case_id = id;
      r.metric = key;
      r.now = it->second;
      r.baseline = NAN;
      const Tolerance* tol = nullptr;
      const std::string metric = key.substr(key.find('.') + 1);
      for (const std::string& k : {key, metric}) {
        if (!tol && baseline.tolerances.count(k)) tol = &baseline.tolerances.at(k);
      }
      if (!tol) tol = &suite.ToleranceOf(key);
      r.why = tol->why;
      const bool has_baseline = b_case != baseline.results.end() && b_case->second.count(key);
      if (!has_baseline) {
        r.verdict = Verdict::kNew;
        r.tolerance = tol->abs;
        rows.push_back(r);
        continue;
      }
      ++matched;
      r.baseline = b_case->second.at(key);
      r.tolerance = tol->Of(r.baseline);
      const bool b_ok = std::isfinite(r.baseline), n_ok = std::isfinite(r.now);
      if (!b_ok && !n_ok) {
        r.verdict = Verdict::kSame;
      } else if (!n_ok) {
        r.verdict = Verdict::kWorse;  // no longer measurable (e.g. every frame lost)
      } else if (!b_ok) {
        r.verdict = Verdict::kBetter;
      } else {
        const double delta = r.now - r.baseline;
        r.verdict = delta > r.tolerance ? Verdict::kWorse : delta < -r.tolerance ? Verdict::kBetter : Verdict::kSame;
      }
      rows.push_back(r);
    }
  }
  if (matched == 0 && !rows.empty()) {
    throw InputError(baseline.source.string() + ": results has no value for any case of this run (first: " +
                     rows.front().case_id + "); write one with --update-baseline");
  }
  return rows;
}

std::string FormatTable(const std::vector<Row>& rows) {
  std::string out;
  char line[512];
  size_t w = 4;
  for (const Row& r : rows) w = std::max(w, r.case_id.size());
  std::snprintf(line, sizeof(line), "%-*s  %-28s %12s %12s %12s %10s  %s\n", static_cast<int>(w), "case", "metric",
                "baseline", "now", "delta", "tolerance", "verdict");
  out += line;
  int counts[4] = {0, 0, 0, 0};
  for (const Row& r : rows) {
    const double delta = std::isfinite(r.now) && std::isfinite(r.baseline) ? r.now - r.baseline : NAN;
    std::snprintf(line, sizeof(line), "%-*s  %-28s %12s %12s %12s %10s  %s\n", static_cast<int>(w), r.case_id.c_str(),
                  r.metric.c_str(), Num(r.baseline).c_str(), Num(r.now).c_str(), Num(delta, "%+.4g").c_str(),
                  Num(r.tolerance, "%.3g").c_str(), ToString(r.verdict));
    out += line;
    ++counts[static_cast<int>(r.verdict)];
  }
  std::snprintf(line, sizeof(line), "%zu metrics: %d worse, %d better, %d same, %d new\n", rows.size(),
                counts[static_cast<int>(Verdict::kWorse)], counts[static_cast<int>(Verdict::kBetter)],
                counts[static_cast<int>(Verdict::kSame)], counts[static_cast<int>(Verdict::kNew)]);
  out += line;
  for (const Row& r : rows) {
    if (r.verdict != Verdict::kWorse) continue;
    if (std::isfinite(r.now)) {
      std::snprintf(line, sizeof(line), "WORSE %s %s: %s -> %s (%+.4g, tolerance %.3g: %s)\n", r.case_id.c_str(),
                    r.metric.c_str(), Num(r.baseline).c_str(), Num(r.now).c_str(), r.now - r.baseline, r.tolerance,
                    r.why.c_str());
    } else {
      std::snprintf(line, sizeof(line), "WORSE %s %s: %s -> not measurable any more\n", r.case_id.c_str(),
                    r.metric.c_str(), Num(r.baseline).c_str());
    }
    out += line;
  }
  return out;
}

std::string ToJUnitXml(const Suite& suite, const std::vector<Row>& rows, const std::map<std::string, double>& seconds) {
  // Group the rows by case, in order of appearance.
  std::vector<std::string> ids;
  for (const Row& r : rows) {
    if (std::find(ids.begin(), ids.end(), r.case_id) == ids.end()) ids.push_back(r.case_id);
  }
  int failures = 0;
  double total_s = 0;
  for (const Row& r : rows) failures += r.verdict == Verdict::kWorse;
  for (const auto& [id, s] : seconds) total_s += s;
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  char b[256];
  std::snprintf(b, sizeof(b), "<testsuites name=\"softbench regress %s\" tests=\"%zu\" failures=\"%d\" time=\"%.3f\">\n",
                EscapeMarkup(suite.name).c_str(), rows.size(), failures, total_s);
  out += b;
  for (const std::string& id : ids) {
    int n = 0, f = 0;
    for (const Row& r : rows) {
      if (r.case_id == id) ++n, f += r.verdict == Verdict::kWorse;
    }
    const auto t = seconds.find(id);
    std::snprintf(b, sizeof(b), "  <testsuite name=\"%s.%s\" tests=\"%d\" failures=\"%d\" errors=\"0\" time=\"%.3f\">\n",
                  EscapeMarkup(suite.name).c_str(), EscapeMarkup(id).c_str(), n, f, t != seconds.end() ? t->second : 0.0);
    out += b;
    for (const Row& r : rows) {
      if (r.case_id != id) continue;
      const std::string classname = EscapeMarkup(suite.name + "." + id);
      const std::string summary =
          "baseline " + Num(r.baseline) + ", now " + Num(r.now) + ", tolerance " + Num(r.tolerance, "%.3g");
      const std::string verdict = ToString(r.verdict);
      out += "    <testcase classname=\"" + classname + "\" name=\"" + EscapeMarkup(r.metric) + "\" time=\"0\">\n";
      if (r.verdict == Verdict::kWorse) {
        out += "      <failure message=\"" + EscapeMarkup(verdict + ": " + summary) + "\" type=\"regression\">" +
               EscapeMarkup(r.case_id + " " + r.metric + " got worse: " + summary + " (" + r.why + ")") + "</failure>\n";
      } else {
        out += "      <system-out>" + EscapeMarkup(verdict + ": " + summary) + "</system-out>\n";
      }
      out += "    </testcase>\n";
    }
    out += "  </testsuite>\n";
  }
  out += "</testsuites>\n";
  return out;
}

}  // namespace softbench::experiments::regress
