// Tests of DistanceField against brute-force distances to voxel cubes on small maps.
#include "marsupial/maps/distance_field.hpp"

#include <random>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

#include "test_maps.hpp"

namespace marsupial::maps {
namespace {

OccupancyMap RandomMap(double resolution, int voxels, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::Vector3d> occupied;
  for (int i = 0; i < voxels; ++i) occupied.emplace_back(u(rng), u(rng), u(rng));
  // A short wall, so that coarse leaves are present too.
  for (double y = -0.8; y < 0.8; y += resolution) {
    for (double z = -0.8; z < 0.0; z += resolution) occupied.emplace_back(0.6, y, z);
  }
  return OccupancyMap::FromVoxels(resolution, occupied);
}

TEST(DistanceField, NodesAreExactDistancesToVoxelSurfaces) {
  for (const std::uint64_t seed : {1u, 2u, 3u}) {
    const OccupancyMap map = RandomMap(0.1, 25, seed);
    const auto centres = test::OccupiedCentres(map);
    const DistanceField field =
        DistanceField::Build(map, Box{{-1.5, -1.5, -1.5}, {1.5, 1.5, 1.5}}, {.margin = 0.3});
    const Eigen::Vector3i n = field.dimensions();
    for (int k = 0; k < n.z(); k += 2) {
      for (int j = 0; j < n.y(); j += 2) {
        for (int i = 0; i < n.x(); i += 2) {
          const Eigen::Vector3d p = field.NodePosition(i, j, k);
          ASSERT_NEAR(field.NodeDistance(i, j, k), test::BruteDistance(p, centres, 0.1), 1e-5)
              << "seed " << seed << " node " << p.transpose();
        }
      }
    }
  }
}

TEST(DistanceField, InterpolationStaysWithinOneVoxelOfTheTruth) {
  const OccupancyMap map = RandomMap(0.05, 40, 11);
  const auto centres = test::OccupiedCentres(map);
  const DistanceField field = DistanceField::Build(map, Box{{-1, -1, -1}, {1, 1, 1}});
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  double worst = 0.0;
  for (int t = 0; t < 3000; ++t) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    worst = std::max(worst, std::abs(field.Distance(p) - test::BruteDistance(p, centres, 0.05)));
  }
  EXPECT_LT(worst, 0.05);
}

TEST(DistanceField, GradientMatchesFiniteDifferences) {
  const OccupancyMap map = RandomMap(0.1, 20, 4);
  const DistanceField field = DistanceField::Build(map, Box{{-1, -1, -1}, {1, 1, 1}});
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> u(-1.4, 1.4);  // some points outside the grid too
  const double h = 1e-6;
  for (int t = 0; t < 500; ++t) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    Eigen::Vector3d gradient;
    const double d = field.Distance(p, &gradient);
    EXPECT_DOUBLE_EQ(d, field.Distance(p));
    for (int a = 0; a < 3; ++a) {
      const Eigen::Vector3d e = Eigen::Vector3d::Unit(a) * h;
      const double numeric = (field.Distance(p + e) - field.Distance(p - e)) / (2 * h);
      EXPECT_NEAR(gradient[a], numeric, 1e-4) << p.transpose() << " axis " << a;
    }
  }
}

TEST(DistanceField, AwayFromObstaclesTheGradientPointsAway) {
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, {{0.05, 0.05, 0.05}});
  const DistanceField field = DistanceField::Build(map, Box{{-2, -2, -2}, {2, 2, 2}});
  Eigen::Vector3d gradient;
  const double d = field.Distance({1.05, 0.05, 0.05}, &gradient);
  EXPECT_NEAR(d, 0.95, 1e-6);
  EXPECT_NEAR(gradient.x(), 1.0, 1e-6);
  // On a node the interpolant's gradient is one-sided: (0.9513 - 0.95) / 0.1 across.
  EXPECT_NEAR(gradient.y(), 0.0, 0.02);
}

TEST(DistanceField, OutsideTheGridAddsTheDistanceToIt) {
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, {{0.05, 0.05, 0.05}});
  const DistanceField field =
      DistanceField::Build(map, Box{{-1, -1, -1}, {1, 1, 1}}, {.margin = 0.0});
  const Eigen::Vector3d edge = field.bounds().Clamp({5.0, 0.05, 0.05});
  const double at_edge = field.Distance(edge);
  EXPECT_NEAR(field.Distance({5.0, 0.05, 0.05}), at_edge + (5.0 - edge.x()), 1e-9);
  // Never the -1 of dynamicEDT3D, and still an upper bound of the truth.
  EXPECT_GE(field.Distance({5.0, 0.05, 0.05}), 4.9 - 1e-6);
}

TEST(DistanceField, MaxDistanceTruncates) {
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, {{0.05, 0.05, 0.05}});
  const DistanceField field =
      DistanceField::Build(map, Box{{-2, -2, -2}, {2, 2, 2}}, {.max_distance = 0.5});
  EXPECT_NEAR(field.Distance({1.5, 1.5, 1.5}), 0.5, 1e-6);
  EXPECT_NEAR(field.Distance({0.35, 0.05, 0.05}), 0.25, 1e-6);
  EXPECT_DOUBLE_EQ(field.max_distance(), 0.5);
}

TEST(DistanceField, UnknownSpaceAsOccupiedIsAnObstacle) {
  // Known free space only in a 1 m cube around the origin.
  std::vector<Eigen::Vector3d> free;
  for (double x = -0.45; x < 0.5; x += 0.1) {
    for (double y = -0.45; y < 0.5; y += 0.1) {
      for (double z = -0.45; z < 0.5; z += 0.1) free.emplace_back(x, y, z);
    }
  }
  const OccupancyMap lenient = OccupancyMap::FromVoxels(0.1, {{0.45, 0.45, 0.45}}, free);
  const OccupancyMap strict = OccupancyMap::FromVoxels(
      0.1, {{0.45, 0.45, 0.45}}, free, {.unknown = UnknownSpace::kOccupied});
  const Box box{{-1, -1, -1}, {1, 1, 1}};
  const DistanceField a = DistanceField::Build(lenient, box);
  const DistanceField b = DistanceField::Build(strict, box);
  const Eigen::Vector3d centre(-0.05, -0.05, -0.05);
  EXPECT_NEAR(a.Distance(centre), test::CubeDistance(centre, {0.45, 0.45, 0.45}, 0.1), 1e-6);
  EXPECT_NEAR(b.Distance(centre), 0.45, 1e-6);  // to the unknown shell at |x| = 0.5
  EXPECT_NEAR(b.Distance({0.8, 0.0, 0.0}), 0.0, 1e-6);
}

TEST(DistanceField, CoarserGridStaysWithinItsResolution) {
  const OccupancyMap map = RandomMap(0.05, 30, 21);
  const auto centres = test::OccupiedCentres(map);
  const DistanceField field =
      DistanceField::Build(map, Box{{-1, -1, -1}, {1, 1, 1}}, {.resolution = 0.12});
  EXPECT_DOUBLE_EQ(field.resolution(), 0.12);
  std::mt19937_64 rng(8);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int t = 0; t < 1000; ++t) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    const double truth = test::BruteDistance(p, centres, 0.05);
    // Obstacles are rounded out to whole grid cells: never more, at most ~1.5 cells less.
    EXPECT_LE(field.Distance(p), truth + 0.12 + 1e-9);
    EXPECT_GE(field.Distance(p), truth - 0.12 * 1.8);
  }
}

TEST(DistanceField, OptionsValidate) {
  EXPECT_NO_THROW(DistanceFieldOptions{}.Validate());
  EXPECT_THROW((DistanceFieldOptions{.margin = -1}.Validate()), InputError);
  EXPECT_THROW((DistanceFieldOptions{.max_distance = 0}.Validate()), InputError);
  EXPECT_THROW((DistanceFieldOptions{.resolution = -0.1}.Validate()), InputError);
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, {{0.05, 0.05, 0.05}});
  EXPECT_THROW(DistanceField::Build(map, Box{{1, 1, 1}, {0, 0, 0}}), InputError);
}

}  // namespace
}  // namespace marsupial::maps
