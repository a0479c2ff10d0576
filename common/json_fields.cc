#include "common/json_fields.h"

#include <cmath>

#include <fmt/format.h>

namespace softbench {
using nlohmann::json;

JsonFields::JsonFields(const json& object, std::string source, std::string path)
    : object_(object), source_(std::move(source)), path_(std::move(path)) {
  if (!object_.is_object()) Fail(source_, path_.empty() ? "the document" : path_, object_, "a JSON object");
}

bool JsonFields::Has(const std::string& key) const {
  known_.insert(key);
  return object_.contains(key);
}

const json* JsonFields::Find(const std::string& key) const {
  known_.insert(key);
  const auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

const json& JsonFields::At(const std::string& key) const {
  if (const json* v = Find(key)) return *v;
  throw InputError(fmt::format("{}: {} is missing", source_, Name(key)));
}

double JsonFields::Number(const std::string& key, double lo, double hi) const {
  return NumberIn(At(key), Name(key), lo, hi);
}

long long JsonFields::Integer(const std::string& key, long long lo, long long hi) const {
  return IntegerIn(At(key), Name(key), lo, hi);
}

double JsonFields::NumberIn(const json& v, const std::string& name, double lo, double hi) const {
  if (!v.is_number() || !(v.get<double>() >= lo && v.get<double>() <= hi)) {
    Fail(source_, name, v, fmt::format("a number in [{:g}, {:g}]", lo, hi));
  }
  return v.get<double>();
}

long long JsonFields::IntegerIn(const json& v, const std::string& name, long long lo, long long hi) const {
  const bool in_range = FitsIn<long long>(v) && v.get<long long>() >= lo && v.get<long long>() <= hi;
  if (!in_range) Fail(source_, name, v, fmt::format("an integer in [{}, {}]", lo, hi));
  return v.get<long long>();
}

double JsonFields::NumberOrNaN(const std::string& key) const {
  const json* v = Find(key);
  if (!v || v->is_null()) return std::nan("");
  if (!v->is_number()) Fail(key, *v, "a number or null");
  return v->get<double>();
}

JsonFields JsonFields::Child(const std::string& key) const { return JsonFields(At(key), source_, Name(key)); }

JsonFields JsonFields::OptionalChild(const std::string& key) const {
  static const json kEmpty = json::object();
  const json* v = Find(key);
  return JsonFields(v ? *v : kEmpty, source_, Name(key));
}

const json& JsonFields::Array(const std::string& key) const {
  const json& v = At(key);
  if (!v.is_array()) Fail(key, v, "an array");
  return v;
}

void JsonFields::RejectUnknown() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (known_.count(it.key())) continue;
    throw InputError(fmt::format("{}: unknown field {}, expected one of {}", source_, Name(it.key()),
                                 fmt::join(known_, ", ")));
  }
}

void JsonFields::Fail(const std::string& key, const json& value, const std::string& expected) const {
  Fail(source_, key.empty() && path_.empty() ? "the document" : Name(key), value, expected);
}

void JsonFields::Fail(const std::string& source, const std::string& name, const json& value,
                      const std::string& expected) {
  throw InputError(fmt::format("{}: {} = {}, expected {}", source, name, JsonForMessage(value), expected));
}

std::string JsonFields::Name(const std::string& key) const {
  if (path_.empty()) return key;
  return key.empty() ? path_ : path_ + "." + key;
}

}  // namespace softbench
