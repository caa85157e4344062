// Tests of which cubes and which ground an exact chain's elements touch.
#include "exact/chain_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/sim/exact_chain.hpp"
#include "marsupial/sim/model.hpp"

#include "contact_geometry.hpp"

namespace marsupial::sim {
namespace {

using Eigen::Vector3d;

// A chain lying along a gentle wave over z = 0 at heights `lift` [m] above resting on it, its
// joints off the cubes' grid.
ExactChain WavyChain(const TetherConfig& tether, double lift) {
  std::vector<Vector3d> joints;
  for (int j = 0; j <= 40; ++j) {
    const double x = 0.013 + 0.149 * j;
    joints.emplace_back(
        x, 0.3 * std::sin(0.7 * x) + 0.017, tether.radius + lift * (1.0 + std::cos(1.3 * x)));
  }
  return ExactChain(ExactChainParamsFrom(tether), joints);
}

Box FloorWorkspace() {
  Box workspace;
  workspace.min = Vector3d(-0.5, -1.0, -0.5);
  workspace.max = Vector3d(6.5, 1.0, 1.0);
  return workspace;
}

// On a flat floor of voxels each element has one contact, its joint's, the same as the ground
// plane's at the floor's top (the plane's is a height difference, the cubes' a closest point).
TEST(ChainContacts, OnAFlatVoxelFloorEachJointHasTheGroundPlanesContact) {
  const TetherConfig tether;
  const maps::World floor = maps::MakeFlatWorld(FloorWorkspace(), 0.05);
  const ContactGeometry voxels(MakeModel(RobotConfig{}, tether, SimConfig{}, &floor));
  const ContactGeometry plane(MakeModel(RobotConfig{}, tether, SimConfig{}, nullptr));
  ASSERT_TRUE(voxels.has_map());
  ASSERT_TRUE(plane.plane_z().has_value());
  const double margin = 0.02;
  for (const double lift : {0.0, 0.004, 0.012}) {
    const ExactChain chain = WavyChain(tether, lift);
    std::vector<ElementContactCache> caches;
    std::vector<ChainContact> on_voxels;
    std::vector<ChainContact> on_plane;
    FindChainContacts(chain, voxels, tether.radius, margin, &caches, &on_voxels);
    FindChainContacts(chain, plane, tether.radius, margin, &caches, &on_plane);
    ASSERT_FALSE(on_plane.empty());
    ASSERT_EQ(on_voxels.size(), on_plane.size()) << "lift " << lift;
    for (std::size_t c = 0; c < on_plane.size(); ++c) {
      EXPECT_EQ(on_voxels[c].element_from_b, on_plane[c].element_from_b);
      EXPECT_DOUBLE_EQ(on_voxels[c].s, on_plane[c].s);
      EXPECT_NEAR((on_voxels[c].n_W - on_plane[c].n_W).norm(), 0.0, 1e-12);
      EXPECT_NEAR(on_voxels[c].distance, on_plane[c].distance, 1e-12);
    }
  }
}

// The caches kept over a moving chain give the contacts that empty caches give; a chain
// started inside the cubes is pushed out whole.
TEST(ChainContacts, CachedCubesGiveTheContactsOfAFreshSearch) {
  TetherConfig tether;
  std::vector<Vector3d> cubes;
  for (int ix = -10; ix < 130; ++ix) {
    for (int iy = -20; iy < 20; ++iy)
      cubes.emplace_back((ix + 0.5) * 0.05, (iy + 0.5) * 0.05, -0.025);
  }
  // A step the tether starts 4 cm inside of, and a post, on the floor.
  for (int ix = 40; ix < 60; ++ix) {
    for (int iy = -20; iy < 20; ++iy)
      cubes.emplace_back((ix + 0.5) * 0.05, (iy + 0.5) * 0.05, 0.025);
  }
  for (int iz = 0; iz < 6; ++iz) cubes.emplace_back(3.525, 0.025, 0.025 + 0.05 * iz);
  const maps::World world = maps::MakeWorld(
      maps::OccupancyMap::FromVoxels(0.05, cubes), std::nullopt, std::nullopt, FloorWorkspace());
  const ContactGeometry geometry(MakeModel(RobotConfig{}, tether, SimConfig{}, &world));
  ExactChain chain = WavyChain(tether, 0.03);
  std::vector<ElementContactCache> kept;
  ChainEnd a;
  a.p_W = chain.JointPosition(0);
  ChainEnd b;
  b.p_W = chain.JointPosition(chain.size());
  // A 0.5 kg end pushed into the slack and sideways.
  const double mass_b = 0.5;
  b.mobility = Eigen::Matrix3d::Identity() / mass_b;
  b.a_W = Vector3d(-3.0, 2.0, 0.0);
  int total = 0;
  double deepest = 0.0;  // In the last 0.5 s [m].
  for (int step = 0; step < 200; ++step) {
    std::vector<ChainContact> cached;
    FindChainContacts(chain, geometry, tether.radius, 0.02, &kept, &cached);
    for (const ChainContact& c : cached) {
      if (step >= 100) deepest = std::min(deepest, c.distance);
    }
    if (step % 10 == 0) {
      std::vector<ElementContactCache> empty;
      std::vector<ChainContact> fresh;
      FindChainContacts(chain, geometry, tether.radius, 0.02, &empty, &fresh);
      ASSERT_EQ(cached.size(), fresh.size()) << "step " << step;
      for (std::size_t c = 0; c < fresh.size(); ++c) {
        EXPECT_EQ(cached[c].element_from_b, fresh[c].element_from_b);
        EXPECT_EQ(cached[c].s, fresh[c].s);
        EXPECT_EQ(cached[c].n_W, fresh[c].n_W);
        EXPECT_EQ(cached[c].distance, fresh[c].distance);
      }
      total += static_cast<int>(fresh.size());
    }
    const ChainStepResult result = chain.Step(0.005, a, b, 0.0, cached, tether.friction);
    ASSERT_EQ(result.status, ChainStepStatus::kOk) << "step " << step;
    b.v_W += 0.005 * (b.a_W + result.f_W_b / mass_b);
    b.p_W += 0.005 * b.v_W;
  }
  EXPECT_GT(total, 200);
  EXPECT_GT(deepest, -2e-3);
}

// An element lying across two cubes is held at both (two supports far apart along it); raised
// at one end by more than a millimetre, only at the nearer.
TEST(ChainContacts, AnElementAcrossTwoCubesIsHeldAtBothUnlessOneIsClearlyNearer) {
  const TetherConfig tether;
  const std::vector<Vector3d> cubes = {Vector3d(-0.125, 0.025, 0.025),
                                       Vector3d(0.125, 0.025, 0.025)};
  Box workspace;
  workspace.min = Vector3d(-1.0, -1.0, -0.5);
  workspace.max = Vector3d(1.0, 1.0, 1.0);
  const maps::World world = maps::MakeWorld(
      maps::OccupancyMap::FromVoxels(0.05, cubes), std::nullopt, std::nullopt, workspace);
  const ContactGeometry geometry(MakeModel(RobotConfig{}, tether, SimConfig{}, &world));
  const double top = 0.05 + tether.radius;  // Axis height resting on the cubes [m].
  for (const double raised : {0.0, 0.003}) {
    // The middle element of three spans both cubes; its end at +x is `raised` higher.
    const std::vector<Vector3d> joints = {Vector3d(-0.75, 0.025, top + 0.001),
                                          Vector3d(-0.25, 0.025, top + 0.001),
                                          Vector3d(0.25, 0.025, top + 0.001 + raised),
                                          Vector3d(0.75, 0.025, top + 0.001 + raised)};
    const ExactChain chain(ExactChainParamsFrom(tether), joints);
    std::vector<ElementContactCache> caches;
    std::vector<ChainContact> contacts;
    FindChainContacts(chain, geometry, tether.radius, 0.02, &caches, &contacts);
    std::vector<double> along;  // Of the middle element's contacts, from its centre along +x [m].
    for (const ChainContact& c : contacts) {
      ASSERT_EQ(c.element_from_b, 1) << "raised " << raised;
      // Square to the axis, which rises `raised` over the element's 0.5 m.
      EXPECT_NEAR((c.n_W - Vector3d(-raised, 0.0, 0.5).normalized()).norm(), 0.0, 1e-9);
      along.push_back(c.s * (chain.axis(1).x() > 0.0 ? 1.0 : -1.0));
    }
    std::sort(along.begin(), along.end());
    if (raised == 0.0) {
      ASSERT_EQ(along.size(), 2u);
      EXPECT_NEAR(along[0], -0.125, 0.026);
      EXPECT_NEAR(along[1], 0.125, 0.026);
    } else {
      ASSERT_EQ(along.size(), 1u);
      EXPECT_NEAR(along[0], -0.125, 0.026);
    }
  }
}

}  // namespace
}  // namespace marsupial::sim
