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
#include "common/json_input.h"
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

// Readers: each names the source and the dotted field path.
const json& Member(const json& j, const std::string& key, const std::string& where,
                   const std::string& source) {
  if (!j.is_object()) throw InputError(source + ": field '" + where + "' is not an object");
  auto it = j.find(key);
  if (it == j.end()) {
    throw InputError(source + ": missing field '" + (where.empty() ? key : where + "." + key) + "'");
  }
  return *it;
}

template <typename T>
T Get(const json& j, const std::string& key, const std::string& where, const std::string& source) {
  const json& v = Member(j, key, where, source);
  const std::string name = where.empty() ? key : where + "." + key;
  try {
    if constexpr (std::is_integral_v<T>) {
      // Exactly an integer that fits T: no truncation of 1e10 or wrapping of -1.
      const bool fits = v.is_number_unsigned() ? v.get<uint64_t>() <= uint64_t(std::numeric_limits<T>::max())
                        : v.is_number_integer() ? v.get<int64_t>() >= int64_t(std::numeric_limits<T>::min()) &&
                                                      (std::is_unsigned_v<T> || v.get<int64_t>() <= int64_t(std::numeric_limits<T>::max()))
                                                : false;
      if (!fits) throw json::type_error::create(302, "not an integer of the field's range", &v);
    }
    return v.get<T>();
  } catch (const json::exception&) {
    throw InputError(source + ": field '" + name + "' has the wrong type (" + JsonForMessage(v) + ")");
  }
}

double ParseHexFloat(const json& v, const std::string& name, const std::string& source) {
  if (!v.is_string()) {
    throw InputError(source + ": field '" + name + "' = " + JsonForMessage(v) +
                     ", expected a hex-float string such as \"0x1.8p+0\"");
  }
  const std::string& s = v.get_ref<const std::string&>();
  if (s == "nan") return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size() || errno == ERANGE) {
    throw InputError(source + ": field '" + name + "' = \"" + s + "\", expected a hex-float number");
  }
  return value;
}

Eigen::VectorXd HexVector(const json& j, const std::string& key, const std::string& where,
                          Eigen::Index expected, const std::string& why, const std::string& source) {
  const json& a = Member(j, key, where, source);
  const std::string name = where + "." + key;
  if (!a.is_array()) throw InputError(source + ": field '" + name + "' is not an array");
  if (static_cast<Eigen::Index>(a.size()) != expected) {
    throw InputError(source + ": field '" + name + "' has " + std::to_string(a.size()) +
                     " values, expected " + std::to_string(expected) + " (" + why + ")");
  }
  Eigen::VectorXd v(expected);
  for (Eigen::Index i = 0; i < expected; ++i) {
    v[i] = ParseHexFloat(a[i], name + "[" + std::to_string(i) + "]", source);
  }
  return v;
}

json NormalizationToJson(const Normalization& z) {
  return {{"names", z.names},
          {"lower", HexArray(z.lower.data(), z.lower.size())},
          {"span", HexArray(z.span.data(), z.span.size())}};
}

Normalization NormalizationFromJson(const json& j, const std::string& where, int expected,
                                    const std::string& source) {
  Normalization z;
  z.names = Get<std::vector<std::string>>(j, "names", where, source);
  if (static_cast<int>(z.names.size()) != expected) {
    throw InputError(source + ": field '" + where + ".names' has " + std::to_string(z.names.size()) +
                     " values, expected " + std::to_string(expected));
  }
  z.lower = HexVector(j, "lower", where, expected, "one per variable", source);
  z.span = HexVector(j, "span", where, expected, "one per variable", source);
  return z;
}

double NumberOrNaN(const json& j, const std::string& key) {
  auto it = j.find(key);
  if (it == j.end() || !it->is_number()) return std::numeric_limits<double>::quiet_NaN();
  return it->get<double>();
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
  // A truncated file is not a complete JSON document: say so before anything else.
  json j;
  try {
    j = ParseJson(text, source);
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number too large for a double
    throw InputError(source + ": not a complete JSON document (truncated or corrupt file?): " +
                     std::string(e.what()));
  }
  if (!j.is_object()) throw InputError(source + ": expected a JSON object at the top level");

  // Header: format and version first, so a file of another kind gets the right message.
  const std::string format = Get<std::string>(j, "format", "", source);
  if (format != kModelFormatName) {
    throw InputError(source + ": format = '" + format + "', expected '" + kModelFormatName + "'");
  }
  const int version = Get<int>(j, "version", "", source);
  if (version != kModelFormatVersion) {
    throw InputError(source + ": version = " + std::to_string(version) + ", expected " +
                     std::to_string(kModelFormatVersion) + " (this software reads model format " +
                     std::to_string(kModelFormatVersion) + " only)");
  }
  ContourModel model;
  model.object = Get<std::string>(j, "object", "", source);
  model.node_count = Get<int>(j, "node_count", "", source);
  if (model.node_count < 1 || model.node_count > kMaxNodeCount) {
    throw InputError(source + ": node_count = " + std::to_string(model.node_count) + ", expected 1.." +
                     std::to_string(kMaxNodeCount));
  }
  if (expected_node_count >= 0 && model.node_count != expected_node_count) {
    throw InputError(source + ": node_count = " + std::to_string(model.node_count) + ", expected " +
                     std::to_string(expected_node_count));
  }
  model.software_version = Get<std::string>(j, "software_version", "", source);

  // Training provenance: informative, so only the types are checked.
  const json& t = Member(j, "training", "", source);
  TrainingProvenance& p = model.training;
  p.dataset = Get<std::string>(t, "dataset", "training", source);
  p.track = Get<std::string>(t, "track", "training", source);
  // Added within version 1: optional. (value() threw nlohmann's type_error on a grid that is not a string.)
  p.grid = t.contains("grid") ? Get<std::string>(t, "grid", "training", source) : std::string();
  p.split = Get<std::string>(t, "split", "training", source);
  p.seed = Get<uint64_t>(t, "seed", "training", source);
  // Added within version 1: optional, 0 when absent.
  p.skip_cycles = t.contains("skip_cycles") ? Get<int>(t, "skip_cycles", "training", source) : 0;
  if (p.skip_cycles < 0) {
    throw InputError(source + ": training.skip_cycles = " + std::to_string(p.skip_cycles) + ", expected >= 0");
  }
  p.epochs = Get<int>(t, "epochs", "training", source);
  p.status = Get<std::string>(t, "status", "training", source);
  p.train_mse = NumberOrNaN(t, "train_mse");
  p.test_mse = NumberOrNaN(t, "test_mse");
  p.train_samples = Get<int>(t, "train_samples", "training", source);
  p.test_samples = Get<int>(t, "test_samples", "training", source);
  p.seconds = NumberOrNaN(t, "seconds");

  // Resampling of the tracked contours (added within version 1: absent = none).
  if (j.contains("resampling")) {
    const json& r = Member(j, "resampling", "", source);
    ContourResampling& m = model.resampling;
    try {
      m.mode = ParseResampleMode(Get<std::string>(r, "mode", "resampling", source));
    } catch (const InputError& e) {
      throw InputError(source + ": field 'resampling.mode': " + e.what());
    }
    m.points = Get<int>(r, "points", "resampling", source);
    m.input_nodes = Get<int>(r, "input_nodes", "resampling", source);
    m.contour_nodes = Get<int>(r, "contour_nodes", "resampling", source);
    const Eigen::VectorXd centre = HexVector(r, "centre", "resampling", 2, "x, y", source);
    m.centre_x = centre(0), m.centre_y = centre(1);
    m.Validate(source);
  }

  // Network: the shape must agree with the header before the weights are read.
  const json& n = Member(j, "network", "", source);
  MlpShape s;
  s.inputs = Get<int>(n, "inputs", "network", source);
  s.hidden = Get<int>(n, "hidden", "network", source);
  s.outputs = Get<int>(n, "outputs", "network", source);
  s.Validate(source + " network");
  if (s.inputs != kInputCount) {
    throw InputError(source + ": network.inputs = " + std::to_string(s.inputs) + ", expected " +
                     std::to_string(kInputCount));
  }
  if (s.outputs != 2 * model.node_count) {
    throw InputError(source + ": network.outputs = " + std::to_string(s.outputs) + ", expected " +
                     std::to_string(2 * model.node_count) + " (2 × node_count)");
  }
  const std::string hidden_activation = Get<std::string>(n, "hidden_activation", "network", source);
  const std::string output_activation = Get<std::string>(n, "output_activation", "network", source);
  if (hidden_activation != "tanh" || output_activation != "linear") {
    throw InputError(source + ": network activations = '" + hidden_activation + "', '" +
                     output_activation + "', expected 'tanh', 'linear'");
  }
  const std::string dims_i = "hidden " + std::to_string(s.hidden) + " × inputs " + std::to_string(s.inputs);
  const std::string dims_o = "outputs " + std::to_string(s.outputs) + " × hidden " + std::to_string(s.hidden);
  const Eigen::Index n_w1 = Eigen::Index{s.hidden} * s.inputs, n_w2 = Eigen::Index{s.outputs} * s.hidden;
  // Each array is checked against its expected length before anything that size is allocated.
  const Eigen::VectorXd w1 = HexVector(n, "w1", "network", n_w1, dims_i, source);
  const Eigen::VectorXd b1 = HexVector(n, "b1", "network", s.hidden, "hidden", source);
  const Eigen::VectorXd w2 = HexVector(n, "w2", "network", n_w2, dims_o, source);
  const Eigen::VectorXd b2 = HexVector(n, "b2", "network", s.outputs, "outputs", source);
  Eigen::VectorXd w(s.ParameterCount());
  w << w1, b1, w2, b2;
  if (!w.allFinite()) throw InputError(source + ": network weights contain a non-finite value");
  model.network = Mlp(s);
  model.network.set_parameters(w);

  const json& z = Member(j, "normalization", "", source);
  model.input_normalization =
      NormalizationFromJson(Member(z, "inputs", "normalization", source), "normalization.inputs",
                            s.inputs, source);
  model.output_normalization =
      NormalizationFromJson(Member(z, "outputs", "normalization", source), "normalization.outputs",
                            s.outputs, source);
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
      if (!j.is_object() || j.value("format", std::string()) != kModelFormatName) continue;
    } catch (const std::exception&) {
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
