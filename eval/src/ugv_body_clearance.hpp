// The UGV body's exact clearance in verify's geometry, for the validation verdict.
#pragma once

#include <Eigen/Core>

#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::eval {

/// Exact distance [m] from the UGV body (the upright box of edge lengths `size` at heading `yaw`,
/// from `ground_gap` above the pose point `p_WG` to `size.z()`) to the occupied voxels of
/// `obstacles` whose top is above the floor it stands on (p_WG.z() + 1 mm); 0 when they overlap,
/// `cap` when nothing is nearer.
double UgvBodyClearance(const maps::OccupancyMap& obstacles,
                        const Eigen::Vector3d& p_WG,
                        double yaw,
                        const Eigen::Vector3d& size,
                        double ground_gap,
                        double cap);

}  // namespace marsupial::eval
