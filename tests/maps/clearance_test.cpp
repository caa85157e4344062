// Tests of clearance queries: exact cube distances against sampling, FCL against exact distances.
#include "marsupial/maps/clearance.hpp"

#include <random>

#include <gtest/gtest.h>

#include "test_maps.hpp"

namespace marsupial::maps {
namespace {

OccupancyMap Scatter(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> occupied;
  for (int i = 0; i < 30; ++i) occupied.emplace_back(u(rng), u(rng), u(rng));
  for (int i = 0; i < 8; ++i)
    occupied.emplace_back(0.05 + 0.1 * (i & 1), 0.05 + 0.1 * ((i >> 1) & 1), 0.05 + 0.1 * (i >> 2));
  return OccupancyMap::FromVoxels(0.1, occupied);
}

TEST(Clearance, PointClearanceIsTheExactCubeDistance) {
  const OccupancyMap map = Scatter(1);
  const auto centres = test::OccupiedCentres(map);
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int t = 0; t < 500; ++t) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double truth = test::BruteDistance(p, centres, 0.1);
    EXPECT_NEAR(ExactPointClearance(map, p, 10.0), truth, 1e-12);
    EXPECT_NEAR(ExactPointClearance(map, p, 0.2), std::min(truth, 0.2), 1e-12);
  }
}

TEST(Clearance, SegmentClearanceIsTheMinimumOverTheSegment) {
  const OccupancyMap map = Scatter(3);
  const auto centres = test::OccupiedCentres(map);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int t = 0; t < 100; ++t) {
    const Eigen::Vector3d a(u(rng), u(rng), u(rng));
    const Eigen::Vector3d b = a + 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    double sampled = std::numeric_limits<double>::infinity();
    for (int s = 0; s <= 2000; ++s) {
      sampled = std::min(sampled, test::BruteDistance(a + (b - a) * (s / 2000.0), centres, 0.1));
    }
    const double exact = ExactSegmentClearance(map, a, b, 10.0);
    EXPECT_LE(exact, sampled + 1e-12);
    EXPECT_GE(exact, sampled - (b - a).norm() / 2000.0);
  }
}

TEST(Clearance, PolylineClearanceFindsTheClosestPart) {
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, {{1.05, 0.55, 0.05}});
  const std::vector<Eigen::Vector3d> line{{0, 0, 0.05}, {1, 0, 0.05}, {2, 0, 0.05}};
  const PolylineClearance exact = ExactPolylineClearance(map, line, 5.0);
  EXPECT_NEAR(exact.distance, 0.5, 1e-12);
  EXPECT_NEAR(exact.point.x(), 1.0, 1.0 / 64 + 1e-9);
  const DistanceField field = DistanceField::Build(map, Box{{-1, -1, -1}, {3, 1, 1}});
  const PolylineClearance sampled = FieldPolylineClearance(field, line);
  EXPECT_EQ(sampled.index, 1u);
  EXPECT_NEAR(sampled.distance, 0.5, 0.05);
}

TEST(Clearance, FclSphereAndCapsuleAgreeWithExactDistances) {
  const OccupancyMap map = Scatter(5);
  const CollisionChecker checker(map);
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1.5, 1.5);
  for (int t = 0; t < 200; ++t) {
    const Eigen::Vector3d c(u(rng), u(rng), u(rng));
    const double radius = 0.1;
    const double exact = ExactPointClearance(map, c, 10.0) - radius;
    const ShapeClearance sphere = checker.Sphere(c, radius, 10.0);
    if (exact < -1e-9) {
      EXPECT_TRUE(sphere.collides) << c.transpose();
    } else if (exact > 1e-6) {
      EXPECT_FALSE(sphere.collides) << c.transpose();
      EXPECT_NEAR(sphere.distance, exact, 1e-4) << c.transpose();
    }
    const Eigen::Vector3d d = c + 0.4 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    const double capsule_exact = ExactSegmentClearance(map, c, d, 10.0) - 0.05;
    const ShapeClearance capsule = checker.Capsule(c, d, 0.05, 10.0);
    if (capsule_exact < -1e-9) {
      EXPECT_TRUE(capsule.collides);
    } else if (capsule_exact > 1e-6) {
      EXPECT_FALSE(capsule.collides);
      EXPECT_NEAR(capsule.distance, capsule_exact, 1e-4);
    }
  }
}

TEST(Clearance, FclBoxFootprintSeesTheCornerOfAYawedBox) {
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, {{0.85, 0.05, 0.05}});
  const CollisionChecker checker(map);
  // A 1 x 0.4 x 0.4 box at the origin: its end is 0.3 m from the voxel's face at x = 0.8.
  Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
  const ShapeClearance straight = checker.Box(X_WB, {1.0, 0.4, 0.4}, 5.0);
  EXPECT_FALSE(straight.collides);
  EXPECT_NEAR(straight.distance, 0.3, 1e-4);
  // Grown to 1.8 m long it reaches into the voxel.
  EXPECT_TRUE(checker.Box(X_WB, {1.8, 0.4, 0.4}, 5.0).collides);
  // Yawed by 90 degrees it is far again.
  X_WB.linear() = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const ShapeClearance yawed = checker.Box(X_WB, {1.8, 0.4, 0.4}, 5.0);
  EXPECT_FALSE(yawed.collides);
  EXPECT_NEAR(yawed.distance, 0.6, 1e-4);
}

TEST(Clearance, AnEmptyMapNeverCollides) {
  const OccupancyMap empty = OccupancyMap::Empty(0.1);
  const CollisionChecker checker(empty);
  const ShapeClearance s = checker.Sphere({0, 0, 0}, 1.0, 3.0);
  EXPECT_FALSE(s.collides);
  EXPECT_DOUBLE_EQ(s.distance, 3.0);
  EXPECT_DOUBLE_EQ(ExactPointClearance(empty, {0, 0, 0}, 3.0), 3.0);
}

}  // namespace
}  // namespace marsupial::maps
