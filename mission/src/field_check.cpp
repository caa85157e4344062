// Field checks: number formatting and the common numeric rules.
#include "field_check.hpp"

#include <charconv>
#include <cmath>

namespace marsupial::detail {

std::string FormatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  return std::string(buffer, result.ptr);
}

std::string FormatVector(const Eigen::VectorXd& value) {
  std::string text = "[";
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    if (i > 0) text += ", ";
    text += FormatNumber(value[i]);
  }
  return text + "]";
}

void RequireFinite(const char* field, double value) {
  if (!std::isfinite(value)) throw InputError(field, FormatNumber(value), "must be finite");
}

void RequirePositive(const char* field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError(field, FormatNumber(value), "must be > 0");
  }
}

void RequireNonNegative(const char* field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw InputError(field, FormatNumber(value), "must be >= 0");
  }
}

void RequireAtLeast(const char* field, double value, double bound) {
  if (!(std::isfinite(value) && value >= bound)) {
    throw InputError(field, FormatNumber(value), "must be >= " + FormatNumber(bound));
  }
}

void RequireInRange(const char* field, double value, double low, double high) {
  if (!(std::isfinite(value) && value > low && value <= high)) {
    throw InputError(field,
                     FormatNumber(value),
                     "must be > " + FormatNumber(low) + " and <= " + FormatNumber(high));
  }
}

void RequireAtLeast(const char* field, int value, int bound) {
  if (value < bound) {
    throw InputError(field, std::to_string(value), "must be >= " + std::to_string(bound));
  }
}

void RequireFinite(const char* field, const Eigen::VectorXd& value) {
  if (!value.allFinite()) throw InputError(field, FormatVector(value), "must be finite");
}

}  // namespace marsupial::detail
