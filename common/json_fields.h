#pragma once
// The one strict reader of JSON fields, used by every softbench file format (scene, sweep, dataset.json,
// model, regress suite and baseline). Every error is an InputError in one wording:
//   SOURCE: NAME = VALUE, expected WHAT          (wrong type or value)
//   SOURCE: NAME is missing                      (a required field)
//   SOURCE: unknown field NAME, expected one of A, B, ...
// where NAME is the dotted path of the field ("object.size_m[1]"). Integers are read exactly: a
// fraction, or a value outside the target type, is an error, never a cast. A JSON null in a number field
// read with NumberOrNaN is NaN: the counterpart of NumberOrNull (common/json_number.h), the one rule for
// figures that were not measured.
#include <array>
#include <cstdint>
#include <limits>
#include <set>
#include <string>
#include <type_traits>
#include <vector>

#include <nlohmann/json.hpp>

#include "common/error.h"
#include "common/json_input.h"

namespace softbench {

class JsonFields {
 public:
  // `object` must be a JSON object (else "SOURCE: PATH = VALUE, expected a JSON object"); it must
  // outlive the reader. `path` is the object's own dotted name ("" for the document).
  JsonFields(const nlohmann::json& object, std::string source, std::string path = {});

  // Every accessor marks its key as known, for RejectUnknown.
  bool Has(const std::string& key) const;
  const nlohmann::json& At(const std::string& key) const;      // required
  const nlohmann::json* Find(const std::string& key) const;    // nullptr when absent

  template <typename T>
  T Get(const std::string& key) const {
    return As<T>(At(key), Name(key));
  }
  template <typename T>
  T Get(const std::string& key, T fallback) const {
    const nlohmann::json* v = Find(key);
    return v ? As<T>(*v, Name(key)) : fallback;
  }
  // Overwrites `out` when the field is present: for structs whose members hold the defaults.
  template <typename T>
  void Read(const std::string& key, T& out) const {
    if (const nlohmann::json* v = Find(key)) out = As<T>(*v, Name(key));
  }

  double Number(const std::string& key, double lo, double hi) const;            // required, in [lo, hi]
  long long Integer(const std::string& key, long long lo, long long hi) const;  // required, in [lo, hi]
  double NumberOrNaN(const std::string& key) const;  // a number, or NaN for null or an absent field
  // The same checks of a value named `name` (an array element, "seeds[2]").
  double NumberIn(const nlohmann::json& value, const std::string& name, double lo, double hi) const;
  long long IntegerIn(const nlohmann::json& value, const std::string& name, long long lo, long long hi) const;

  // The object member `key`: required, or (OptionalChild) an empty object when absent.
  JsonFields Child(const std::string& key) const;
  JsonFields OptionalChild(const std::string& key) const;
  // The array member `key`, each element's name being "key[i]".
  const nlohmann::json& Array(const std::string& key) const;

  // Refuses any member no accessor asked about.
  void RejectUnknown() const;

  [[noreturn]] void Fail(const std::string& key, const nlohmann::json& value, const std::string& expected) const;
  [[noreturn]] static void Fail(const std::string& source, const std::string& name, const nlohmann::json& value,
                                const std::string& expected);
  std::string Name(const std::string& key) const;  // the dotted path of `key`
  const std::string& source() const { return source_; }

  // `value` as a T, named `name` in errors: bool, integral and floating types, std::string, and
  // std::array / std::vector of those.
  template <typename T>
  T As(const nlohmann::json& value, const std::string& name) const;

 private:
  template <typename T>
  struct IsArray : std::false_type {};
  template <typename E, size_t N>
  struct IsArray<std::array<E, N>> : std::true_type {};
  template <typename T>
  struct IsVector : std::false_type {};
  template <typename E>
  struct IsVector<std::vector<E>> : std::true_type {};

  template <typename T>
  T Integral(const nlohmann::json& v, const std::string& name) const;

  const nlohmann::json& object_;
  std::string source_, path_;
  mutable std::set<std::string> known_;
};

// "an integer in [LO, HI]" with the limits of T.
template <typename T>
std::string IntegerRangeText() {
  return "an integer in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
         std::to_string(std::numeric_limits<T>::max()) + "]";
}

// An integer JSON value that an integral T holds exactly.
template <typename T>
bool FitsIn(const nlohmann::json& v) {
  if (!v.is_number_integer()) return false;
  return v.is_number_unsigned()
             ? v.get<uint64_t>() <= uint64_t(std::numeric_limits<T>::max())
             : v.get<int64_t>() >= int64_t(std::numeric_limits<T>::min()) &&
                   (std::is_unsigned_v<T> || v.get<int64_t>() <= int64_t(std::numeric_limits<T>::max()));
}

template <typename T>
T JsonFields::Integral(const nlohmann::json& v, const std::string& name) const {
  if (!v.is_number_integer()) Fail(source_, name, v, "an integer");
  if (!FitsIn<T>(v)) Fail(source_, name, v, IntegerRangeText<T>());
  return v.get<T>();
}

template <typename T>
T JsonFields::As(const nlohmann::json& v, const std::string& name) const {
  if constexpr (std::is_same_v<T, bool>) {
    if (!v.is_boolean()) Fail(source_, name, v, "true or false");
    return v.get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    return Integral<T>(v, name);
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!v.is_number()) Fail(source_, name, v, "a number");
    return v.get<T>();
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!v.is_string()) Fail(source_, name, v, "a string");
    return v.get<std::string>();
  } else if constexpr (IsArray<T>::value) {
    T out{};
    if (!v.is_array() || v.size() != out.size()) {
      Fail(source_, name, v, "an array of " + std::to_string(out.size()) + " values");
    }
    for (size_t i = 0; i < out.size(); ++i) {
      out[i] = As<typename T::value_type>(v[i], name + "[" + std::to_string(i) + "]");
    }
    return out;
  } else {
    static_assert(IsVector<T>::value, "JsonFields reads bool, numbers, strings, std::array and std::vector");
    if (!v.is_array()) Fail(source_, name, v, "an array");
    T out;
    for (size_t i = 0; i < v.size(); ++i) {
      out.push_back(As<typename T::value_type>(v[i], name + "[" + std::to_string(i) + "]"));
    }
    return out;
  }
}

}  // namespace softbench
