// JsonFile: typed reads of a run folder's JSON files.
#include "json_fields.hpp"

#include <cmath>
#include <fstream>
#include <limits>

namespace marsupial::eval::internal {

nlohmann::ordered_json BuildJson(const BuildInfo& build) {
  return {
      {"version", build.version}, {"build_type", build.build_type}, {"revision", build.revision}};
}

JsonFile::JsonFile(const std::filesystem::path& path, const std::string& schema) : path_(path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string(), 0, "file", path.filename().string(), "must be a regular file");
  }
  std::ifstream in(path);
  if (!in) throw InputError(path.string(), 0, "file", path.string(), "cannot be read");
  try {
    in >> json_;
  } catch (const nlohmann::json::exception&) {
    throw InputError(path.string(), 0, "file", path.filename().string(), "is not JSON");
  }
  if (!json_.is_object()) {
    throw InputError(path.string(), 0, "file", path.filename().string(), "must be a JSON object");
  }
  const std::string found = Text("schema");
  if (found != schema) throw InputError(path.string(), 0, "schema", found, "must be " + schema);
}

const nlohmann::json& JsonFile::At(const char* key) const {
  if (!json_.contains(key)) throw InputError(path_.string(), 0, key, "", "is missing");
  return json_[key];
}

bool JsonFile::Has(const char* key) const { return json_.contains(key); }

double JsonFile::Number(const char* key) const {
  const nlohmann::json& value = At(key);
  if (value.is_null()) return std::numeric_limits<double>::quiet_NaN();  // NaN and inf are null
  if (!value.is_number())
    throw InputError(path_.string(), 0, key, value.dump(), "must be a number");
  return value.get<double>();
}

long long JsonFile::Count(const char* key, long long high) const {
  const double value = Number(key);
  if (!(value >= 0.0 && value <= static_cast<double>(high) && value == std::floor(value))) {
    throw InputError(path_.string(),
                     0,
                     key,
                     At(key).dump(),
                     "must be a whole number from 0 to " + std::to_string(high));
  }
  return static_cast<long long>(value);
}

std::string JsonFile::Text(const char* key) const {
  const nlohmann::json& value = At(key);
  if (!value.is_string())
    throw InputError(path_.string(), 0, key, value.dump(), "must be a string");
  return value.get<std::string>();
}

BuildInfo JsonFile::Build() const {
  BuildInfo build{.version = "unknown", .build_type = "unknown", .revision = "unknown"};
  if (!json_.contains("build") || !json_["build"].is_object()) return build;
  const nlohmann::json& b = json_["build"];
  const auto text = [&](const char* key, std::string& out) {
    if (b.contains(key) && b[key].is_string()) out = b[key].get<std::string>();
  };
  text("version", build.version);
  text("build_type", build.build_type);
  text("revision", build.revision);
  return build;
}

}  // namespace marsupial::eval::internal
