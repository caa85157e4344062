// Reading whole text files and parsing YAML documents, with errors as InputError.
#pragma once

#include <filesystem>
#include <string>

#include <yaml-cpp/yaml.h>

namespace marsupial::detail {

/// The whole content of `path`; throws InputError naming the path when it cannot be read.
std::string ReadTextFile(const std::filesystem::path& path);

/// Parses one YAML document; throws InputError with `source` and the line of a syntax error.
YAML::Node ParseYaml(const std::string& text, const std::string& source);

/// `path` made absolute against `base_dir` (when relative) and normalised.
std::filesystem::path ResolvePath(const std::filesystem::path& base_dir,
                                  const std::filesystem::path& path);

}  // namespace marsupial::detail
