// Ground: surface cells per (x, y) column, from a traversability map or derived from a full map.
#include "marsupial/maps/drivable_ground.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <unordered_map>

#include "marsupial/mission/input_error.hpp"

#include "occupancy_map_impl.hpp"

namespace marsupial::maps {
namespace {

struct VoxelKey {
  int x = 0;
  int y = 0;
  int z = 0;
};

// Keys of every occupied finest voxel of the map, sorted by column (y, x) then z.
std::vector<VoxelKey> OccupiedKeysByColumn(const OccupancyMap& map) {
  const octomap::OcTree& tree = *map.impl().tree;
  std::vector<VoxelKey> keys;
  const detail::KeyBox all = detail::AllKeys();
  detail::ForEachLeafMeeting(
      tree, all, [&](const octomap::OcTreeNode* node, const std::array<int, 3>& lower, int size) {
        if (!tree.isNodeOccupied(node)) return;
        detail::ForEachKeyOfLeaf(lower, size, all, [&](int x, int y, int z) {
          keys.push_back({x, y, z});
        });
      });
  std::sort(keys.begin(), keys.end(), [](const VoxelKey& a, const VoxelKey& b) {
    if (a.y != b.y) return a.y < b.y;
    if (a.x != b.x) return a.x < b.x;
    return a.z < b.z;
  });
  return keys;
}

double TopFace(int z_key, double resolution) {
  return (z_key - detail::kKeyOffset + 1) * resolution;
}

}  // namespace

void GroundOptions::Validate() const {
  if (!std::isfinite(ugv_height) || ugv_height <= 0.0) {
    throw InputError("ground.ugv_height", std::to_string(ugv_height), "must be finite and > 0 m");
  }
  if (!std::isfinite(max_step) || max_step < 0.0) {
    throw InputError("ground.max_step", std::to_string(max_step), "must be finite and >= 0 m");
  }
}

Ground Ground::FromTraversabilityMap(const OccupancyMap& traversability,
                                     const GroundOptions& options) {
  options.Validate();
  Ground ground;
  ground.resolution_ = traversability.resolution();
  ground.max_step_ = options.max_step;
  ground.source_ = GroundSource::kTraversabilityMap;
  const std::vector<VoxelKey> keys = OccupiedKeysByColumn(traversability);
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const bool run_ends = i + 1 == keys.size() || keys[i + 1].x != keys[i].x ||
                          keys[i + 1].y != keys[i].y || keys[i + 1].z != keys[i].z + 1;
    if (run_ends) {
      ground.cells_.push_back(
          {keys[i].x, keys[i].y, static_cast<float>(TopFace(keys[i].z, ground.resolution_))});
    }
  }
  ground.Index();
  return ground;
}

Ground Ground::Derive(const OccupancyMap& map, const GroundOptions& options) {
  options.Validate();
  const double res = map.resolution();
  const int headroom = static_cast<int>(std::ceil(options.ugv_height / res - 1e-9));
  const std::vector<VoxelKey> keys = OccupiedKeysByColumn(map);

  // Per column: the top of the lowest run with `headroom` non-occupied voxels above it.
  std::vector<Cell> candidates;
  std::size_t i = 0;
  while (i < keys.size()) {
    std::size_t end = i;
    while (end < keys.size() && keys[end].x == keys[i].x && keys[end].y == keys[i].y) ++end;
    for (std::size_t r = i; r < end;) {
      std::size_t top = r;
      while (top + 1 < end && keys[top + 1].z == keys[top].z + 1) ++top;
      const bool clear = top + 1 == end || keys[top + 1].z - keys[top].z - 1 >= headroom;
      if (clear) {
        candidates.push_back(
            {keys[top].x, keys[top].y, static_cast<float>(TopFace(keys[top].z, res))});
        break;
      }
      r = top + 1;
    }
    i = end;
  }

  Ground ground;
  ground.resolution_ = res;
  ground.max_step_ = options.max_step;
  ground.source_ = GroundSource::kDerived;
  if (candidates.empty()) return ground;

  // Keep the largest region connected through 8-neighbours within max_step.
  int x0 = std::numeric_limits<int>::max();
  int y0 = std::numeric_limits<int>::max();
  int x1 = std::numeric_limits<int>::min();
  int y1 = std::numeric_limits<int>::min();
  for (const Cell& c : candidates) {
    x0 = std::min(x0, c.ix);
    y0 = std::min(y0, c.iy);
    x1 = std::max(x1, c.ix);
    y1 = std::max(y1, c.iy);
  }
  const int nx = x1 - x0 + 1;
  const int ny = y1 - y0 + 1;
  // The candidate of each column: a dense grid over their bounds, or a hash map where the
  // columns are sparse in it (two voxels at opposite corners of an octree span 2^32 columns).
  const auto grid_size = static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny);
  const bool dense = grid_size <= 16 * candidates.size() + 4096;
  std::vector<std::int32_t> grid(dense ? grid_size : 0, -1);
  std::unordered_map<std::size_t, std::int32_t> sparse;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::size_t key =
        static_cast<std::size_t>(candidates[c].iy - y0) * nx + (candidates[c].ix - x0);
    if (dense) {
      grid[key] = static_cast<std::int32_t>(c);
    } else {
      sparse[key] = static_cast<std::int32_t>(c);
    }
  }
  const auto at = [&](std::size_t key) -> std::int32_t {
    if (dense) return grid[key];
    const auto found = sparse.find(key);
    return found == sparse.end() ? -1 : found->second;
  };
  std::vector<std::int32_t> label(candidates.size(), -1);
  std::vector<std::size_t> sizes;
  const double step = options.max_step + 1e-6;
  for (std::size_t seed = 0; seed < candidates.size(); ++seed) {
    if (label[seed] >= 0) continue;
    const auto id = static_cast<std::int32_t>(sizes.size());
    std::size_t size = 0;
    std::deque<std::size_t> queue{seed};
    label[seed] = id;
    while (!queue.empty()) {
      const std::size_t c = queue.front();
      queue.pop_front();
      ++size;
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = candidates[c].ix - x0 + dx;
          const int y = candidates[c].iy - y0 + dy;
          if (x < 0 || y < 0 || x >= nx || y >= ny) continue;
          const std::int32_t other = at(static_cast<std::size_t>(y) * nx + x);
          if (other < 0 || label[other] >= 0) continue;
          if (std::abs(candidates[other].height - candidates[c].height) > step) continue;
          label[other] = id;
          queue.push_back(static_cast<std::size_t>(other));
        }
      }
    }
    sizes.push_back(size);
  }
  const auto largest =
      static_cast<std::int32_t>(std::max_element(sizes.begin(), sizes.end()) - sizes.begin());
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    if (label[c] == largest) ground.cells_.push_back(candidates[c]);
  }
  ground.Index();
  return ground;
}

Ground Ground::Flat(const Box& box, double z, double resolution) {
  box.Validate("ground.box");
  Ground ground;
  ground.resolution_ = resolution;
  ground.source_ = GroundSource::kDerived;
  const int x0 = detail::CoordToKey(box.min.x(), resolution);
  const int x1 = detail::CoordToKey(box.max.x(), resolution);
  const int y0 = detail::CoordToKey(box.min.y(), resolution);
  const int y1 = detail::CoordToKey(box.max.y(), resolution);
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) ground.cells_.push_back({x, y, static_cast<float>(z)});
  }
  ground.Index();
  return ground;
}

void Ground::Index() {
  std::sort(cells_.begin(), cells_.end(), [](const Cell& a, const Cell& b) {
    if (a.iy != b.iy) return a.iy < b.iy;
    if (a.ix != b.ix) return a.ix < b.ix;
    return a.height < b.height;
  });
  column_first_.clear();
  column_count_.clear();
  bounds_ = Box::Empty();
  if (cells_.empty()) return;
  ix0_ = std::numeric_limits<std::int32_t>::max();
  iy0_ = std::numeric_limits<std::int32_t>::max();
  std::int32_t ix1 = std::numeric_limits<std::int32_t>::min();
  std::int32_t iy1 = std::numeric_limits<std::int32_t>::min();
  for (const Cell& c : cells_) {
    ix0_ = std::min(ix0_, c.ix);
    iy0_ = std::min(iy0_, c.iy);
    ix1 = std::max(ix1, c.ix);
    iy1 = std::max(iy1, c.iy);
    const double x = (c.ix - detail::kKeyOffset) * resolution_;
    const double y = (c.iy - detail::kKeyOffset) * resolution_;
    bounds_ =
        bounds_.Including({x, y, c.height}).Including({x + resolution_, y + resolution_, c.height});
  }
  nx_ = ix1 - ix0_ + 1;
  ny_ = iy1 - iy0_ + 1;
  // Columns sparse in their bounds are found by binary search in the sorted cells instead.
  const auto grid_size = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  if (grid_size > 16 * cells_.size() + 4096) return;
  column_first_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
  column_count_.assign(static_cast<std::size_t>(nx_) * ny_, 0);
  for (std::size_t i = 0; i < cells_.size(); ++i) {
    const std::size_t column =
        static_cast<std::size_t>(cells_[i].iy - iy0_) * nx_ + (cells_[i].ix - ix0_);
    if (column_first_[column] < 0) column_first_[column] = static_cast<std::int32_t>(i);
    if (column_count_[column] < std::numeric_limits<std::uint16_t>::max()) ++column_count_[column];
  }
}

const Ground::Cell* Ground::FindColumn(double x, double y, std::size_t* count) const {
  *count = 0;
  if (cells_.empty() || !std::isfinite(x) || !std::isfinite(y)) return nullptr;
  const double fx = std::floor(x / resolution_) + detail::kKeyOffset - ix0_;
  const double fy = std::floor(y / resolution_) + detail::kKeyOffset - iy0_;
  if (fx < 0.0 || fy < 0.0 || fx >= nx_ || fy >= ny_) return nullptr;
  if (column_first_.empty()) {
    const std::int32_t ix = ix0_ + static_cast<std::int32_t>(fx);
    const std::int32_t iy = iy0_ + static_cast<std::int32_t>(fy);
    const auto first = std::lower_bound(
        cells_.begin(), cells_.end(), std::pair{iy, ix}, [](const Cell& c, auto k) {
          return c.iy != k.first ? c.iy < k.first : c.ix < k.second;
        });
    auto last = first;
    while (last != cells_.end() && last->iy == iy && last->ix == ix) ++last;
    *count = static_cast<std::size_t>(last - first);
    return *count == 0 ? nullptr : &*first;
  }
  const std::size_t column = static_cast<std::size_t>(fy) * nx_ + static_cast<std::size_t>(fx);
  if (column_first_[column] < 0) return nullptr;
  *count = column_count_[column];
  return &cells_[static_cast<std::size_t>(column_first_[column])];
}

std::optional<double> Ground::HeightAt(double x, double y) const {
  std::size_t count = 0;
  const Cell* cells = FindColumn(x, y, &count);
  if (cells == nullptr) return std::nullopt;
  return cells[count - 1].height;
}

std::optional<double> Ground::LowestAt(double x, double y) const {
  std::size_t count = 0;
  const Cell* cells = FindColumn(x, y, &count);
  if (cells == nullptr) return std::nullopt;
  return cells[0].height;
}

std::optional<double> Ground::HeightBelow(double x, double y, double z) const {
  std::size_t count = 0;
  const Cell* cells = FindColumn(x, y, &count);
  for (std::size_t i = count; i-- > 0;) {
    if (cells[i].height <= z + max_step_ + 1e-6) return cells[i].height;
  }
  return std::nullopt;
}

bool Ground::IsDrivable(double x, double y) const { return HeightAt(x, y).has_value(); }

Eigen::Vector3d Ground::SampleDrivable(std::mt19937_64& rng) const {
  assert(!cells_.empty());
  std::uniform_int_distribution<std::size_t> pick(0, cells_.size() - 1);
  std::uniform_real_distribution<double> within(0.0, 1.0);
  const Cell& c = cells_[pick(rng)];
  return {(c.ix - detail::kKeyOffset + within(rng)) * resolution_,
          (c.iy - detail::kKeyOffset + within(rng)) * resolution_,
          c.height};
}

std::vector<Eigen::Vector3d> Ground::SurfaceVoxelCentres() const {
  std::vector<Eigen::Vector3d> centres;
  centres.reserve(cells_.size());
  for (const Cell& c : cells_) {
    centres.emplace_back(detail::KeyToCoord(c.ix, resolution_),
                         detail::KeyToCoord(c.iy, resolution_),
                         c.height - 0.5 * resolution_);
  }
  return centres;
}

}  // namespace marsupial::maps
