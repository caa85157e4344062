// InputError: bad input from a user or a file, naming the source, field, value and rule.
#pragma once

#include <stdexcept>
#include <string>

namespace marsupial {

/// Bad input: `what()` reads `<source>[:<line>]: <field> = <value>: <rule>` (without
/// `<field> = <value>: ` when the field is empty, e.g. for a file that cannot be parsed).
class InputError : public std::runtime_error {
 public:
  /// `source` is a file path or a flag; `line` is 1-based, 0 when unknown.
  InputError(std::string source, int line, std::string field, std::string value, std::string rule);
  /// An error whose source is not known yet (filled in by WithSource at the boundary).
  InputError(std::string field, std::string value, std::string rule);

  const std::string& source() const { return source_; }
  int line() const { return line_; }
  const std::string& field() const { return field_; }
  const std::string& value() const { return value_; }
  const std::string& rule() const { return rule_; }

  /// The same error attributed to `source` (and `line` when this one has none).
  InputError WithSource(const std::string& source, int line = 0) const;
  /// The same error with its field placed inside block `prefix` ("step" -> "sim.step").
  InputError WithFieldPrefix(const std::string& prefix) const;

 private:
  std::string source_;
  int line_ = 0;
  std::string field_;
  std::string value_;
  std::string rule_;
};

}  // namespace marsupial
