#include "learning/model_store.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <type_traits>

#include <nlohmann/json.hpp>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/json_fields.h"
#include "common/json_number.h"

namespace softbench::learning {

namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

// %a prints the exact binary value; strtod reads it back exactly (C99/C++17).
std::string HexFloat(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buffer[40];
  std::snprintf(buffer, sizeof(buffer), "%a", v);
  return buffer;
}

json HexArray(const double* data, Eigen::Index n) {
  json a = json::array();
  for (Eigen::Index i = 0; i < n; ++i) a.push_back(HexFloat(data[i]));
  return a;
}

// A hex-float string as written by HexFloat ("nan" included).
double ParseHexFloat(const json& v, const std::string& name, const std::string& source) {
  if (!v.is_string()) JsonFields::Fail(source, name, v, "a hex-float string such as \"0x1.8p+0\"");
  const std::string& s = v.get_ref<const std::string&>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) JsonFields::Fail(source, name, v, "a hex-float number");
  return value;
}

// The array `key` of `expected` hex floats (`why` says what sets the length); its length is checked
// before anything that size is allocated.
Eigen::VectorXd HexVector(const JsonFields& f, const std::string& key, Eigen::Index expected, const std::string& why) {
  const json& a = f.Array(key);
  if (static_cast<Eigen::Index>(a.size()) != expected) {
    throw InputError(f.source() + ": " + f.Name(key) + " has " + std::to_string(a.size()) + " values, expected " +
                     std::to_string(expected) + " (" + why + ")");
  }
  Eigen::VectorXd v(expected);
  for (Eigen::Index i = 0; i < expected; ++i) v[i] = ParseHexFloat(a[i], f.Name(key) + "[" + std::to_string(i) + "]", f.source());
  return v;
}

json NormalizationToJson(const Normalization& z) {
  return {{"names", z.names},
          {"lower", HexArray(z.lower.data(), z.lower.size())},
          {"span", HexArray(z.span.data(), z.span.size())}};
}

Normalization NormalizationFromJson(const JsonFields& z, int expected) {
  Normalization n;
  n.names = z.Get<std::vector<std::string>>("names");
  if (static_cast<int>(n.names.size()) != expected) {
    throw InputError(z.source() + ": " + z.Name("names") + " has " + std::to_string(n.names.size()) +
                     " values, expected " + std::to_string(expected));
  }
  n.lower = HexVector(z, "lower", expected, "one per variable");
  n.span = HexVector(z, "span", expected, "one per variable");
  return n;
}

// Training provenance: informative, so only the types are checked.
TrainingProvenance ReadTraining(const JsonFields& t) {
  TrainingProvenance p;
  p.dataset = t.Get<std::string>("dataset");
  p.track = t.Get<std::string>("track");
  p.grid = t.Get<std::string>("grid", "");  // added within version 1: optional
  p.split = t.Get<std::string>("split");
  p.seed = t.Get<uint64_t>("seed");
  p.skip_cycles = t.Get<int>("skip_cycles", 0);  // added within version 1: optional
  if (p.skip_cycles < 0) t.Fail("skip_cycles", t.At("skip_cycles"), ">= 0");
  p.epochs = t.Get<int>("epochs");
  p.status = t.Get<std::string>("status");
  p.train_mse = t.NumberOrNaN("train_mse");
  p.test_mse = t.NumberOrNaN("test_mse");
  p.train_samples = t.Get<int>("train_samples");
  p.test_samples = t.Get<int>("test_samples");
  p.seconds = t.NumberOrNaN("seconds");
  return p;
}

// Resampling of the tracked contours (added within version 1: absent = none).
ContourResampling ReadResampling(const JsonFields& r) {
  ContourResampling m;
  try {
    m.mode = ParseResampleMode(r.Get<std::string>("mode"));
  } catch (const InputError& e) {
    throw InputError(r.source() + ": " + r.Name("mode") + ": " + e.what());
  }
  m.points = r.Get<int>("points");
  m.input_nodes = r.Get<int>("input_nodes");
  m.contour_nodes = r.Get<int>("contour_nodes");
  const Eigen::VectorXd centre = HexVector(r, "centre", 2, "x, y");
  m.centre_x = centre(0), m.centre_y = centre(1);
  m.Validate(r.source());
  return m;
}

// The network: its shape must agree with the header's node count before the weights are read.
Mlp ReadNetwork(const JsonFields& n, int node_count) {
  MlpShape s;
  s.inputs = n.Get<int>("inputs");
  s.hidden = n.Get<int>("hidden");
  s.outputs = n.Get<int>("outputs");
  s.Validate(n.source() + " network");
  if (s.inputs != kInputCount) n.Fail("inputs", n.At("inputs"), std::to_string(kInputCount));
  if (s.outputs != 2 * node_count) {
    n.Fail("outputs", n.At("outputs"), std::to_string(2 * node_count) + " (2 × node_count)");
  }
  const std::string hidden_activation = n.Get<std::string>("hidden_activation");
  const std::string output_activation = n.Get<std::string>("output_activation");
  if (hidden_activation != "tanh" || output_activation != "linear") {
    throw InputError(n.source() + ": network activations = '" + hidden_activation + "', '" + output_activation +
                     "', expected 'tanh', 'linear'");
  }
  const std::string dims_i = "hidden " + std::to_string(s.hidden) + " × inputs " + std::to_string(s.inputs);
  const std::string dims_o = "outputs " + std::to_string(s.outputs) + " × hidden " + std::to_string(s.hidden);
  const Eigen::Index n_w1 = Eigen::Index{s.hidden} * s.inputs, n_w2 = Eigen::Index{s.outputs} * s.hidden;
  const Eigen::VectorXd w1 = HexVector(n, "w1", n_w1, dims_i);
  const Eigen::VectorXd b1 = HexVector(n, "b1", s.hidden, "hidden");
  const Eigen::VectorXd w2 = HexVector(n, "w2", n_w2, dims_o);
  const Eigen::VectorXd b2 = HexVector(n, "b2", s.outputs, "outputs");
  Eigen::VectorXd w(s.ParameterCount());
  w << w1, b1, w2, b2;
  if (!w.allFinite()) throw InputError(n.source() + ": network weights contain a non-finite value");
  Mlp network(s);
  network.set_parameters(w);
  return network;
}

}  // namespace

std::string ModelToJson(const ContourModel& model) {
  model.Validate("model");
  const MlpShape& s = model.network.shape();
  const TrainingProvenance& p = model.training;
  const Eigen::VectorXd& w = model.network.parameters();
  const Eigen::Index n_w1 = Eigen::Index{s.hidden} * s.inputs, n_w2 = Eigen::Index{s.outputs} * s.hidden;
  json j;
  j["format"] = kModelFormatName;
  j["version"] = kModelFormatVersion;
  j["object"] = model.object;
  j["node_count"] = model.node_count;
  j["software_version"] = model.software_version;
  j["training"] = {{"dataset", p.dataset},
                   {"track", p.track},
                   {"grid", p.grid},
                   {"split", p.split},
                   {"skip_cycles", p.skip_cycles},
                   {"seed", p.seed},
                   {"epochs", p.epochs},
                   {"status", p.status},
                   {"train_mse", NumberOrNull(p.train_mse)},
                   {"test_mse", NumberOrNull(p.test_mse)},
                   {"train_samples", p.train_samples},
                   {"test_samples", p.test_samples},
                   {"seconds", NumberOrNull(p.seconds)}};
  if (model.resampling.enabled()) {
    const ContourResampling& r = model.resampling;
    j["resampling"] = {{"mode", ToString(r.mode)},
                       {"points", r.points},
                       {"input_nodes", r.input_nodes},
                       {"contour_nodes", r.contour_nodes},
                       {"centre", {HexFloat(r.centre_x), HexFloat(r.centre_y)}}};
  }
  j["network"] = {{"inputs", s.inputs},
                  {"hidden", s.hidden},
                  {"outputs", s.outputs},
                  {"hidden_activation", "tanh"},
                  {"output_activation", "linear"},
                  {"w1", HexArray(w.data(), n_w1)},
                  {"b1", HexArray(w.data() + n_w1, s.hidden)},
                  {"w2", HexArray(w.data() + n_w1 + s.hidden, n_w2)},
                  {"b2", HexArray(w.data() + n_w1 + s.hidden + n_w2, s.outputs)}};
  j["normalization"] = {{"inputs", NormalizationToJson(model.input_normalization)},
                        {"outputs", NormalizationToJson(model.output_normalization)}};
  return j.dump(1) + "\n";
}

ContourModel ModelFromJson(const std::string& text, const std::string& source,
                           int expected_node_count) {
  const json j = ParseJson(text, source);
  const JsonFields f(j, source);
  // Header: format and version first, so a file of another kind gets the right message.
  if (f.Get<std::string>("format") != kModelFormatName) {
    f.Fail("format", f.At("format"), std::string("\"") + kModelFormatName + "\"");
  }
  if (f.Get<int>("version") != kModelFormatVersion) {
    f.Fail("version", f.At("version"),
           std::to_string(kModelFormatVersion) + " (this software reads model format " +
               std::to_string(kModelFormatVersion) + " only)");
  }
  ContourModel model;
  model.object = f.Get<std::string>("object");
  model.node_count = static_cast<int>(f.Integer("node_count", 1, kMaxNodeCount));
  if (expected_node_count >= 0 && model.node_count != expected_node_count) {
    f.Fail("node_count", f.At("node_count"), std::to_string(expected_node_count));
  }
  model.software_version = f.Get<std::string>("software_version");
  model.training = ReadTraining(f.Child("training"));
  if (f.Has("resampling")) model.resampling = ReadResampling(f.Child("resampling"));
  model.network = ReadNetwork(f.Child("network"), model.node_count);
  const JsonFields z = f.Child("normalization");
  const MlpShape& s = model.network.shape();
  model.input_normalization = NormalizationFromJson(z.Child("inputs"), s.inputs);
  model.output_normalization = NormalizationFromJson(z.Child("outputs"), s.outputs);
  model.Validate(source);
  return model;
}

void SaveModel(const fs::path& path, const ContourModel& model) {
  WriteFileAtomically(path, ModelToJson(model));
}

ContourModel LoadModel(const fs::path& path, int expected_node_count) {
  return ModelFromJson(ReadFile(path, kMaxJsonFileBytes), path.string(), expected_node_count);
}

std::vector<ModelListing> ListModels(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(dir.string() + ": not a folder (expected a folder of model files)");
  }
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".json") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<ModelListing> listings;
  for (const fs::path& f : files) {
    ModelListing listing;
    listing.path = f;
    // JSON files of other kinds (a dataset.json, notes) are not part of the database: skip them.
    // A file that is not complete JSON may be a truncated model, so it is listed as invalid.
    try {
      const json j = ParseJson(ReadFile(f, kMaxJsonFileBytes), f.string());
      if (!j.is_object() || JsonFields(j, f.string()).Get<std::string>("format", "") != kModelFormatName) continue;
    } catch (const InputError&) {
    }
    try {
      listing.model = LoadModel(f);
      listing.valid = true;
    } catch (const InputError& e) {
      listing.error = e.what();
    }
    listings.push_back(std::move(listing));
  }
  return listings;
}

std::string FormatListing(const ModelListing& listing) {
  const std::string name = listing.path.filename().string();
  if (!listing.valid) return name + "  INVALID: " + listing.error;
  const ContourModel& m = listing.model;
  char mse[96];
  std::snprintf(mse, sizeof(mse), "train_mse=%.3g test_mse=%.3g", m.training.train_mse,
                m.training.test_mse);
  return name + "  object=" + m.object + " nodes=" + std::to_string(m.node_count) +
         " hidden=" + std::to_string(m.network.shape().hidden) +
         " epochs=" + std::to_string(m.training.epochs) + " " + mse + " status=" + m.training.status +
         " dataset=" + m.training.dataset;
}

}  // namespace softbench::learning
