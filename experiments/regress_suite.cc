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
#include "common/json_fields.h"
#include "common/json_number.h"
#include "common/number_list.h"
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

// The text of one JSON file, or InputError naming it.
std::string ReadJsonFile(const fs::path& path, const char* what) {
  std::error_code ec;  // a name too long for the system is no such file either (not a filesystem_error)
  if (!fs::is_regular_file(path, ec)) throw InputError(path.string() + ": no such " + std::string(what) + " file");
  return ReadFile(path, kMaxJsonFileBytes);
}

// A list, or one value standing for a list of one.
std::vector<json> List(const JsonFields& f, const std::string& key) {
  const json& v = f.At(key);
  std::vector<json> items = v.is_array() ? v.get<std::vector<json>>() : std::vector<json>{v};
  if (items.empty()) f.Fail(key, v, "at least one value");
  return items;
}

void CheckFormat(const JsonFields& f, const char* format) {
  if (f.Has("format") && f.Get<std::string>("format") != format) f.Fail("format", f.At("format"), std::string("\"") + format + "\"");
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

std::map<std::string, Tolerance> ReadTolerances(const JsonFields& parent) {
  std::map<std::string, Tolerance> out;
  const JsonFields all = parent.Child("tolerances");
  for (const auto& [key, value] : parent.At("tolerances").items()) {
    if (!KnownToleranceKey(key)) {
      std::string list;
      for (const MetricSpec& m : kMetrics) {
        if (list.find(std::string(m.name) + ",") == std::string::npos) list += std::string(m.name) + ", ";
      }
      throw InputError(parent.source() + ": unknown metric " + all.Name(key) + ", expected one of " + list +
                       "optionally prefixed by a method (\"hsv.E\")");
    }
    const JsonFields t(value, parent.source(), all.Name(key));
    Tolerance tol;
    if (t.Has("abs")) tol.abs = t.Number("abs", 0, 1e9);
    if (t.Has("rel")) tol.rel = t.Number("rel", 0, 1e3);
    tol.why = t.Get<std::string>("why");
    if (tol.why.empty()) t.Fail("why", t.At("why"), "a reason for this tolerance");
    t.RejectUnknown();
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
    for (const auto& [key, v] : metrics) m[key] = NumberOrNull(v);
    j[id] = m;
  }
  return j;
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
  const json doc = ParseJson(text, path.string());
  const std::string file = path.string();
  const JsonFields f(doc, file);
  CheckFormat(f, kSuiteFormat);
  Suite s;
  s.source = path;
  s.name = f.Get<std::string>("name");
  if (!std::regex_match(s.name, std::regex("[A-Za-z0-9_.-]+"))) {
    f.Fail("name", f.At("name"), "letters, digits, '_', '.' or '-'");
  }
  s.description = f.Get<std::string>("description", "");

  // What to run: scenes x seeds x frames x sizes, and the methods.
  const auto scenes = List(f, "scenes");
  for (size_t i = 0; i < scenes.size(); ++i) {
    const std::string name = "scenes[" + std::to_string(i) + "]";
    if (!scenes[i].is_string() || scenes[i].get<std::string>().empty()) f.Fail(name, scenes[i], "a scene name");
    s.scenes.push_back(scenes[i].get<std::string>());
  }
  if (f.Has("seeds")) {
    const auto seeds = List(f, "seeds");
    for (size_t i = 0; i < seeds.size(); ++i) {
      s.seeds.push_back(static_cast<uint64_t>(f.IntegerIn(seeds[i], "seeds[" + std::to_string(i) + "]", 0, 1LL << 53)));
    }
  } else {
    s.seeds = {1};
  }
  const auto frames = List(f, "frames");
  for (size_t i = 0; i < frames.size(); ++i) {
    s.frames.push_back(static_cast<int>(f.IntegerIn(frames[i], "frames[" + std::to_string(i) + "]", 2, 100000)));
  }
  const auto sizes = List(f, "sizes");
  for (size_t i = 0; i < sizes.size(); ++i) {
    const std::string name = "sizes[" + std::to_string(i) + "]";
    const auto wh = ParseWidthHeight(sizes[i].is_string() ? sizes[i].get<std::string>() : "");
    if (!wh) f.Fail(name, sizes[i], "\"WIDTHxHEIGHT\", e.g. \"160x120\"");
    const auto [w, h] = *wh;
    if (w < 16 || h < 16 || w > 640 || h > 480) f.Fail(name, sizes[i], "a size from 16x16 up to 640x480");
    s.sizes.emplace_back(w, h);
  }
  // Cases() lists them all before anything runs: a list pasted too long must not exhaust memory.
  const double cases = double(s.scenes.size()) * double(s.seeds.size()) * double(s.frames.size()) * double(s.sizes.size());
  if (cases > kMaxCases) {
    throw InputError(file + ": " + FormatCsvNumber(cases) + " cases (scenes x seeds x frames x sizes), expected at most " +
                     std::to_string(kMaxCases));
  }
  const auto methods = List(f, "methods");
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
  if (f.Has("tracker")) s.tracker = vision::TrackerSettingsFromJson(f.Child("tracker"));

  // The learning step.
  if (f.Has("learning")) {
    const JsonFields l = f.Child("learning");
    if (l.Has("hidden")) s.learning.hidden = static_cast<int>(l.Integer("hidden", 1, 10000));
    if (l.Has("epochs")) s.learning.epochs = static_cast<int>(l.Integer("epochs", 1, 10000000));
    if (l.Has("split")) {
      s.learning.split = l.Get<std::string>("split");
      if (s.learning.split != "cycle" && s.learning.split != "random") l.Fail("split", l.At("split"), "cycle or random");
    }
    if (l.Has("seed")) s.learning.seed = static_cast<uint64_t>(l.Integer("seed", 0, 1LL << 53));
    l.RejectUnknown();
  }

  // A tolerance for every metric measured.
  s.tolerances = ReadTolerances(f);
  f.RejectUnknown();
  for (const std::string& key : s.MetricKeys()) s.ToleranceOf(key);
  return s;
}

Baseline LoadBaseline(const fs::path& path) { return ParseBaseline(ReadJsonFile(path, "baseline"), path); }

Baseline ParseBaseline(const std::string& text, const fs::path& path) {
  const json doc = ParseJson(text, path.string());
  const std::string file = path.string();
  const JsonFields f(doc, file);
  CheckFormat(f, kBaselineFormat);
  Baseline b;
  b.source = path;
  b.suite = f.Get<std::string>("suite");
  b.software_version = f.Get<std::string>("software_version", "");
  f.Has("note");  // for people; a known field that nothing reads
  if (f.Has("tolerances")) b.tolerances = ReadTolerances(f);
  const JsonFields results = f.Child("results");
  for (const auto& [id, metrics] : f.At("results").items()) {
    const JsonFields m = results.Child(id);
    for (const auto& [key, value] : metrics.items()) {
      if (!KnownToleranceKey(key) || key.find('.') == std::string::npos) {
        throw InputError(file + ": unknown metric " + m.Name(key) + ", expected method.metric (e.g. ng.E)");
      }
      b.results[id][key] = m.NumberOrNaN(key);
    }
  }
  f.RejectUnknown();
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
