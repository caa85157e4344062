// DrivableField: distance from (x, y) to the nearest column without drivable ground.
#pragma once

#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/drivable_ground.hpp"
#include "marsupial/mission/box.hpp"

namespace marsupial::planner {

/// Euclidean distance [m] from drivable cells to the nearest non-drivable cell centre over a
/// box's (x, y) extent (Felzenszwalb and Huttenlocher 2012, separable squared transform),
/// interpolated bilinearly; outside the grid it is 0.
class DrivableField {
 public:
  DrivableField() = default;
  /// Builds the field over box's (x, y) extent at `resolution` [m] (> 0).
  static DrivableField Build(const maps::Ground& ground, const Box& box, double resolution);

  /// Interpolated distance [m], with its gradient when `gradient` is not null.
  double Distance(const Eigen::Vector2d& p, Eigen::Vector2d* gradient = nullptr) const;

 private:
  std::vector<float> data_;  // x fastest
  Eigen::Vector2d origin_ = Eigen::Vector2d::Zero();
  double resolution_ = 1.0;
  int nx_ = 0;
  int ny_ = 0;
};

}  // namespace marsupial::planner
