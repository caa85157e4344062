// Tests of OccupancyMap: queries, unknown space, voxel traversal, saving, and the real maps.
#include "marsupial/maps/occupancy_map.hpp"

#include <random>
#include <set>
#include <tuple>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

#include "test_maps.hpp"

namespace marsupial::maps {
namespace {

TEST(OccupancyMap, QueriesTellOccupiedFreeAndUnknown) {
  const OccupancyMap map =
      OccupancyMap::FromVoxels(0.1, {{0.05, 0.05, 0.05}}, {{0.15, 0.05, 0.05}});
  EXPECT_EQ(map.Query({0.01, 0.09, 0.02}), OccupancyMap::Cell::kOccupied);
  EXPECT_EQ(map.Query({0.11, 0.01, 0.01}), OccupancyMap::Cell::kFree);
  EXPECT_EQ(map.Query({0.25, 0.05, 0.05}), OccupancyMap::Cell::kUnknown);
  EXPECT_EQ(map.Query({-0.05, 0.05, 0.05}), OccupancyMap::Cell::kUnknown);
  EXPECT_DOUBLE_EQ(map.resolution(), 0.1);
}

TEST(OccupancyMap, UnknownSpaceCountsAsOccupiedOnlyWhenAsked) {
  const std::vector<Eigen::Vector3d> occupied{{0.05, 0.05, 0.05}};
  const std::vector<Eigen::Vector3d> free{{0.15, 0.05, 0.05}};
  const OccupancyMap lenient = OccupancyMap::FromVoxels(0.1, occupied, free);
  const OccupancyMap strict =
      OccupancyMap::FromVoxels(0.1, occupied, free, {.unknown = UnknownSpace::kOccupied});
  const Eigen::Vector3d unknown(3.0, 3.0, 3.0);
  EXPECT_FALSE(lenient.IsOccupied(unknown));
  EXPECT_TRUE(strict.IsOccupied(unknown));
  EXPECT_TRUE(strict.IsOccupied({0.05, 0.05, 0.05}));
  EXPECT_FALSE(strict.IsOccupied({0.15, 0.05, 0.05}));
}

TEST(OccupancyMap, CoarseLeavesAreExpandedToFinestVoxels) {
  // A 2 x 2 x 2 block prunes into one leaf of edge 0.2 m.
  std::vector<Eigen::Vector3d> block;
  for (int i = 0; i < 8; ++i)
    block.emplace_back(0.05 + 0.1 * (i & 1), 0.05 + 0.1 * ((i >> 1) & 1), 0.05 + 0.1 * (i >> 2));
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, block);
  EXPECT_EQ(map.Info().occupied_leaves, 1u);
  std::set<std::tuple<long, long, long>> seen;
  map.ForEachOccupiedVoxel(
      Box{{-1, -1, -1}, {1, 1, 1}}, [&](const Eigen::Vector3d& c, double size) {
        EXPECT_DOUBLE_EQ(size, 0.1);
        seen.emplace(std::lround(c.x() * 100), std::lround(c.y() * 100), std::lround(c.z() * 100));
      });
  EXPECT_EQ(seen.size(), 8u);
  EXPECT_TRUE(seen.count({5, 15, 5}));
  // A box meeting only one of them.
  int count = 0;
  map.ForEachOccupiedVoxel(Box{{0.15, 0.15, 0.15}, {0.5, 0.5, 0.5}},
                           [&](const Eigen::Vector3d& c, double) {
                             EXPECT_NEAR(c.x(), 0.15, 1e-12);
                             ++count;
                           });
  EXPECT_EQ(count, 1);
}

TEST(OccupancyMap, InfoCountsLeavesAndBounds) {
  const OccupancyMap map = OccupancyMap::FromVoxels(
      0.1, {{0.05, 0.05, 0.05}, {1.05, -0.95, 0.45}}, {{0.55, 0.05, 0.05}});
  const MapInfo info = map.Info();
  EXPECT_EQ(info.occupied_leaves, 2u);
  EXPECT_EQ(info.free_leaves, 1u);
  EXPECT_TRUE(info.occupied_bounds.min.isApprox(Eigen::Vector3d(0.0, -1.0, 0.0)));
  EXPECT_TRUE(info.occupied_bounds.max.isApprox(Eigen::Vector3d(1.1, 0.1, 0.5)));
  EXPECT_NEAR(info.occupied_volume, 2e-3, 1e-12);
}

TEST(OccupancyMap, SaveThenLoadKeepsEveryVoxel) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  std::vector<Eigen::Vector3d> occupied;
  std::vector<Eigen::Vector3d> free;
  for (int i = 0; i < 300; ++i) occupied.emplace_back(u(rng), u(rng), u(rng));
  for (int i = 0; i < 300; ++i) free.emplace_back(u(rng), u(rng), u(rng));
  const OccupancyMap map = OccupancyMap::FromVoxels(0.05, occupied, free);
  const auto dir = test::ScratchDir("occupancy_map_save");
  map.Save(dir / "random.bt");
  const OccupancyMap back = OccupancyMap::Load(dir / "random.bt");
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d p(u(rng), u(rng), u(rng));
    EXPECT_EQ(back.Query(p), map.Query(p));
  }
  EXPECT_EQ(back.Info().occupied_leaves, map.Info().occupied_leaves);
}

TEST(OccupancyMap, EmptyRejectsBadResolution) {
  EXPECT_THROW(OccupancyMap::Empty(0.0), InputError);
  EXPECT_THROW(OccupancyMap::Empty(-1.0), InputError);
  EXPECT_NO_THROW(OccupancyMap::Empty(0.05));
}

struct RealMap {
  const char* name;
  std::size_t occupied_leaves;
  Eigen::Vector3d min;
  Eigen::Vector3d max;
};

// The table in the shared data's README.
TEST(OccupancyMap, RealMapsMatchTheirPublishedCountsAndBounds) {
  const std::vector<RealMap> maps{
      {"stage_1", 98273, {-15, -5, 0}, {5, 5, 9.3}},
      {"stage_2", 106562, {-7, -5, 0}, {7, 3, 4.65}},
      {"stage_3", 126445, {-9, -4, 0}, {11, 4, 6.05}},
      {"stage_4", 689603, {-15, -10, -1.05}, {15, 10, 10}},
      {"stage_5", 493523, {-15, -15, -0.1}, {15, 15, 5}},
      {"stage_6", 308200, {-12, -10, 0}, {12, 10, 6.05}},
      {"stage_7", 1155391, {-16, -20, 0}, {17, 10, 12.35}},
      {"teatro", 595031, {-11.3, -16.1, -0.75}, {38.85, 18, 10.2}},
  };
  if (!std::filesystem::exists(test::SharedMap("stage_1.bt"))) {
    GTEST_SKIP() << "shared maps absent at " << test::SharedMap("");
  }
  for (const RealMap& real : maps) {
    SCOPED_TRACE(real.name);
    const OccupancyMap map = OccupancyMap::Load(test::SharedMap(std::string(real.name) + ".bt"));
    const MapInfo info = map.Info();
    EXPECT_DOUBLE_EQ(info.resolution, 0.05);
    EXPECT_EQ(info.occupied_leaves, real.occupied_leaves);
    EXPECT_TRUE(info.occupied_bounds.min.isApprox(real.min, 1e-6) ||
                (info.occupied_bounds.min - real.min).norm() < 1e-6)
        << info.occupied_bounds.min.transpose();
    EXPECT_LT((info.occupied_bounds.max - real.max).norm(), 1e-6)
        << info.occupied_bounds.max.transpose();
  }
}

}  // namespace
}  // namespace marsupial::maps
