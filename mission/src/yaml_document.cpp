// Whole-file reads and YAML parsing with InputError messages.
#include "yaml_document.hpp"

#include <fstream>
#include <sstream>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::detail {

std::string ReadTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) {
    throw InputError(path.string(), 0, "", "", "is a folder, not a file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "", "", "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string(), 0, "", "", "cannot read the file");
  return text.str();
}

YAML::Node ParseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& error) {
    const int line = error.mark.line >= 0 ? error.mark.line + 1 : 0;
    throw InputError(source, line, "", "", "invalid YAML: " + error.msg);
  }
}

std::filesystem::path ResolvePath(const std::filesystem::path& base_dir,
                                  const std::filesystem::path& path) {
  if (path.is_absolute()) return path.lexically_normal();
  return std::filesystem::absolute(base_dir / path).lexically_normal();
}

}  // namespace marsupial::detail
