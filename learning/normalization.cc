#include "learning/normalization.h"

#include <cmath>
#include <cstdio>

#include "common/csv.h"
#include "common/error.h"

namespace softbench::learning {

Eigen::MatrixXd Normalization::Normalize(const Eigen::MatrixXd& raw) const {
  return (raw.colwise() - lower).array().colwise() / span.array();
}

Eigen::MatrixXd Normalization::Denormalize(const Eigen::MatrixXd& normalized) const {
  return (normalized.array().colwise() * span.array()).matrix().colwise() + lower;
}

void Normalization::Validate(const std::string& source) const {
  std::vector<std::string> problems;
  const int n = size();
  if (lower.size() != n) {
    problems.push_back("lower has " + std::to_string(lower.size()) + " values, expected " +
                       std::to_string(n));
  }
  if (span.size() != n) {
    problems.push_back("span has " + std::to_string(span.size()) + " values, expected " +
                       std::to_string(n));
  }
  if (problems.empty()) {
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(lower[i])) {
        problems.push_back("lower of " + names[i] + " = " + FormatCsvNumber(lower[i]) +
                           ", expected a finite number");
      }
      if (!(std::isfinite(span[i]) && span[i] > 0)) {
        problems.push_back("span of " + names[i] + " = " + FormatCsvNumber(span[i]) +
                           ", expected a finite number > 0");
      }
    }
  }
  if (problems.empty()) return;
  std::string message = source + ":";
  for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : " ") + problems[i];
  throw InputError(message);
}

NormalizationFit FitNormalization(const Eigen::MatrixXd& data, const std::vector<std::string>& names,
                                  const std::string& what, ConstantVariablePolicy policy) {
  if (static_cast<Eigen::Index>(names.size()) != data.rows()) {
    throw InputError(what + ": expected " + std::to_string(names.size()) + " variables, got " +
                     std::to_string(data.rows()));
  }
  if (data.cols() == 0) throw InputError(what + ": no samples");
  NormalizationFit fit;
  Normalization& z = fit.normalization;
  z.names = names;
  z.lower.resize(data.rows());
  z.span.resize(data.rows());
  std::vector<std::string> constants;  // "x3 (= 171)", one per variable mapped to 0.5
  for (Eigen::Index v = 0; v < data.rows(); ++v) {
    // Every value must be finite: a NaN would silently poison the range and every gradient.
    for (Eigen::Index s = 0; s < data.cols(); ++s) {
      if (!std::isfinite(data(v, s))) {
        throw InputError(what + ": variable " + names[v] + " has a non-finite value (" +
                         FormatCsvNumber(data(v, s)) + ") in sample " + std::to_string(s));
      }
    }
    const double lo = data.row(v).minCoeff();
    const double hi = data.row(v).maxCoeff();
    // A constant variable cannot be min–max normalised; reject it or pin it to 0.5.
    if (hi - lo <= 1e-12 * std::max(1.0, std::max(std::abs(lo), std::abs(hi)))) {
      const std::string described = what + ": variable " + names[v] + " is constant (= " +
                                    FormatCsvNumber(lo) + " in all " + std::to_string(data.cols()) +
                                    " samples)";
      if (policy == ConstantVariablePolicy::kReject) {
        throw InputError(described +
                         "; normalising it to [0,1] would divide by zero (allow constant variables "
                         "to map it to 0.5)");
      }
      constants.push_back(names[v] + " (= " + FormatCsvNumber(lo) + ")");
      if (constants.size() == 1) fit.warnings.push_back(described + "; mapped to 0.5");
      z.lower[v] = lo - 0.5;
      z.span[v] = 1.0;
    } else {
      z.lower[v] = lo;
      z.span[v] = hi - lo;
    }
  }
  // One line for many: an outline whose part never moves makes dozens of constant outputs.
  if (constants.size() > 1) {
    constexpr size_t kNamed = 8;
    std::string list;
    for (size_t i = 0; i < std::min(kNamed, constants.size()); ++i) list += (i ? ", " : "") + constants[i];
    if (constants.size() > kNamed) list += ", and " + std::to_string(constants.size() - kNamed) + " more";
    fit.warnings = {what + ": " + std::to_string(constants.size()) + " of " + std::to_string(data.rows()) +
                    " variables are constant in all " + std::to_string(data.cols()) + " samples; mapped to 0.5: " +
                    list};
  }
  return fit;
}

}  // namespace softbench::learning
