// VoxelIndex: exact upright-box distances against FCL's box-octree distance on small maps.
#include "marsupial/maps/voxel_index.hpp"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/clearance.hpp"

namespace marsupial::maps {
namespace {

// A few blocks of 0.05 m voxels: a wall, a post and a beam overhead.
OccupancyMap Blocks() {
  std::vector<Eigen::Vector3d> voxels;
  for (double x = 1.025; x < 1.2; x += 0.05)
    for (double y = -1.475; y < 1.5; y += 0.05)
      for (double z = 0.025; z < 1.5; z += 0.05) voxels.emplace_back(x, y, z);
  for (double z = 0.025; z < 1.0; z += 0.05) voxels.emplace_back(-0.725, 0.325, z);
  for (double x = -1.475; x < 0.5; x += 0.05) voxels.emplace_back(x, -0.525, 1.725);
  return OccupancyMap::FromVoxels(0.05, voxels);
}

TEST(VoxelIndex, UprightBoxDistanceAgreesWithFcl) {
  const OccupancyMap map = Blocks();
  const maps::CollisionChecker fcl(map);
  const VoxelIndex index(map, {Eigen::Vector3d(-3, -3, -1), Eigen::Vector3d(3, 3, 3)});
  EXPECT_GT(index.voxel_count(), 1000u);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> xy(-1.2, 1.2);
  std::uniform_real_distribution<double> z(0.3, 1.4);
  std::uniform_real_distribution<double> yaw(-3.2, 3.2);
  const Eigen::Vector3d size(0.8, 0.6, 1.0);
  int near = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d centre(xy(rng), xy(rng), z(rng));
    const double heading = yaw(rng);
    Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
    X_WB.linear() = Eigen::AngleAxisd(heading, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    X_WB.translation() = centre;
    const maps::ShapeClearance expected = fcl.Box(X_WB, size, 0.8);
    const double d_fcl = expected.collides ? 0.0 : std::min(0.8, expected.distance);
    const double d = index.UprightBoxClearance(centre, heading, size, 0.8);
    EXPECT_NEAR(d, d_fcl, 1e-6) << "centre " << centre.transpose() << " yaw " << heading;
    if (d > 0.0 && d < 0.8) ++near;
  }
  EXPECT_GT(near, 30);  // the sweep exercises real distances, not only caps and overlaps
}

TEST(VoxelIndex, ReportsTheCapWhenNothingIsNear) {
  const OccupancyMap map = Blocks();
  const VoxelIndex index(map, {Eigen::Vector3d(-3, -3, -1), Eigen::Vector3d(3, 3, 3)});
  EXPECT_DOUBLE_EQ(index.UprightBoxClearance({-2.5, 2.5, 0.6}, 0.3, {0.8, 0.6, 1.0}, 0.5), 0.5);
}

}  // namespace
}  // namespace marsupial::maps
