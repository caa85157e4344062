// InputError: formatting of the one-line message.
#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

std::string Format(const std::string& source,
                   int line,
                   const std::string& field,
                   const std::string& value,
                   const std::string& rule) {
  std::string out = source;
  if (line > 0) {
    out += ':';
    out += std::to_string(line);
  }
  if (!out.empty()) out += ": ";
  if (!field.empty()) {
    out += field;
    if (!value.empty()) {
      out += " = ";
      out += value;
    }
    out += ": ";
  }
  out += rule;
  return out;
}

}  // namespace

InputError::InputError(
    std::string source, int line, std::string field, std::string value, std::string rule)
    : std::runtime_error(Format(source, line, field, value, rule)),
      source_(std::move(source)),
      line_(line),
      field_(std::move(field)),
      value_(std::move(value)),
      rule_(std::move(rule)) {}

InputError::InputError(std::string field, std::string value, std::string rule)
    : InputError("", 0, std::move(field), std::move(value), std::move(rule)) {}

InputError InputError::WithSource(const std::string& source, int line) const {
  return InputError(source, line_ > 0 ? line_ : line, field_, value_, rule_);
}

InputError InputError::WithFieldPrefix(const std::string& prefix) const {
  if (prefix.empty()) return *this;
  return InputError(source_, line_, field_.empty() ? prefix : prefix + "." + field_, value_, rule_);
}

}  // namespace marsupial
