// Reading and writing the fields named by a VisitFields() function from and to YAML.
#pragma once

#include <charconv>
#include <cmath>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <type_traits>

#include <Eigen/Core>
#include <yaml-cpp/yaml.h>

#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/input_error.hpp"

#include "field_check.hpp"

namespace marsupial::detail {

/// A struct with a VisitFields() overload.
template <class T>
concept FieldStruct = std::is_class_v<T> && requires(T& t) {
  VisitFields(t, [](const char*, auto&) {});
};

template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};

template <class T>
struct IsEigenVector : std::false_type {};
template <int N>
struct IsEigenVector<Eigen::Matrix<double, N, 1>> : std::true_type {};

/// 1-based line of a node (0 when yaml-cpp does not know it).
inline int LineOf(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

/// The text of a node for messages: the scalar, or a compact rendering of a collection, cut
/// after about 80 characters (aliases can make a small document's rendering exponentially long).
inline std::string TextOf(const YAML::Node& node) {
  constexpr std::size_t kLimit = 80;
  if (node.IsScalar()) return node.Scalar();
  if (node.IsNull()) return "null";
  const bool is_map = node.IsMap();
  std::string text = is_map ? "{" : "[";
  const char* separator = "";
  for (const auto& item : node) {
    if (text.size() > kLimit) return text + ", ...";
    text += separator;
    text += is_map ? TextOf(item.first) + ": " + TextOf(item.second) : TextOf(item);
    separator = ", ";
  }
  return text + (is_map ? "}" : "]");
}

/// Reads fields from YAML maps, remembering the line of every key it reads, and rejecting keys
/// that no field names. Errors are InputError with the source and line filled in.
class YamlReader {
 public:
  explicit YamlReader(std::string source) : source_(std::move(source)) {}

  /// Reads the fields of `object` from the map `node` at field path `prefix` ("" for the top).
  /// Keys in `extra_keys` are accepted and left alone.
  template <FieldStruct T>
  void ReadStruct(const YAML::Node& node,
                  const std::string& prefix,
                  T& object,
                  const std::set<std::string>& extra_keys = {}) {
    if (node.IsNull()) return;
    if (!node.IsMap()) Fail(node, prefix.empty() ? "(document)" : prefix, "must be a map");
    std::set<std::string> known = extra_keys;
    VisitFields(object, [&](const char* name, auto& field) {
      known.insert(name);
      const std::string path = Join(prefix, name);
      const YAML::Node child = node[name];
      if (!child.IsDefined()) return;
      lines_[path] = LineOf(child);
      ReadValue(child, path, field);
    });
    std::set<std::string> seen;
    for (const auto& entry : node) {
      const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : TextOf(entry.first);
      if (!seen.insert(key).second) {
        throw InputError(source_, LineOf(entry.first), Join(prefix, key), "", "is given twice");
      }
      if (!known.contains(key)) {
        throw InputError(source_, LineOf(entry.first), Join(prefix, key), "", UnknownRule(known));
      }
    }
  }

  /// Line of field `path` or of its nearest enclosing block that was read; 0 when none was.
  int LineOfField(std::string path) const {
    while (true) {
      const auto found = lines_.find(path);
      if (found != lines_.end()) return found->second;
      const auto dot = path.rfind('.');
      if (dot == std::string::npos) return 0;
      path.resize(dot);
    }
  }

  /// Records the line of a field read outside ReadStruct.
  void RecordLine(const std::string& path, int line) { lines_[path] = line; }

  [[noreturn]] void Fail(const YAML::Node& node,
                         const std::string& path,
                         const std::string& rule) const {
    throw InputError(source_, LineOf(node), path, TextOf(node), rule);
  }

  const std::string& source() const { return source_; }

  static std::string Join(const std::string& prefix, const std::string& name) {
    return prefix.empty() ? name : prefix + "." + name;
  }

  /// A finite number from a scalar node.
  double ReadNumber(const YAML::Node& node, const std::string& path) const {
    if (!node.IsScalar()) Fail(node, path, "must be a number");
    const std::string& text = node.Scalar();
    double value = 0.0;
    const char* begin = text.data();
    const char* end = text.data() + text.size();
    if (begin != end && *begin == '+') ++begin;
    const auto result = std::from_chars(begin, end, value);
    if (result.ec == std::errc::result_out_of_range ||
        (result.ec == std::errc() && result.ptr == end && !std::isfinite(value))) {
      Fail(node, path, "must be a finite number");
    }
    if (result.ec != std::errc() || result.ptr != end) {
      if (text == ".inf" || text == "-.inf" || text == ".nan" || text == ".NaN" || text == ".Inf") {
        Fail(node, path, "must be a finite number");
      }
      Fail(node, path, "must be a number");
    }
    return value;
  }

 private:
  template <class T>
  void ReadValue(const YAML::Node& node, const std::string& path, T& out) {
    if constexpr (IsOptional<T>::value) {
      if (node.IsNull()) {
        out.reset();
      } else {
        typename T::value_type value{};
        if (out) value = *out;
        ReadValue(node, path, value);
        out = value;
      }
    } else if constexpr (FieldStruct<T>) {
      ReadStruct(node, path, out);
    } else if constexpr (std::is_same_v<T, bool>) {
      if (!node.IsScalar() || (node.Scalar() != "true" && node.Scalar() != "false")) {
        Fail(node, path, "must be true or false");
      }
      out = node.Scalar() == "true";
    } else if constexpr (std::is_same_v<T, double>) {
      out = ReadNumber(node, path);
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) {
      const char* rule = std::is_same_v<T, int> ? "must be an integer" : "must be an integer >= 0";
      if (!node.IsScalar()) Fail(node, path, rule);
      const std::string& text = node.Scalar();
      const char* begin = text.data();
      const char* end = text.data() + text.size();
      if (begin != end && *begin == '+') ++begin;
      const auto result = std::from_chars(begin, end, out);
      if (result.ec != std::errc() || result.ptr != end) Fail(node, path, rule);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (node.IsNull()) {
        out.clear();
      } else if (node.IsScalar()) {
        out = node.Scalar();
      } else {
        Fail(node, path, "must be text");
      }
    } else if constexpr (NamedEnum<T>) {
      if (!node.IsScalar()) Fail(node, path, EnumRule<T>());
      const std::optional<T> value = EnumFromName<T>(node.Scalar());
      if (!value) Fail(node, path, EnumRule<T>());
      out = *value;
    } else if constexpr (IsEigenVector<T>::value) {
      const std::string rule =
          "must be a sequence of " + std::to_string(T::RowsAtCompileTime) + " numbers";
      if (!node.IsSequence() || node.size() != static_cast<std::size_t>(T::RowsAtCompileTime)) {
        Fail(node, path, rule);
      }
      for (int i = 0; i < T::RowsAtCompileTime; ++i) {
        out[i] = ReadNumber(node[i], path + "[" + std::to_string(i) + "]");
      }
    } else {
      static_assert(sizeof(T) == 0, "no YAML reader for this field type");
    }
  }

  static std::string UnknownRule(const std::set<std::string>& known) {
    std::string rule = "unknown key (expected one of";
    const char* separator = " ";
    for (const std::string& key : known) {
      rule += separator + key;
      separator = ", ";
    }
    return rule + ")";
  }

  std::string source_;
  std::map<std::string, int> lines_;
};

/// Writes fields to a YAML emitter as a block map, vectors as flow sequences.
class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  template <FieldStruct T>
  void WriteStruct(const T& object) {
    T copy = object;
    out_ << YAML::BeginMap;
    VisitFields(copy, [&](const char* name, auto& field) {
      out_ << YAML::Key << name << YAML::Value;
      WriteValue(field);
    });
    out_ << YAML::EndMap;
  }

  template <class T>
  void WriteValue(const T& value) {
    if constexpr (IsOptional<T>::value) {
      if (value) {
        WriteValue(*value);
      } else {
        out_ << YAML::Null;
      }
    } else if constexpr (FieldStruct<T>) {
      WriteStruct(value);
    } else if constexpr (std::is_same_v<T, bool>) {
      out_ << (value ? "true" : "false");
    } else if constexpr (std::is_same_v<T, double>) {
      out_ << FormatNumber(value);
    } else if constexpr (std::is_same_v<T, int> || std::is_same_v<T, std::uint64_t>) {
      out_ << std::to_string(value);
    } else if constexpr (std::is_same_v<T, std::string>) {
      if (value.empty()) {
        out_ << YAML::DoubleQuoted << value;
      } else {
        out_ << value;
      }
    } else if constexpr (NamedEnum<T>) {
      out_ << std::string(EnumName(value));
    } else if constexpr (IsEigenVector<T>::value) {
      out_ << YAML::Flow << YAML::BeginSeq;
      for (int i = 0; i < T::RowsAtCompileTime; ++i) out_ << FormatNumber(value[i]);
      out_ << YAML::EndSeq;
    } else {
      static_assert(sizeof(T) == 0, "no YAML writer for this field type");
    }
  }

 private:
  YAML::Emitter& out_;
};

}  // namespace marsupial::detail
