// UgvBody: the checked box and its distance to the voxels above the floor, against FCL on a map
// that holds only those voxels.
#include "marsupial/maps/ugv_body.hpp"

#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/clearance.hpp"

namespace marsupial::maps {
namespace {

// 0.05 m voxels: a post and a low step, with or without the floor layer under z = 0.
OccupancyMap PostAndStep(bool with_floor) {
  std::vector<Eigen::Vector3d> voxels;
  if (with_floor) {
    for (double x = -1.975; x < 2.0; x += 0.05)
      for (double y = -1.975; y < 2.0; y += 0.05) voxels.emplace_back(x, y, -0.025);
  }
  for (double z = 0.025; z < 1.5; z += 0.05) voxels.emplace_back(0.925, 0.225, z);
  for (double y = -1.475; y < -0.8; y += 0.05) voxels.emplace_back(-0.625, y, 0.025);
  return OccupancyMap::FromVoxels(0.05, voxels);
}

TEST(UgvBody, CheckedBoxStartsAtTheGroundGap) {
  const UgvBody body{.size = {0.8, 0.6, 1.1}, .ground_gap = 0.1};
  EXPECT_TRUE(body.CheckedSize().isApprox(Eigen::Vector3d(0.8, 0.6, 1.0)));
  const Eigen::Isometry3d X_WB = body.CheckedPose({1.0, 2.0, 0.5}, 0.0);
  EXPECT_TRUE(X_WB.translation().isApprox(Eigen::Vector3d(1.0, 2.0, 1.1)));
}

TEST(UgvBody, ClearanceIgnoresTheFloorAndAgreesWithFclOnTheVoxelsAbove) {
  const OccupancyMap with_floor = PostAndStep(true);
  const OccupancyMap above_floor = PostAndStep(false);
  const CollisionChecker fcl(above_floor);
  const UgvBody body;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> xy(-1.0, 1.0);
  std::uniform_real_distribution<double> yaw(-3.2, 3.2);
  int near = 0;
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d p_WG(xy(rng), xy(rng), 0.0);
    const double heading = yaw(rng);
    const ShapeClearance expected =
        fcl.Box(body.CheckedPose(p_WG, heading), body.CheckedSize(), 0.6);
    const double d_fcl = expected.collides ? 0.0 : std::min(0.6, expected.distance);
    const double d = UgvBodyClearance(with_floor, body, p_WG, heading, 0.6);
    EXPECT_NEAR(d, d_fcl, 1e-6) << p_WG.transpose() << " yaw " << heading;
    if (d > 0.0 && d < 0.6) ++near;
  }
  EXPECT_GT(near, 20);
}

TEST(UgvBody, StepLowerThanTheGapIsDrivenOver) {
  const OccupancyMap map = PostAndStep(true);
  // Over the 0.05 m step the 0.1 m gap keeps the body 0.05 m above it; without the gap the body
  // meets it.
  EXPECT_NEAR(UgvBodyClearance(map, UgvBody{}, {-0.6, -1.1, 0.0}, 0.0, 0.3), 0.05, 1e-9);
  EXPECT_DOUBLE_EQ(UgvBodyClearance(map, UgvBody{.ground_gap = 0.0}, {-0.6, -1.1, 0.0}, 0.0, 0.3),
                   0.0);
}

}  // namespace
}  // namespace marsupial::maps
