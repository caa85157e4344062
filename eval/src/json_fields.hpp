// JsonFile: a run folder's JSON file read key by key, each error naming the file and the key.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "marsupial/eval/build_info.hpp"
#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::eval::internal {

/// {"version", "build_type", "revision"}.
nlohmann::ordered_json BuildJson(const BuildInfo& build);

class JsonFile {
 public:
  /// Reads `path`; throws InputError unless it is a JSON object whose "schema" is `schema`.
  JsonFile(const std::filesystem::path& path, const std::string& schema);

  double Number(const char* key) const;
  bool Has(const char* key) const;  ///< Whether the file has `key` (fields added later).
  /// A whole number in [0, high]; throws InputError naming the file and key otherwise.
  long long Count(const char* key, long long high) const;
  std::string Text(const char* key) const;
  /// The build block; "unknown" fields when the file has none.
  BuildInfo Build() const;
  template <NamedEnum E>
  E Enum(const char* key) const {
    const std::string name = Text(key);
    const std::optional<E> value = EnumFromName<E>(name);
    if (!value) throw InputError(path_.string(), 0, key, name, EnumRule<E>());
    return *value;
  }

 private:
  const nlohmann::json& At(const char* key) const;
  std::filesystem::path path_;
  nlohmann::json json_;
};

}  // namespace marsupial::eval::internal
