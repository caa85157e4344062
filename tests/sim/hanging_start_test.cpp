// The simulator's start shape for an airborne UAV: the static catenary and its pull.
#include "marsupial/sim/hanging_start.hpp"

#include <cmath>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/tether_config.hpp"

namespace marsupial::sim {
namespace {

TetherLayout Layout(int elements, double element_length) {
  TetherConfig tether;
  tether.initial_free_elements = elements;
  tether.initial_free_element_length = element_length;
  tether.coiled_elements = 0;
  return MakeTetherLayout(tether);
}

TEST(CatenaryStart, JointsLieOnTheCatenaryOneElementApart) {
  const TetherLayout layout = Layout(100, 0.15);
  const Eigen::Vector3d p_WO(0.0, 0.0, 1.25);
  const Eigen::Vector3d p_WA(6.0, 3.0, 9.0);
  const double length = 13.0;
  const auto start = CatenaryStart(layout, 0.01 / 0.15, p_WA, p_WO, length, std::nullopt);
  ASSERT_TRUE(start.has_value());
  const auto& p = start->p_W_joints;
  ASSERT_EQ(static_cast<int>(p.size()), layout.LastHangingJoint(length) + 2);
  EXPECT_LE((p.front() - p_WA).norm(), 1e-9);
  EXPECT_LE((p.back() - p_WO).norm(), 1e-12);
  double chords = 0.0;
  for (std::size_t k = 1; k + 1 < p.size(); ++k) {
    const double chord = (p[k] - p[k - 1]).norm();
    EXPECT_NEAR(chord, 0.15, 1e-12);
    chords += chord;
  }
  const double last = (p.back() - p[p.size() - 2]).norm();
  EXPECT_GT(last, 0.0);
  chords += last;
  EXPECT_LE(chords, length);
  EXPECT_GE(chords, length - 1e-3);
  // All in the vertical plane through both ends.
  const Eigen::Vector3d normal = (p_WA - p_WO).cross(Eigen::Vector3d::UnitZ()).normalized();
  for (const auto& q : p) EXPECT_NEAR((q - p_WO).dot(normal), 0.0, 1e-9);
}

TEST(CatenaryStart, PullIsTheTensionAlongTheTetherAtTheUav) {
  const TetherLayout layout = Layout(100, 0.15);
  const Eigen::Vector3d p_WO(0.0, 0.0, 1.25);
  const Eigen::Vector3d p_WA(8.0, 0.0, 9.25);
  const double length = 1.2 * (p_WA - p_WO).norm();
  const double density = 0.01 / 0.15;
  const auto start = CatenaryStart(layout, density, p_WA, p_WO, length, std::nullopt);
  ASSERT_TRUE(start.has_value());
  catenary::CatenaryProblem problem;
  problem.p_WO = p_WO;
  problem.p_WA = p_WA;
  problem.length = length;
  problem.weight_per_length = density * kGravity;
  const catenary::Catenary curve = catenary::SolveCatenary(problem);
  const Eigen::Vector3d f = start->f_W_uav;
  EXPECT_NEAR(f.norm(), curve.tension_A, 1e-9 * curve.tension_A);
  // The end holds the weight of the tether beyond the lowest point; the horizontal part pulls
  // towards the outlet with the catenary's horizontal tension H = w a.
  EXPECT_LT(f.z(), 0.0);
  EXPECT_LT(f.x(), 0.0);
  EXPECT_NEAR(std::abs(f.x()), density * kGravity * curve.a, 1e-4 * curve.tension_A);
  EXPECT_NEAR(f.y(), 0.0, 1e-12);
}

TEST(CatenaryStart, LiesOnTheGroundAndRefusesTautOrFoldedTethers) {
  const TetherLayout layout = Layout(200, 0.15);
  const double density = 0.01 / 0.15;
  const Eigen::Vector3d p_WO(0.0, 0.0, 1.25);
  const Eigen::Vector3d p_WA(10.0, 0.0, 6.25);
  const auto start = CatenaryStart(layout, density, p_WA, p_WO, 14.0, 0.0);
  ASSERT_TRUE(start.has_value());
  int on_ground = 0;
  for (const auto& q : start->p_W_joints) {
    EXPECT_GE(q.z(), -1e-9);
    if (q.z() < 1e-9) ++on_ground;
  }
  EXPECT_GT(on_ground, 10);  // 2.9 m lie on the ground.
  EXPECT_FALSE(CatenaryStart(layout, density, p_WA, p_WO, (p_WA - p_WO).norm(), 0.0).has_value());
  // 25 m over 5 m: the lying part would fold back under the hanging one.
  const Eigen::Vector3d near(5.0, 0.0, 6.25);
  EXPECT_FALSE(CatenaryStart(layout, density, near, p_WO, 25.0, 0.0).has_value());
}

}  // namespace
}  // namespace marsupial::sim
