// Tests of Ground: derived and traversability surfaces, levels and sampling.
#include "marsupial/maps/drivable_ground.hpp"

#include <random>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

#include "test_maps.hpp"

namespace marsupial::maps {
namespace {

TEST(Ground, DerivedGroundIsTheFloorNotThePillarTop) {
  const OccupancyMap map = test::FloorWithPillarAndTable();
  const Ground ground = Ground::Derive(map, {.ugv_height = 0.4, .max_step = 0.1});
  EXPECT_EQ(ground.source(), GroundSource::kDerived);
  ASSERT_TRUE(ground.HeightAt(0.0, 0.0).has_value());
  EXPECT_NEAR(*ground.HeightAt(0.0, 0.0), 0.0, 1e-6);
  // The pillar's top has headroom but is not connected to the floor.
  EXPECT_FALSE(ground.IsDrivable(0.55, 0.55));
  // Under the table there is 0.2 m: not enough; the table top is an island.
  EXPECT_FALSE(ground.IsDrivable(-0.55, -0.55));
  EXPECT_FALSE(ground.IsDrivable(3.0, 0.0));
  EXPECT_EQ(ground.cell_count(), 400u - 2u);
}

TEST(Ground, LowHeadroomAllowsUnderTheTable) {
  const Ground ground = Ground::Derive(test::FloorWithPillarAndTable(), {.ugv_height = 0.15});
  EXPECT_NEAR(*ground.HeightAt(-0.55, -0.55), 0.0, 1e-6);
}

TEST(Ground, TraversabilityMapKeepsEveryLevel) {
  // A floor at z = 0 and a bridge deck at z = 2 over part of it.
  std::vector<Eigen::Vector3d> occupied;
  for (double x = -0.95; x < 1.0; x += 0.1) {
    occupied.emplace_back(x, 0.05, -0.05);
    if (x > 0.0) occupied.emplace_back(x, 0.05, 1.95);
  }
  const Ground ground = Ground::FromTraversabilityMap(OccupancyMap::FromVoxels(0.1, occupied));
  EXPECT_EQ(ground.source(), GroundSource::kTraversabilityMap);
  EXPECT_NEAR(*ground.HeightAt(0.55, 0.05), 2.0, 1e-6);
  EXPECT_NEAR(*ground.HeightBelow(0.55, 0.05, 0.0), 0.0, 1e-6);
  EXPECT_NEAR(*ground.HeightBelow(0.55, 0.05, 1.95), 2.0, 1e-6);
  EXPECT_NEAR(*ground.HeightAt(-0.55, 0.05), 0.0, 1e-6);
  EXPECT_FALSE(ground.HeightBelow(0.55, 0.05, -1.0).has_value());
  EXPECT_NEAR(*ground.LowestAt(0.55, 0.05), 0.0, 1e-6);
  EXPECT_FALSE(ground.LowestAt(5.0, 5.0).has_value());
  EXPECT_EQ(ground.cell_count(), 30u);  // 20 floor cells, 10 deck cells
}

TEST(Ground, SamplesLieOnTheSurface) {
  const Ground ground = Ground::Derive(test::FloorWithPillarAndTable(), {.ugv_height = 0.4});
  std::mt19937_64 rng(42);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::Vector3d p = ground.SampleDrivable(rng);
    ASSERT_TRUE(ground.IsDrivable(p.x(), p.y())) << p.transpose();
    EXPECT_NEAR(*ground.HeightAt(p.x(), p.y()), p.z(), 1e-9);
  }
}

// Two voxels at opposite corners of a wide octree span about 6e4 x 6e4 columns: the ground must
// be found without a grid over all of them (which would take gigabytes).
TEST(Ground, VoxelsFarApartNeedNoGridBetweenThem) {
  const Eigen::Vector3d low(-3000.05, -3000.05, -0.05);
  const Eigen::Vector3d high(2999.95, 2999.95, 0.95);
  const OccupancyMap map = OccupancyMap::FromVoxels(0.1, {low, high});
  const Ground derived = Ground::Derive(map);
  ASSERT_EQ(derived.cell_count(), 1u);  // two regions of one cell: the first is kept
  const Ground traversable = Ground::FromTraversabilityMap(map);
  ASSERT_EQ(traversable.cell_count(), 2u);
  EXPECT_NEAR(traversable.HeightAt(low.x(), low.y()).value(), 0.0, 1e-6);
  EXPECT_NEAR(traversable.HeightAt(high.x(), high.y()).value(), 1.0, 1e-6);
  EXPECT_FALSE(traversable.HeightAt(0.0, 0.0).has_value());
  EXPECT_FALSE(traversable.HeightAt(low.x() + 0.1, low.y()).has_value());
  EXPECT_TRUE(derived.IsDrivable(low.x(), low.y()) != derived.IsDrivable(high.x(), high.y()));
}

TEST(Ground, OptionsValidate) {
  EXPECT_NO_THROW(GroundOptions{}.Validate());
  EXPECT_THROW((GroundOptions{.ugv_height = 0}.Validate()), InputError);
  EXPECT_THROW((GroundOptions{.max_step = -1}.Validate()), InputError);
}

TEST(Ground, RealMapsHaveGroundUnderTheirStarts) {
  if (!std::filesystem::exists(test::SharedMap("teatro.bt"))) {
    GTEST_SKIP() << "shared maps absent at " << test::SharedMap("");
  }
  // teatro has no traversability companion: derived. teatro_wall test_1 starts at (-2.2, -7).
  const Ground teatro = Ground::Derive(OccupancyMap::Load(test::SharedMap("teatro.bt")));
  ASSERT_TRUE(teatro.HeightAt(-2.2, -7.0).has_value());
  EXPECT_NEAR(*teatro.HeightAt(-2.2, -7.0), -0.22, 0.2);
  // stage_1 test_1 starts at the origin, on the ground at z = 0.
  const Ground stage1 = Ground::FromTraversabilityMap(
      OccupancyMap::Load(test::SharedMap("stage_1_traversability.bt")));
  ASSERT_TRUE(stage1.HeightAt(0.0, 0.0).has_value());
  EXPECT_NEAR(*stage1.HeightAt(0.0, 0.0), 0.0, 0.11);
}

}  // namespace
}  // namespace marsupial::maps
