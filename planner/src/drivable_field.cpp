// The 2D distance transform of the drivable ground, for the optimiser's traversability residual.
#include "drivable_field.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace marsupial::planner {
namespace {

// Squared distances stand for "no non-drivable cell" when this large.
constexpr double kFar = 1e20;

// 1D squared distance transform of f (Felzenszwalb and Huttenlocher 2012), in place.
void Transform1d(std::vector<double>& f, std::vector<int>& v, std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  std::vector<double> d(f.size());
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  const auto intersection = [&](int q, int p) {
    return ((f[q] + 1.0 * q * q) - (f[p] + 1.0 * p * p)) / (2.0 * q - 2.0 * p);
  };
  for (int q = 1; q < n; ++q) {
    double s = intersection(q, v[k]);
    while (s <= z[k]) {  // z[0] = -inf ends the loop
      --k;
      s = intersection(q, v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = std::min(kFar, dq * dq + f[v[k]]);
  }
  f = d;
}

}  // namespace

DrivableField DrivableField::Build(const maps::Ground& ground, const Box& box, double resolution) {
  DrivableField field;
  field.resolution_ = resolution;
  field.origin_ = box.min.head<2>();
  field.nx_ =
      std::max(2, static_cast<int>(std::ceil((box.max.x() - box.min.x()) / resolution)) + 1);
  field.ny_ =
      std::max(2, static_cast<int>(std::ceil((box.max.y() - box.min.y()) / resolution)) + 1);
  std::vector<double> grid(static_cast<std::size_t>(field.nx_) * field.ny_);
  for (int j = 0; j < field.ny_; ++j) {
    for (int i = 0; i < field.nx_; ++i) {
      const double x = field.origin_.x() + i * resolution;
      const double y = field.origin_.y() + j * resolution;
      grid[i + static_cast<std::size_t>(field.nx_) * j] = ground.IsDrivable(x, y) ? kFar : 0.0;
    }
  }
  const int longest = std::max(field.nx_, field.ny_);
  std::vector<double> f;
  std::vector<int> v(longest);
  std::vector<double> z(longest + 1);
  for (int j = 0; j < field.ny_; ++j) {
    f.assign(grid.begin() + static_cast<std::ptrdiff_t>(field.nx_) * j,
             grid.begin() + static_cast<std::ptrdiff_t>(field.nx_) * (j + 1));
    Transform1d(f, v, z);
    std::copy(f.begin(), f.end(), grid.begin() + static_cast<std::ptrdiff_t>(field.nx_) * j);
  }
  for (int i = 0; i < field.nx_; ++i) {
    f.resize(field.ny_);
    for (int j = 0; j < field.ny_; ++j) f[j] = grid[i + static_cast<std::size_t>(field.nx_) * j];
    Transform1d(f, v, z);
    for (int j = 0; j < field.ny_; ++j) grid[i + static_cast<std::size_t>(field.nx_) * j] = f[j];
  }
  // Everything drivable (no non-drivable cell in the box): distances to the box's border.
  field.data_.resize(grid.size());
  const double cap = resolution * longest;
  for (std::size_t n = 0; n < grid.size(); ++n) {
    field.data_[n] = static_cast<float>(std::min(cap, resolution * std::sqrt(grid[n])));
  }
  return field;
}

double DrivableField::Distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient) const {
  if (gradient != nullptr) gradient->setZero();
  if (nx_ < 2 || ny_ < 2) return 0.0;
  const Eigen::Vector2d u = (p - origin_) / resolution_;
  if (u.x() < 0.0 || u.y() < 0.0 || u.x() > nx_ - 1 || u.y() > ny_ - 1) return 0.0;
  const int i = std::min(static_cast<int>(u.x()), nx_ - 2);
  const int j = std::min(static_cast<int>(u.y()), ny_ - 2);
  const double fx = u.x() - i;
  const double fy = u.y() - j;
  const auto at = [&](int a, int b) {
    return static_cast<double>(data_[a + static_cast<std::size_t>(nx_) * b]);
  };
  const double d00 = at(i, j);
  const double d10 = at(i + 1, j);
  const double d01 = at(i, j + 1);
  const double d11 = at(i + 1, j + 1);
  const double value =
      (1 - fx) * (1 - fy) * d00 + fx * (1 - fy) * d10 + (1 - fx) * fy * d01 + fx * fy * d11;
  if (gradient != nullptr) {
    gradient->x() = ((1 - fy) * (d10 - d00) + fy * (d11 - d01)) / resolution_;
    gradient->y() = ((1 - fx) * (d01 - d00) + fx * (d11 - d10)) / resolution_;
  }
  return value;
}

}  // namespace marsupial::planner
