// Whole-file reads and YAML parsing with InputError messages.
#include "yaml_document.hpp"

#include <cstdint>
#include <fstream>
#include <sstream>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::detail {
namespace {

// Far above any mission or scenario (the 245-waypoint theatre mission is under 1 MiB).
constexpr std::uintmax_t kMaxTextFileBytes = std::uintmax_t{256} << 20U;

}  // namespace

std::string ReadTextFile(const std::filesystem::path& path) {
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) {
    throw InputError(path.string(), 0, "", "", "is a folder, not a file");
  }
  // A device or pipe (/dev/zero, a FIFO) would be read without end.
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
    throw InputError(path.string(), 0, "", "", "is not a regular file");
  }
  if (std::filesystem::exists(status) && std::filesystem::file_size(path, ec) > kMaxTextFileBytes) {
    throw InputError(path.string(),
                     0,
                     "file",
                     std::to_string(std::filesystem::file_size(path, ec)) + " bytes",
                     "larger than " + std::to_string(kMaxTextFileBytes >> 20U) + " MiB");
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
