// Field checks shared by the Validate() functions: each throws InputError(field, value, rule).
#pragma once

#include <string>

#include <Eigen/Core>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::detail {

/// Shortest text that reads back as exactly `value` ("0.1", "-1", "nan", "inf").
std::string FormatNumber(double value);
/// "[x, y, z]" with FormatNumber for each coordinate.
std::string FormatVector(const Eigen::VectorXd& value);

void RequireFinite(const char* field, double value);
void RequirePositive(const char* field, double value);               ///< finite and > 0
void RequireNonNegative(const char* field, double value);            ///< finite and >= 0
void RequireAtLeast(const char* field, double value, double bound);  ///< finite and >= bound
void RequireInRange(const char* field, double value, double low, double high);  ///< (low, high]
void RequireAtLeast(const char* field, int value, int bound);
void RequireFinite(const char* field, const Eigen::VectorXd& value);

/// Runs `part.Validate()`, naming errors inside block `prefix`.
template <class Part>
void ValidatePart(const char* prefix, const Part& part) {
  try {
    part.Validate();
  } catch (const InputError& error) {
    throw error.WithFieldPrefix(prefix);
  }
}

}  // namespace marsupial::detail
