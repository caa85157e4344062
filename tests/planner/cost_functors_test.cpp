// ceres::GradientChecker on every residual of the trajectory optimiser.
#include "cost_functors.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

#include <ceres/gradient_checker.h>
#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"

namespace marsupial::planner {
namespace {

// A wall at x in [1, 1.2], y in [-1, 1], z in [0, 2] (0.1 m voxels).
maps::OccupancyMap Wall() {
  std::vector<Eigen::Vector3d> occupied;
  for (double x = 1.05; x < 1.2; x += 0.1) {
    for (double y = -0.95; y < 1.0; y += 0.1) {
      for (double z = 0.05; z < 2.0; z += 0.1) occupied.emplace_back(x, y, z);
    }
  }
  return maps::OccupancyMap::FromVoxels(0.1, occupied);
}

class CostFunctors : public ::testing::Test {
 protected:
  CostFunctors()
      : map_(Wall()),
        field_(maps::DistanceField::Build(
            map_, {Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(3, 2, 3)})) {}

  // Probes `cost` at `blocks` against central differences.
  static void ExpectGradientsMatch(const ceres::CostFunction& cost,
                                   std::vector<std::vector<double>> blocks,
                                   double precision = 1e-6) {
    // GradientChecker differentiates by Ridders' method; its first step must stay inside one
    // cell of the trilinear field.
    ceres::NumericDiffOptions numeric;
    numeric.ridders_relative_initial_step_size = 1e-4;
    const ceres::GradientChecker checker(
        &cost, static_cast<const std::vector<const ceres::Manifold*>*>(nullptr), numeric);
    std::vector<double*> pointers;
    for (auto& b : blocks) pointers.push_back(b.data());
    ceres::GradientChecker::ProbeResults results;
    EXPECT_TRUE(checker.Probe(pointers.data(), precision, &results)) << results.error_log;
    // Not all-zero Jacobians: the probe point exercises the residual.
    double total = 0.0;
    for (const auto& j : results.jacobians) total += j.norm();
    EXPECT_GT(total, 1e-6);
  }

  maps::OccupancyMap map_;
  maps::DistanceField field_;
};

TEST_F(CostFunctors, FieldDistanceCostMatchesCentralDifferences) {
  const FieldDistanceCost cost(field_);
  ExpectGradientsMatch(cost, {{0.3123, 0.2171, 1.0137}});
}

TEST_F(CostFunctors, SpacingResidual) {
  const ceres::AutoDiffCostFunction<SpacingResidual<3>, 1, 3, 3> cost(
      new SpacingResidual<3>{.target = 0.5, .weight = 2.0});
  ExpectGradientsMatch(cost, {{0.1, 0.2, 0.3}, {0.7, -0.1, 0.9}});
}

TEST_F(CostFunctors, SmoothnessResidual) {
  const ceres::AutoDiffCostFunction<SmoothnessResidual<2>, 2, 2, 2, 2> cost(
      new SmoothnessResidual<2>{.weight = 1.5});
  ExpectGradientsMatch(cost, {{0.0, 0.0}, {1.0, 0.3}, {2.0, -0.2}});
}

TEST_F(CostFunctors, PointClearanceResidual) {
  const ceres::AutoDiffCostFunction<PointClearanceResidual, 1, 3> cost(
      new PointClearanceResidual(field_, 1.5, 10.0));
  ExpectGradientsMatch(cost, {{0.3123, 0.2171, 1.0137}});
}

TEST_F(CostFunctors, PointClearanceResidualAtTheMidpoint) {
  const ceres::AutoDiffCostFunction<PointClearanceResidual, 1, 3, 3> cost(
      new PointClearanceResidual(field_, 1.5, 10.0));
  ExpectGradientsMatch(cost, {{0.1123, 0.2171, 1.0137}, {0.5123, 0.2171, 1.2137}});
}

TEST_F(CostFunctors, UgvClearanceResidual) {
  const std::unique_ptr<ceres::CostFunction> cost(
      MakeUgvClearanceCost(new UgvClearanceResidual(field_,
                                                    BodySurfacePoints(0.8, 0.6, 0.1, 1.1, 0.3, 0.2),
                                                    0.0137,
                                                    std::vector<double>(94, 1.05),
                                                    10.0)));
  EXPECT_EQ(cost->num_residuals(), 94);
  ExpectGradientsMatch(*cost, {{0.2123, 0.3171}});
}

TEST(BodySurfacePoints, PatchesCoverEveryFaceOfTheBox) {
  const double yaw = 0.4;
  const std::vector<BodyPoint> points = BodySurfacePoints(0.8, 0.6, 0.1, 1.1, yaw, 0.2);
  ASSERT_EQ(points.size(), 94u);
  // Every point of the box surface lies within the radius of some patch centre.
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 2000; ++trial) {
    Eigen::Vector3d q(-0.4 + 0.8 * unit(rng), -0.3 + 0.6 * unit(rng), 0.1 + 1.0 * unit(rng));
    // Onto a random face.
    const int face = trial % 6;
    const Eigen::Vector3d lo(-0.4, -0.3, 0.1);
    const Eigen::Vector3d hi(0.4, 0.3, 1.1);
    q[face / 2] = face % 2 == 0 ? lo[face / 2] : hi[face / 2];
    const Eigen::Vector3d xy = R * Eigen::Vector3d(q.x(), q.y(), 0.0);
    const Eigen::Vector3d p_world(xy.x(), xy.y(), q.z());
    double nearest = 1e9;
    for (const BodyPoint& b : points) {
      nearest = std::min(nearest, (b.offset - p_world).norm() - b.radius);
    }
    EXPECT_LE(nearest, 1e-12) << "face " << face;
  }
  for (const BodyPoint& b : points) EXPECT_NEAR(b.radius, 0.5 * std::hypot(0.2, 0.2), 1e-12);
}

TEST_F(CostFunctors, DrivableResidual) {
  // Drivable floor: x in [-1, 1], y in [-1, 1].
  std::vector<Eigen::Vector3d> floor;
  for (double x = -0.95; x < 1.0; x += 0.1) {
    for (double y = -0.95; y < 1.0; y += 0.1) floor.emplace_back(x, y, -0.05);
  }
  const maps::Ground ground =
      maps::Ground::FromTraversabilityMap(maps::OccupancyMap::FromVoxels(0.1, floor));
  const DrivableField drivable =
      DrivableField::Build(ground, {Eigen::Vector3d(-2, -2, -1), Eigen::Vector3d(2, 2, 1)}, 0.1);
  EXPECT_GT(drivable.Distance({0.0, 0.0}), 0.8);
  EXPECT_EQ(drivable.Distance({1.5, 0.0}), 0.0);
  const ceres::AutoDiffCostFunction<DrivableResidual, 1, 2> cost(
      new DrivableResidual(drivable, 2.0, 20.0));
  ExpectGradientsMatch(cost, {{0.5237, 0.1123}});
}

TEST_F(CostFunctors, TimeResidual) {
  const ceres::AutoDiffCostFunction<TimeResidual, 1, 1> cost(new TimeResidual{.weight = 0.5});
  ExpectGradientsMatch(cost, {{2.0}});
}

TEST_F(CostFunctors, VelocityResidual) {
  const ceres::AutoDiffCostFunction<VelocityResidual<3>, 1, 3, 3, 1> cost(
      new VelocityResidual<3>{.limit = 0.15, .weight = 1.0});
  ExpectGradientsMatch(cost, {{0.0, 0.0, 1.0}, {0.5, 0.2, 1.3}, {1.0}});
}

TEST_F(CostFunctors, WinchRateResidual) {
  const ceres::AutoDiffCostFunction<VelocityResidual<1>, 1, 1, 1, 1> cost(
      new VelocityResidual<1>{.limit = 0.3, .weight = 1.0});
  ExpectGradientsMatch(cost, {{3.0}, {4.2}, {1.5}});
}

TEST_F(CostFunctors, AccelerationResidual) {
  const ceres::AutoDiffCostFunction<AccelerationResidual<3>, 1, 3, 3, 3, 1, 1> cost(
      new AccelerationResidual<3>{.limit = 0.1, .weight = 1.0});
  ExpectGradientsMatch(cost, {{0.0, 0.0, 1.0}, {0.5, 0.2, 1.3}, {0.6, 0.9, 1.1}, {1.0}, {1.3}});
}

TEST_F(CostFunctors, TetherClearanceResidualThroughTheCatenary) {
  const ceres::
      AutoDiffCostFunction<TetherClearanceResidual, TetherClearanceResidual::kPoints, 2, 3, 1>
          cost(new TetherClearanceResidual(field_, 0.0, Eigen::Vector3d(0, 0, 1.25), 3.0, 10.0));
  // UGV at (-1.2, 0.1), UAV at (0.5, 0.3, 2.2), 15 % slack.
  const double d = (Eigen::Vector3d(0.5, 0.3, 2.2) - Eigen::Vector3d(-1.2, 0.1, 1.25)).norm();
  ExpectGradientsMatch(cost, {{-1.2, 0.1}, {0.5, 0.3, 2.2}, {1.15 * d}});
}

TEST_F(CostFunctors, TetherClearanceResidualHalfwayBetweenWaypoints) {
  const ceres::AutoDiffCostFunction<TetherClearanceResidual,
                                    TetherClearanceResidual::kPoints,
                                    2,
                                    3,
                                    1,
                                    2,
                                    3,
                                    1>
      cost(new TetherClearanceResidual(field_, 0.0, Eigen::Vector3d(0, 0, 1.25), 3.0, 10.0));
  const double d = (Eigen::Vector3d(0.5, 0.3, 2.2) - Eigen::Vector3d(-1.2, 0.1, 1.25)).norm();
  ExpectGradientsMatch(
      cost, {{-1.3, 0.1}, {0.4, 0.2, 2.1}, {1.12 * d}, {-1.1, 0.1}, {0.6, 0.4, 2.3}, {1.18 * d}});
}

TEST_F(CostFunctors, TetherClearanceResidualPointsMatchOneSolvePerPoint) {
  const Eigen::Vector3d p_GO(0, 0, 1.25);
  const TetherClearanceResidual residual(field_, 0.0, p_GO, 3.0, 10.0);
  const double ugv[2] = {-1.2, 0.1};
  const Eigen::Vector3d p_WO(ugv[0], ugv[1], 1.25);
  // Slack, taut (the chord) and vertical tethers.
  for (const Eigen::Vector3d& p_WA :
       {Eigen::Vector3d(0.5, 0.3, 2.2), Eigen::Vector3d(-1.2, 0.1, 3.0)}) {
    const double d = (p_WA - p_WO).norm();
    for (const double length : {1.15 * d, 0.99 * d, 1.6 * d}) {
      const double uav[3] = {p_WA.x(), p_WA.y(), p_WA.z()};
      double r[TetherClearanceResidual::kPoints];
      ASSERT_TRUE(residual(ugv, uav, &length, r));
      for (int k = 0; k < TetherClearanceResidual::kPoints; ++k) {
        const Eigen::Vector3d p = catenary::CatenaryPointAtFraction<double>(
            p_WO, p_WA, length, TetherClearanceResidual::Fraction(k));
        EXPECT_DOUBLE_EQ(r[k], 10.0 * std::max(0.0, 3.0 - field_.Distance(p))) << k;
      }
    }
  }
}

TEST_F(CostFunctors, TetherLengthResidual) {
  const ceres::AutoDiffCostFunction<TetherLengthResidual, 2, 2, 3, 1> cost(
      new TetherLengthResidual{.z_ground = 0.0,
                               .p_GO = Eigen::Vector3d(0, 0, 1.25),
                               .min_slack_ratio = 1.005,
                               .max_length = 18.0,
                               .weight = 10.0});
  // Shorter than the minimum slack: the lower bound is active.
  ExpectGradientsMatch(cost, {{0.0, 0.0}, {2.0, 1.0, 3.0}, {2.5}});
}

}  // namespace
}  // namespace marsupial::planner
