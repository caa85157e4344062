// Built-in worlds: scenes of boxes encoded directly as OctoMap binary trees (.bt).
#include "marsupial/maps/builtin_worlds.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <string>

#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"

#include "occupancy_map_impl.hpp"

namespace marsupial::maps {
namespace {

constexpr double kResolution = 0.05;

// An inclusive range of finest-voxel keys per axis.
struct KeyRange {
  std::array<int, 3> lo{};
  std::array<int, 3> hi{};
};

struct Scene {
  BuiltinWorld world;
  Box known;                // observed space: free where not occupied [m]
  std::vector<Box> solids;  // occupied [m]
};

KeyRange ToKeys(const Box& box) {
  KeyRange r;
  for (int a = 0; a < 3; ++a) {
    r.lo[a] = detail::CoordToKey(box.min[a] + 0.25 * kResolution, kResolution);
    r.hi[a] = detail::CoordToKey(box.max[a] - 0.25 * kResolution, kResolution);
  }
  return r;
}

Box Slab(double x0, double y0, double z0, double x1, double y1, double z1) {
  return {{x0, y0, z0}, {x1, y1, z1}};
}

Scene OpenField() {
  Scene s;
  s.world.name = "open_field";
  s.world.description = "open field, 20 x 20 m, with six pillars up to 5 m";
  s.world.workspace = Slab(-9.5, -9.5, 0.0, 9.5, 9.5, 6.0);
  s.world.ugv_start = {-7.0, -7.0, 0.0};
  s.world.ugv_start_yaw = std::numbers::pi / 4.0;
  s.world.uav_goal = {6.0, 6.0, 3.0};
  s.known = Slab(-10.0, -10.0, -0.1, 10.0, 10.0, 8.0);
  s.solids.push_back(Slab(-10.0, -10.0, -0.1, 10.0, 10.0, 0.0));  // floor
  const std::array<std::array<double, 3>, 6> pillars{{{-4.0, -3.0, 4.0},
                                                      {-1.0, 2.0, 5.0},
                                                      {2.0, -4.0, 3.5},
                                                      {4.0, 3.0, 5.0},
                                                      {0.5, -0.5, 4.5},
                                                      {4.5, 5.5, 2.5}}};
  for (const auto& p : pillars) {
    s.solids.push_back(Slab(p[0] - 0.3, p[1] - 0.3, 0.0, p[0] + 0.3, p[1] + 0.3, p[2]));
  }
  return s;
}

Scene Corridor() {
  Scene s;
  s.world.name = "corridor";
  s.world.description = "narrow corridor, 12 m long and 2.4 m wide, with a 1.8 m arch midway";
  s.world.workspace = Slab(-7.5, -2.8, 0.0, 7.5, 2.8, 4.0);
  s.world.ugv_start = {-7.0, 0.0, 0.0};
  s.world.ugv_start_yaw = 0.0;
  s.world.uav_goal = {7.0, 0.0, 1.5};
  s.known = Slab(-8.0, -3.0, -0.1, 8.0, 3.0, 4.5);
  s.solids.push_back(Slab(-8.0, -3.0, -0.1, 8.0, 3.0, 0.0));  // floor
  s.solids.push_back(Slab(-6.0, -1.4, 0.0, 6.0, -1.2, 3.0));  // walls
  s.solids.push_back(Slab(-6.0, 1.2, 0.0, 6.0, 1.4, 3.0));
  s.solids.push_back(Slab(-0.2, -1.4, 1.8, 0.2, 1.4, 2.3));   // arch lintel
  s.solids.push_back(Slab(-0.4, -1.2, 0.0, 0.4, -0.9, 1.8));  // arch jambs
  s.solids.push_back(Slab(-0.4, 0.9, 0.0, 0.4, 1.2, 1.8));
  return s;
}

Scene Room() {
  Scene s;
  s.world.name = "room";
  s.world.description = "confined 7 x 8 m room under a 3 m ceiling, entered by a 1 m doorway";
  s.world.workspace = Slab(-7.5, -4.5, 0.0, 5.5, 4.5, 3.5);
  s.world.ugv_start = {-6.0, 0.0, 0.0};
  s.world.ugv_start_yaw = 0.0;
  s.world.uav_goal = {3.0, 2.0, 1.5};
  s.known = Slab(-8.0, -5.0, -0.1, 6.0, 5.0, 4.0);
  s.solids.push_back(Slab(-8.0, -5.0, -0.1, 6.0, 5.0, 0.0));   // floor
  s.solids.push_back(Slab(-2.2, -4.2, 0.0, -2.0, -0.5, 3.0));  // wall with the doorway
  s.solids.push_back(Slab(-2.2, 0.5, 0.0, -2.0, 4.2, 3.0));
  s.solids.push_back(Slab(-2.2, -0.5, 2.0, -2.0, 0.5, 3.0));  // over the doorway
  s.solids.push_back(Slab(5.0, -4.2, 0.0, 5.2, 4.2, 3.0));    // far wall
  s.solids.push_back(Slab(-2.2, -4.2, 0.0, 5.2, -4.0, 3.0));  // side walls
  s.solids.push_back(Slab(-2.2, 4.0, 0.0, 5.2, 4.2, 3.0));
  s.solids.push_back(Slab(-2.2, -4.2, 3.0, 5.2, 4.2, 3.2));  // ceiling
  s.solids.push_back(Slab(1.0, -1.5, 0.0, 2.0, -0.5, 0.8));  // a crate inside
  return s;
}

Scene FindScene(const std::string& name) {
  if (name == "open_field") return OpenField();
  if (name == "corridor") return Corridor();
  if (name == "room") return Room();
  std::string names;
  for (const std::string& n : BuiltinWorldNames()) names += (names.empty() ? "" : ", ") + n;
  throw InputError("world", name, "unknown built-in world (known: " + names + ")");
}

enum Code : unsigned { kUnknown = 0, kFreeLeaf = 1, kOccupiedLeaf = 2, kInner = 3 };

// Writes a scene as OctoMap's binary stream: per inner node two bytes of 2-bit child codes.
class Encoder {
 public:
  Encoder(const KeyRange& known, std::vector<KeyRange> solids)
      : known_(known), solids_(std::move(solids)) {}

  std::string Encode() {
    bytes_.clear();
    nodes_ = 1;
    WriteNode({0, 0, 0}, 2 * detail::kKeyOffset);
    return bytes_;
  }
  unsigned long long nodes() const { return nodes_; }

 private:
  static bool Contains(const KeyRange& r, const std::array<int, 3>& lo, int size) {
    for (int a = 0; a < 3; ++a) {
      if (lo[a] < r.lo[a] || lo[a] + size - 1 > r.hi[a]) return false;
    }
    return true;
  }
  static bool Meets(const KeyRange& r, const std::array<int, 3>& lo, int size) {
    for (int a = 0; a < 3; ++a) {
      if (lo[a] > r.hi[a] || lo[a] + size - 1 < r.lo[a]) return false;
    }
    return true;
  }
  Code Classify(const std::array<int, 3>& lo, int size) const {
    bool meets_solid = false;
    for (const KeyRange& r : solids_) {
      if (Contains(r, lo, size)) return kOccupiedLeaf;
      meets_solid = meets_solid || Meets(r, lo, size);
    }
    if (meets_solid) return kInner;
    if (Contains(known_, lo, size)) return kFreeLeaf;
    return Meets(known_, lo, size) ? kInner : kUnknown;
  }
  void WriteNode(const std::array<int, 3>& lo, int size) {
    const int half = size / 2;
    std::array<std::array<int, 3>, 8> child{};
    std::array<Code, 8> code{};
    unsigned bits = 0;
    for (unsigned i = 0; i < 8; ++i) {
      child[i] = {lo[0] + ((i & 1U) ? half : 0),
                  lo[1] + ((i & 2U) ? half : 0),
                  lo[2] + ((i & 4U) ? half : 0)};
      code[i] = Classify(child[i], half);
      if (code[i] != kUnknown) ++nodes_;
      bits |= static_cast<unsigned>(code[i]) << (2 * i);
    }
    bytes_.push_back(static_cast<char>(bits & 0xFFU));
    bytes_.push_back(static_cast<char>((bits >> 8U) & 0xFFU));
    for (unsigned i = 0; i < 8; ++i) {
      if (code[i] == kInner) WriteNode(child[i], half);
    }
  }

  KeyRange known_;
  std::vector<KeyRange> solids_;
  std::string bytes_;
  unsigned long long nodes_ = 0;
};

std::string EncodeScene(const Scene& scene) {
  std::vector<KeyRange> solids;
  for (const Box& b : scene.solids) solids.push_back(ToKeys(b));
  Encoder encoder(ToKeys(scene.known), std::move(solids));
  const std::string data = encoder.Encode();
  return "# Octomap OcTree binary file\n# marsupial built-in world " + scene.world.name +
         "\nid OcTree\nsize " + std::to_string(encoder.nodes()) + "\nres " +
         std::to_string(kResolution) + "\ndata\n" + data;
}

}  // namespace

std::vector<std::string> BuiltinWorldNames() { return {"open_field", "corridor", "room"}; }

bool IsBuiltinWorld(const std::string& name) {
  const auto names = BuiltinWorldNames();
  return std::find(names.begin(), names.end(), name) != names.end();
}

OccupancyMap BuildBuiltinMap(const std::string& name) {
  const Scene scene = FindScene(name);
  return OccupancyMap::FromBytes(EncodeScene(scene), "builtin:" + name);
}

BuiltinWorld MakeBuiltinWorld(const std::string& name, const std::filesystem::path& dir) {
  Scene scene = FindScene(name);
  scene.world.map_path = dir / (name + ".bt");
  if (!std::filesystem::exists(scene.world.map_path)) {
    std::filesystem::create_directories(dir);
    // Written through OctoMap's own writer, from the checked tree.
    const OccupancyMap map = OccupancyMap::FromBytes(EncodeScene(scene), "builtin:" + name);
    map.Save(scene.world.map_path);
  }
  return scene.world;
}

std::filesystem::path DefaultBuiltinWorldDir() {
  if (const char* dir = std::getenv("MARSUPIAL_WORLD_DIR"); dir != nullptr && *dir != '\0') {
    return dir;
  }
  if (const char* cache = std::getenv("XDG_CACHE_HOME"); cache != nullptr && *cache != '\0') {
    return std::filesystem::path(cache) / "marsupial" / "worlds";
  }
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    return std::filesystem::path(home) / ".cache" / "marsupial" / "worlds";
  }
  return std::filesystem::temp_directory_path() / "marsupial" / "worlds";
}

}  // namespace marsupial::maps
