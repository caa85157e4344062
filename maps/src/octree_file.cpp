// Checked reading of OctoMap files: the header and the whole bit stream are walked here first,
// because OctoMap's own readers check neither the tree depth nor the end of the data.
#include "octree_file.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>
#include <system_error>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::maps::detail {
namespace {

constexpr int kMaxDepth = 16;
const std::string kBinaryHeader = "# Octomap OcTree binary file";
const std::string kFullHeader = "# Octomap OcTree file";

enum class Format { kBinary, kFull };

struct Header {
  Format format = Format::kBinary;
  std::string id;
  unsigned long long size = 0;  // nodes, as written by OctoMap
  double resolution = 0.0;
  std::size_t data_begin = 0;
};

struct Walk {
  std::size_t pos = 0;
  unsigned long long nodes = 0;
  unsigned long long occupied_leaves = 0;
};

[[noreturn]] void Fail(const std::string& source,
                       const std::string& field,
                       const std::string& value,
                       const std::string& rule) {
  throw InputError(source, 0, field, value, rule);
}

bool IsSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }

// Tokens of the text header, as OctoMap's `s >> token` reads them.
class HeaderReader {
 public:
  explicit HeaderReader(const std::string& bytes) : bytes_(bytes) {}
  bool AtEnd() {
    while (pos_ < bytes_.size() && IsSpace(bytes_[pos_])) ++pos_;
    return pos_ >= bytes_.size();
  }
  std::string Token() {
    AtEnd();
    const std::size_t begin = pos_;
    while (pos_ < bytes_.size() && !IsSpace(bytes_[pos_]) && pos_ - begin < 256) ++pos_;
    return bytes_.substr(begin, pos_ - begin);
  }
  void SkipLine() {
    while (pos_ < bytes_.size() && bytes_[pos_] != '\n') ++pos_;
    if (pos_ < bytes_.size()) ++pos_;
  }
  std::size_t pos() const { return pos_; }

 private:
  const std::string& bytes_;
  std::size_t pos_ = 0;
};

std::string Printable(const std::string& text) {
  std::string out;
  for (const char c : text.substr(0, 40)) {
    out +=
        (static_cast<unsigned char>(c) >= 0x20 && static_cast<unsigned char>(c) < 0x7f) ? c : '?';
  }
  return out;
}

Header ReadHeader(const std::string& bytes, const std::string& source) {
  Header header;
  const std::size_t eol = bytes.find('\n');
  const std::string first = bytes.substr(0, std::min(eol, bytes.size()));
  if (first.compare(0, kBinaryHeader.size(), kBinaryHeader) == 0) {
    header.format = Format::kBinary;
  } else if (first.compare(0, kFullHeader.size(), kFullHeader) == 0) {
    header.format = Format::kFull;
  } else {
    Fail(source,
         "header",
         Printable(first),
         "is not an OctoMap octree (first line must be \"" + kBinaryHeader + "\" or \"" +
             kFullHeader + "\")");
  }
  HeaderReader reader(bytes);
  reader.SkipLine();
  bool has_size = false;
  bool has_res = false;
  bool has_data = false;
  while (!has_data && !reader.AtEnd()) {
    const std::string token = reader.Token();
    if (token == "data") {
      reader.SkipLine();
      has_data = true;
    } else if (token.rfind('#', 0) == 0) {
      reader.SkipLine();
    } else if (token == "id") {
      header.id = reader.Token();
    } else if (token == "size") {
      const std::string text = reader.Token();
      char* end = nullptr;
      errno = 0;
      header.size = std::strtoull(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || errno == ERANGE || text[0] == '-') {
        Fail(source, "header.size", Printable(text), "must be a node count");
      }
      has_size = true;
    } else if (token == "res") {
      const std::string text = reader.Token();
      char* end = nullptr;
      header.resolution = std::strtod(text.c_str(), &end);
      if (text.empty() || *end != '\0' || !std::isfinite(header.resolution) ||
          header.resolution <= 0.0 || header.resolution > 1000.0) {
        Fail(source, "header.res", Printable(text), "must be a resolution in (0, 1000] m");
      }
      has_res = true;
    } else {
      Fail(source, "header", Printable(token), "unknown keyword (expected id, size, res or data)");
    }
  }
  if (!has_data) Fail(source, "header", "", "ends without a \"data\" line (truncated?)");
  if (header.id.empty()) Fail(source, "header.id", "", "missing");
  if (header.format == Format::kFull && header.id != "OcTree") {
    Fail(source, "header.id", Printable(header.id), "only OcTree .ot files can be read");
  }
  if (!has_size) Fail(source, "header.size", "", "missing");
  if (!has_res) Fail(source, "header.res", "", "missing");
  header.data_begin = reader.pos();
  return header;
}

// .bt: per node two bytes of 2-bit child codes (01 free leaf, 10 occupied leaf, 11 inner), then
// the inner children in order. Mirrors OccupancyOcTreeBase::readBinaryNode.
void WalkBinaryNode(const std::string& bytes, int depth, Walk& walk, const std::string& source) {
  if (walk.pos + 2 > bytes.size()) {
    Fail(source,
         "data",
         "byte " + std::to_string(walk.pos),
         "truncated: the tree's bit stream ends early");
  }
  const auto lo = static_cast<unsigned char>(bytes[walk.pos]);
  const auto hi = static_cast<unsigned char>(bytes[walk.pos + 1]);
  walk.pos += 2;
  const unsigned codes = lo | (static_cast<unsigned>(hi) << 8U);
  unsigned inner = 0;
  for (unsigned i = 0; i < 8; ++i) {
    const unsigned code = (codes >> (2 * i)) & 3U;
    if (code == 0) continue;
    ++walk.nodes;
    if (code == 2) ++walk.occupied_leaves;
    if (code == 3) {
      if (depth + 1 >= kMaxDepth) {
        Fail(source,
             "data",
             "byte " + std::to_string(walk.pos - 2),
             "corrupt: inner node below the finest level (depth > 16)");
      }
      inner |= 1U << i;
    }
  }
  for (unsigned i = 0; i < 8; ++i) {
    if (inner & (1U << i)) WalkBinaryNode(bytes, depth + 1, walk, source);
  }
}

// .ot (OcTree): per node a float log-odds value and a byte of child-exists bits, then the
// children in order. Mirrors OcTreeBaseImpl::readNodesRecurs.
void WalkFullNode(const std::string& bytes, int depth, Walk& walk, const std::string& source) {
  if (walk.pos + 5 > bytes.size()) {
    Fail(source,
         "data",
         "byte " + std::to_string(walk.pos),
         "truncated: the tree's data ends early");
  }
  float value = 0.0f;
  std::memcpy(&value, bytes.data() + walk.pos, sizeof(float));
  const auto children = static_cast<unsigned char>(bytes[walk.pos + 4]);
  if (!std::isfinite(value)) {
    Fail(source, "data", "byte " + std::to_string(walk.pos), "corrupt: log-odds not finite");
  }
  walk.pos += 5;
  ++walk.nodes;
  if (children == 0) {
    if (value >= 0.0f) ++walk.occupied_leaves;
    return;
  }
  if (depth >= kMaxDepth) {
    Fail(source,
         "data",
         "byte " + std::to_string(walk.pos - 5),
         "corrupt: node below the finest level (depth > 16)");
  }
  for (unsigned i = 0; i < 8; ++i) {
    if (children & (1U << i)) WalkFullNode(bytes, depth + 1, walk, source);
  }
}

}  // namespace

std::unique_ptr<octomap::OcTree> ReadOctreeBytes(const std::string& bytes,
                                                 const std::string& source) {
  const Header header = ReadHeader(bytes, source);
  if (header.size == 0) Fail(source, "header.size", "0", "empty map: the tree has no nodes");

  Walk walk;
  walk.pos = header.data_begin;
  if (header.format == Format::kBinary) {
    walk.nodes = 1;  // the root
    WalkBinaryNode(bytes, 0, walk, source);
  } else {
    WalkFullNode(bytes, 0, walk, source);
  }
  if (walk.nodes != header.size) {
    Fail(source,
         "header.size",
         std::to_string(header.size),
         "does not match the " + std::to_string(walk.nodes) + " nodes in the data (corrupt)");
  }
  if (walk.pos != bytes.size()) {
    Fail(source,
         "data",
         std::to_string(bytes.size() - walk.pos) + " bytes",
         "trailing bytes after the tree (corrupt)");
  }
  if (walk.occupied_leaves == 0) {
    Fail(source, "data", "0 occupied voxels", "empty map: at least one occupied voxel is needed");
  }

  // The bytes are known good: let OctoMap build the tree from its data section.
  std::istringstream stream(bytes);
  stream.seekg(static_cast<std::streamoff>(header.data_begin));
  auto tree = std::make_unique<octomap::OcTree>(header.resolution);
  if (header.format == Format::kBinary) {
    tree->readBinaryData(stream);
  } else {
    tree->readData(stream);
  }
  if (!stream || tree->size() != header.size) {
    Fail(source, "data", "", "OctoMap could not read the tree");
  }
  return tree;
}

std::unique_ptr<octomap::OcTree> ReadOctreeFile(const std::filesystem::path& path) {
  const std::string source = path.string();
  std::error_code error;
  const auto status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) Fail(source, "file", "", "does not exist");
  if (!std::filesystem::is_regular_file(status)) Fail(source, "file", "", "is not a regular file");
  std::ifstream in(path, std::ios::binary);
  if (!in) Fail(source, "file", "", "cannot be opened for reading");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) Fail(source, "file", "", "cannot be read");
  if (bytes.empty()) Fail(source, "file", "0 bytes", "is empty, not an OctoMap octree");
  return ReadOctreeBytes(bytes, source);
}

}  // namespace marsupial::maps::detail
