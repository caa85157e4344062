// UgvBody: the UGV body as the planner, verify, the simulator and evaluation check it.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/voxel_index.hpp"
#include "marsupial/mission/box.hpp"
#include "marsupial/mission/robot_config.hpp"

namespace marsupial::maps {

/// The checked UGV body: an upright box of the body's length and width at the UGV's heading,
/// from `ground_gap` above the pose point (steps lower than that are driven over) up to the
/// body's height, against the obstacle voxels whose top is above the floor the UGV stands on (the
/// pose point's height): the floor and the layers under it are no obstacle.
struct UgvBody {
  Eigen::Vector3d size = Eigen::Vector3d(0.8, 0.6, 1.1);  ///< L x W x H above the pose point [m].
  double ground_gap = 0.1;  ///< The checked box starts this far above the pose point [m].

  /// The body of a robot configuration.
  static UgvBody Of(const UgvConfig& ugv);
  /// Edge lengths of the checked box: L x W x (H - ground_gap) [m].
  Eigen::Vector3d CheckedSize() const;
  /// Pose of the checked box's centre frame B in W for the UGV at p_WG with heading yaw_WG.
  Eigen::Isometry3d CheckedPose(const Eigen::Vector3d& p_WG, double yaw_WG) const;
  /// The region holding every voxel within `cap` [m] of the checked box at any heading, for the
  /// UGV anywhere in `pose_points`.
  Box Reach(const Box& pose_points, double cap) const;
};

/// Exact distance [m] from the checked body at (p_WG, yaw_WG) to the voxels of `voxels` above its
/// floor, 0 when they overlap, `cap` when none is nearer. `voxels` must cover
/// body.Reach({p_WG, p_WG}, cap).
double UgvBodyClearance(const VoxelIndex& voxels,
                        const UgvBody& body,
                        const Eigen::Vector3d& p_WG,
                        double yaw_WG,
                        double cap);

/// The same against `obstacles`, collecting the voxels near the pose first.
double UgvBodyClearance(const OccupancyMap& obstacles,
                        const UgvBody& body,
                        const Eigen::Vector3d& p_WG,
                        double yaw_WG,
                        double cap);

}  // namespace marsupial::maps
