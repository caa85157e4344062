// WriteFileAtomically: a temporary file of this process, flush, rename.
#include "marsupial/mission/atomic_file.hpp"

#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

#include <unistd.h>

namespace marsupial {

void WriteFileAtomically(const std::filesystem::path& path, std::string_view content) {
  // One temporary per process: processes writing the same file at once (campaign workers
  // building one built-in world) each rename a whole file into place.
  std::filesystem::path tmp = path;
  tmp += ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path.string() + ": cannot open for writing");
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) throw std::runtime_error(path.string() + ": write failed");
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw std::runtime_error(path.string() + ": cannot rename temporary file into place");
  }
}

}  // namespace marsupial
