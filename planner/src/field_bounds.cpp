// Box clearance bounds from the distance field by recursive splitting of the box into cells.
#include "field_bounds.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace marsupial::planner {

double InterpolationSlack(const maps::DistanceField& field) {
  return std::sqrt(3.0) * field.resolution() + 1e-4;
}

double BoxClearanceBound(const maps::DistanceField& field,
                         const Eigen::Isometry3d& X_WB,
                         const Eigen::Vector3d& half,
                         double needed,
                         double finest,
                         double slack) {
  struct Cell {
    Eigen::Vector3d centre_B;
    Eigen::Vector3d half;
  };
  double clearance = std::numeric_limits<double>::infinity();
  std::vector<Cell> stack{{Eigen::Vector3d::Zero(), half}};
  while (!stack.empty()) {
    const Cell cell = stack.back();
    stack.pop_back();
    const double d = field.Distance(X_WB * cell.centre_B);
    const double bound = d - slack - cell.half.norm();
    if (bound >= needed) {
      clearance = std::min(clearance, bound);
      continue;
    }
    // The centre, a point of the box, is nearer than `needed`; or the cell is too small to split.
    if (d + slack < needed || cell.half.maxCoeff() <= 0.5 * finest) return bound;
    // Split every axis that is at least half as long as the longest one.
    const double longest = cell.half.maxCoeff();
    for (int i = 0; i < 8; ++i) {
      Cell child = cell;
      bool duplicate = false;
      for (int axis = 0; axis < 3; ++axis) {
        if (cell.half[axis] < 0.5 * longest) {
          duplicate = duplicate || ((i >> axis) & 1) != 0;
          continue;
        }
        child.half[axis] = 0.5 * cell.half[axis];
        child.centre_B[axis] += ((i >> axis) & 1 ? 1.0 : -1.0) * child.half[axis];
      }
      if (!duplicate) stack.push_back(child);
    }
  }
  return clearance;
}

}  // namespace marsupial::planner
