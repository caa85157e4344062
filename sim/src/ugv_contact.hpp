// UGV contact: the kinematic UGV loses the part of its velocity that points into an obstacle.
#pragma once

#include <functional>

#include <Eigen/Core>

namespace marsupial::sim {

/// Body clearance [m] of the UGV with its pose point at horizontal position p (height and
/// heading fixed), 0 when the body overlaps an obstacle.
using UgvClearance = std::function<double(const Eigen::Vector2d& p)>;

/// `v_WG` [m/s] without its component along the obstacle's direction when the body at `p` is
/// within `contact` [m] of an obstacle: the direction is the clearance's gradient, by central
/// differences `h` [m] apart. A body already overlapping where the gradient vanishes stops.
/// `touching` (may be null) says whether the body was within `contact`.
Eigen::Vector2d WithoutInwardVelocity(const UgvClearance& clearance,
                                      const Eigen::Vector2d& p,
                                      const Eigen::Vector2d& v_WG,
                                      double contact,
                                      double h,
                                      bool* touching);

}  // namespace marsupial::sim
