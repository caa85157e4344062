// UgvBody: the checked box and its exact distance to the obstacle voxels above the floor.
#include "marsupial/maps/ugv_body.hpp"

#include <algorithm>

namespace marsupial::maps {

UgvBody UgvBody::Of(const UgvConfig& ugv) { return {.size = ugv.body_size}; }

Eigen::Vector3d UgvBody::CheckedSize() const {
  return {size.x(), size.y(), std::max(size.z() - ground_gap, 1e-3)};
}

Eigen::Isometry3d UgvBody::CheckedPose(const Eigen::Vector3d& p_WG, double yaw_WG) const {
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  X_WB.linear() = Eigen::AngleAxisd(yaw_WG, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  X_WB.translation() = p_WG + Eigen::Vector3d(0.0, 0.0, ground_gap + 0.5 * CheckedSize().z());
  return X_WB;
}

Box UgvBody::Reach(const Box& pose_points, double cap) const {
  const double radius = 0.5 * size.head<2>().norm() + cap + 0.1;
  const Eigen::Vector3d low(radius, radius, cap + 0.1);
  const Eigen::Vector3d high(radius, radius, std::max(size.z(), ground_gap) + cap + 0.1);
  return {pose_points.min - low, pose_points.max + high};
}

double UgvBodyClearance(const VoxelIndex& voxels,
                        const UgvBody& body,
                        const Eigen::Vector3d& p_WG,
                        double yaw_WG,
                        double cap) {
  return voxels.UprightBoxClearance(
      body.CheckedPose(p_WG, yaw_WG).translation(), yaw_WG, body.CheckedSize(), cap, p_WG.z());
}

double UgvBodyClearance(const OccupancyMap& obstacles,
                        const UgvBody& body,
                        const Eigen::Vector3d& p_WG,
                        double yaw_WG,
                        double cap) {
  const VoxelIndex voxels(obstacles, body.Reach({p_WG, p_WG}, cap));
  return UgvBodyClearance(voxels, body, p_WG, yaw_WG, cap);
}

}  // namespace marsupial::maps
