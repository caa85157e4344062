// DistanceField: separable exact distance transform to voxel surfaces, trilinear queries.
#include "marsupial/maps/distance_field.hpp"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>
#include <limits>
#include <new>
#include <string>

#include <sys/mman.h>

#include "marsupial/mission/input_error.hpp"

#include "occupancy_map_impl.hpp"

namespace marsupial::maps {
namespace detail {
namespace {
constexpr std::size_t kHugePage = std::size_t{2} << 20;
}  // namespace

void* AllocateGrid(std::size_t bytes) {
  if (bytes < 2 * kHugePage) return ::operator new(bytes);
  const std::size_t length = (bytes + kHugePage - 1) / kHugePage * kHugePage;
  void* memory = mmap(nullptr, length, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (memory == MAP_FAILED) throw std::bad_alloc();
  madvise(memory, length, MADV_HUGEPAGE);  // advice only: failure leaves normal pages
  return memory;
}

void FreeGrid(void* memory, std::size_t bytes) {
  if (bytes < 2 * kHugePage) {
    ::operator delete(memory);
    return;
  }
  munmap(memory, (bytes + kHugePage - 1) / kHugePage * kHugePage);
}

}  // namespace detail

namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();
// Lines gathered together in the strided passes: 16 floats fill one cache line.
constexpr int kBlock = 16;

// The lower envelope of the parabolas (t - q)^2 + f[q] over the finite f[q] (Felzenszwalb and
// Huttenlocher 2012), evaluated at increasing t.
class Envelope {
 public:
  explicit Envelope(int n) : v_(n), z_(n + 1) {}

  // Returns false when every f[q] is infinite.
  bool Build(const float* f, int n) {
    k_ = -1;
    for (int q = 0; q < n; ++q) {
      if (!std::isfinite(f[q])) continue;
      const double fq = f[q] + static_cast<double>(q) * q;
      if (k_ < 0) {
        k_ = 0;
        v_[0] = q;
        z_[0] = -std::numeric_limits<double>::infinity();
        z_[1] = std::numeric_limits<double>::infinity();
        continue;
      }
      // z_[0] is -infinity, so this stops at k_ = 0 at the latest.
      double s = 0.0;
      while (true) {
        const int p = v_[k_];
        s = (fq - (f[p] + static_cast<double>(p) * p)) / (2.0 * (q - p));
        if (s > z_[k_]) break;
        --k_;
      }
      ++k_;
      v_[k_] = q;
      z_[k_] = s;
      z_[k_ + 1] = std::numeric_limits<double>::infinity();
    }
    cursor_ = 0;
    f_ = f;
    return k_ >= 0;
  }

  // The envelope at t; calls must come with non-decreasing t.
  double At(double t) {
    while (z_[cursor_ + 1] < t) ++cursor_;
    const int p = v_[cursor_];
    return (t - p) * (t - p) + f_[p];
  }

 private:
  std::vector<int> v_;
  std::vector<double> z_;
  const float* f_ = nullptr;
  int k_ = -1;
  int cursor_ = 0;
};

// One pass along a line of squared distances [cells^2] to obstacle cells: the new value at x is
// min over c of g(x - c) + f(c), with g(0) = 0 and g(k) = (|k| - 1/2)^2, the squared distance
// along this axis from a node to the faces of the cell c. Since g(k) is the smaller of
// (k - 1/2)^2 and (k + 1/2)^2 for k != 0, that minimum is min(f(x), E(x - 1/2), E(x + 1/2)) with
// E the plain parabola envelope.
void TransformLine(float* line, int n, Envelope& envelope, std::vector<float>& out) {
  if (!envelope.Build(line, n)) return;
  for (int x = 0; x < n; ++x) {
    const double below = envelope.At(x - 0.5);
    const double above = envelope.At(x + 0.5);
    out[x] = static_cast<float>(std::min({static_cast<double>(line[x]), below, above}));
  }
  std::copy(out.begin(), out.begin() + n, line);
}

// Runs TransformLine over every line along an axis with the given stride; line_start(l) is the
// first element of line l, and consecutive lines start at consecutive elements when stride > 1,
// so kBlock lines are gathered together and share cache lines.
template <typename LineStart>
void TransformAxis(std::vector<float, detail::GridAllocator<float>>& data,
                   int n,
                   std::size_t stride,
                   std::size_t line_count,
                   LineStart&& line_start) {
  Envelope envelope(n);
  std::vector<float> out(n);
  if (stride == 1) {
    for (std::size_t l = 0; l < line_count; ++l) {
      TransformLine(data.data() + line_start(l), n, envelope, out);
    }
    return;
  }
  std::vector<float> block(static_cast<std::size_t>(kBlock) * n);
  std::array<std::size_t, kBlock> starts{};
  for (std::size_t first = 0; first < line_count; first += kBlock) {
    const int count = static_cast<int>(std::min<std::size_t>(kBlock, line_count - first));
    for (int b = 0; b < count; ++b) starts[b] = line_start(first + b);
    for (int x = 0; x < n; ++x) {
      const std::size_t offset = x * stride;
      for (int b = 0; b < count; ++b)
        block[static_cast<std::size_t>(b) * n + x] = data[starts[b] + offset];
    }
    for (int b = 0; b < count; ++b) {
      TransformLine(block.data() + static_cast<std::size_t>(b) * n, n, envelope, out);
    }
    for (int x = 0; x < n; ++x) {
      const std::size_t offset = x * stride;
      for (int b = 0; b < count; ++b)
        data[starts[b] + offset] = block[static_cast<std::size_t>(b) * n + x];
    }
  }
}

}  // namespace

void DistanceFieldOptions::Validate() const {
  if (!std::isfinite(margin) || margin < 0.0) {
    throw InputError("field.margin", std::to_string(margin), "must be finite and >= 0 m");
  }
  if (std::isnan(max_distance) || max_distance <= 0.0) {
    throw InputError("field.max_distance", std::to_string(max_distance), "must be > 0 m");
  }
  if (max_nodes < 8) {
    throw InputError("field.max_nodes", std::to_string(max_nodes), "must be >= 8");
  }
  if (!std::isfinite(resolution) || resolution < 0.0) {
    throw InputError("field.resolution",
                     std::to_string(resolution),
                     "must be finite and >= 0 m (0: the map's resolution)");
  }
}

DistanceField DistanceField::Build(const OccupancyMap& map,
                                   const Box& box,
                                   const DistanceFieldOptions& options) {
  options.Validate();
  box.Validate("field.box");
  const double map_res = map.resolution();
  const double res = options.resolution > 0.0 ? options.resolution : map_res;
  const Box region = box.Inflated(options.margin);

  DistanceField field;
  field.resolution_ = res;
  field.inverse_resolution_ = 1.0 / res;
  // Nodes on the map's voxel centres when the resolutions agree, else from the region's corner.
  Eigen::Vector3d origin = region.min;
  if (std::abs(res - map_res) <= 1e-9 * map_res) {
    for (int a = 0; a < 3; ++a) {
      origin[a] = detail::KeyToCoord(detail::CoordToKey(region.min[a], map_res), map_res);
    }
  }
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) {
    const double cells = std::ceil((region.max[a] - origin[a]) / res - 1e-9);
    if (cells > 20000.0) {
      throw InputError("field.box",
                       std::to_string(region.max[a] - region.min[a]) + " m",
                       "too large for a grid at " + std::to_string(res) + " m");
    }
    n[a] = std::max(2, static_cast<int>(cells) + 1);
  }
  field.origin_ = origin;
  field.nx_ = n[0];
  field.ny_ = n[1];
  field.nz_ = n[2];
  field.bounds_ = {origin, origin + res * Eigen::Vector3d(n[0] - 1, n[1] - 1, n[2] - 1)};
  field.top_x_ = n[0] - 1;
  field.top_y_ = n[1] - 1;
  field.top_z_ = n[2] - 1;
  field.stride_y_ = static_cast<std::size_t>(n[0]);
  field.stride_z_ = field.stride_y_ * static_cast<std::size_t>(n[1]);
  const std::size_t sx = 1;
  const std::size_t sy = static_cast<std::size_t>(n[0]);
  const std::size_t sz = sy * static_cast<std::size_t>(n[1]);
  const std::size_t count = sz * static_cast<std::size_t>(n[2]);
  if (count > options.max_nodes) {
    throw InputError(
        "field.box",
        std::to_string(region.max.x() - region.min.x()) + " x " +
            std::to_string(region.max.y() - region.min.y()) + " x " +
            std::to_string(region.max.z() - region.min.z()) + " m",
        "needs " + std::to_string(count) +
            " grid nodes, more than field.max_nodes = " + std::to_string(options.max_nodes));
  }

  // Obstacle cells (each node's cube of edge `res`): 0, others infinite.
  const bool unknown_occupied = map.options().unknown == UnknownSpace::kOccupied;
  // NOLINTNEXTLINE(bugprone-narrowing-conversions): float to float; clang-tidy 14 misreads it.
  field.data_.assign(count, unknown_occupied ? 0.0f : kFar);
  auto& data = field.data_;
  const octomap::OcTree& tree = *map.impl().tree;
  const Box cover = {origin - Eigen::Vector3d::Constant(0.5 * res),
                     field.bounds_.max + Eigen::Vector3d::Constant(0.5 * res)};
  const detail::KeyBox keys = detail::KeysMeeting(cover, map_res);
  auto fill = [&](const std::array<int, 3>& lower, int size, bool overlap, float value) {
    std::array<int, 3> lo{};
    std::array<int, 3> hi{};
    for (int a = 0; a < 3; ++a) {
      const double l = ((lower[a] - detail::kKeyOffset) * map_res - origin[a]) / res;
      const double h = l + size * map_res / res;
      // Overlap: cells meeting the leaf's interior; else cells whose node lies in the leaf.
      lo[a] = overlap ? static_cast<int>(std::floor(l - 0.5 + 1e-6)) + 1
                      : static_cast<int>(std::ceil(l - 1e-6));
      hi[a] = overlap ? static_cast<int>(std::ceil(h + 0.5 - 1e-6)) - 1
                      : static_cast<int>(std::ceil(h - 1e-6)) - 1;
      lo[a] = std::max(lo[a], 0);
      hi[a] = std::min(hi[a], n[a] - 1);
      if (lo[a] > hi[a]) return;
    }
    for (int z = lo[2]; z <= hi[2]; ++z) {
      for (int y = lo[1]; y <= hi[1]; ++y) {
        float* row = data.data() + z * sz + y * sy;
        std::fill(row + lo[0], row + hi[0] + 1, value);
      }
    }
  };
  if (unknown_occupied) {
    detail::ForEachLeafMeeting(
        tree,
        keys,
        [&](const octomap::OcTreeNode* node, const std::array<int, 3>& lower, int size) {
          if (!tree.isNodeOccupied(node)) fill(lower, size, false, kFar);
        });
  }
  detail::ForEachLeafMeeting(
      tree, keys, [&](const octomap::OcTreeNode* node, const std::array<int, 3>& lower, int size) {
        if (tree.isNodeOccupied(node)) fill(lower, size, true, 0.0f);
      });

  // Separable exact transform: x (contiguous lines), then y and z (gathered in blocks).
  const std::size_t ny = static_cast<std::size_t>(n[1]);
  TransformAxis(data, n[0], sx, ny * n[2], [&](std::size_t line) { return line * sy; });
  TransformAxis(data, n[1], sy, static_cast<std::size_t>(n[0]) * n[2], [&](std::size_t line) {
    return (line / n[0]) * sz + (line % n[0]);
  });
  TransformAxis(data, n[2], sz, sz, [&](std::size_t line) { return line; });

  // Squared cells to metres, clamped. With no obstacle at all the cap is the grid's diagonal.
  const double diagonal = (field.bounds_.max - field.bounds_.min).norm() + res;
  field.max_distance_ = std::isfinite(options.max_distance) ? options.max_distance : diagonal;
  const auto cap = static_cast<float>(field.max_distance_);
  const auto scale = static_cast<float>(res);
  for (float& d : data) d = std::isfinite(d) ? std::min(std::sqrt(d) * scale, cap) : cap;
  return field;
}

double DistanceField::DistanceOutside(const Eigen::Vector3d& p, Eigen::Vector3d* gradient) const {
  assert(!data_.empty());
  if (!p.allFinite()) {
    if (gradient != nullptr) gradient->setZero();
    return std::numeric_limits<double>::quiet_NaN();
  }
  // Field at the nearest grid point q plus the distance to it; its gradient accordingly.
  const Eigen::Vector3d top(top_x_, top_y_, top_z_);
  const Eigen::Vector3d u = ((p - origin_) * inverse_resolution_).cwiseMax(0.0).cwiseMin(top);
  const Eigen::Vector3d q = origin_ + resolution_ * u;
  const Eigen::Vector3d offset = p - q;
  const double gap = offset.norm();
  const double d = Interpolate(u.x(), u.y(), u.z(), gradient) + gap;
  if (gradient != nullptr && gap > 0.0) {
    for (int a = 0; a < 3; ++a) {
      if (offset[a] != 0.0) (*gradient)[a] = 0.0;
    }
    *gradient += offset / gap;
  }
  return d;
}

}  // namespace marsupial::maps
