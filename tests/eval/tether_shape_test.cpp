// Tests of the tether shape errors: exact joint distances and the paper's nearest-sample figure.
#include "marsupial/eval/tether_shape.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"

namespace marsupial::eval {
namespace {

const Eigen::Vector3d kOutlet(0.0, 0.0, 1.25);
const Eigen::Vector3d kUav(5.0, 1.0, 4.0);

catenary::Catenary Curve(double slack) {
  return catenary::SolveCatenary(
      {.p_WO = kOutlet, .p_WA = kUav, .length = slack * (kUav - kOutlet).norm()});
}

// Joints on the curve from the UAV (first) to the outlet (last).
std::vector<Eigen::Vector3d> Joints(const catenary::Catenary& curve, int n) {
  std::vector<Eigen::Vector3d> joints = catenary::SamplePoints(curve, n);
  std::reverse(joints.begin(), joints.end());
  return joints;
}

TEST(MeasureTetherShape, JointsOnTheCatenaryHaveAlmostNoError) {
  const catenary::Catenary curve = Curve(1.2);
  const TetherShapeError e = MeasureTetherShape(Joints(curve, 101));
  ASSERT_TRUE(e.valid);
  EXPECT_EQ(e.status, catenary::CatenaryStatus::kSlack);
  // The polyline is a little shorter than the curve, so the fitted catenary differs slightly.
  EXPECT_NEAR(e.length, curve.length, 1e-3 * curve.length);
  EXPECT_LT(e.mean_perpendicular, 1e-3 * curve.length);
  EXPECT_LT(e.max_perpendicular, 2e-3 * curve.length);
  // The paper's figure has a floor of about L / 400 from the spacing of its 100 samples.
  EXPECT_GT(e.nearest_sample, 0.1e-2 * curve.length);
  EXPECT_LT(e.nearest_sample, 0.5e-2 * curve.length);
  EXPECT_GT(e.nearest_sample, 5.0 * e.mean_perpendicular);
}

TEST(MeasureTetherShape, SidewaysDisplacementIsMeasuredAsItsMeanSize) {
  const catenary::Catenary curve = Curve(1.2);
  std::vector<Eigen::Vector3d> joints = Joints(curve, 201);
  // Out of the tether's vertical plane by 0.05 sin(pi s): mean size 0.05 * 2 / pi.
  const Eigen::Vector3d sideways = Eigen::Vector3d::UnitZ().cross(curve.e_WH).normalized();
  const int n = static_cast<int>(joints.size());
  for (int i = 1; i + 1 < n; ++i) joints[i] += 0.05 * std::sin(M_PI * i / (n - 1)) * sideways;
  const TetherShapeError e = MeasureTetherShape(joints);
  ASSERT_TRUE(e.valid);
  const double expected = 0.05 * 2.0 / M_PI;
  EXPECT_NEAR(e.mean_perpendicular, expected, 0.03 * expected);
  EXPECT_NEAR(e.max_perpendicular, 0.05, 0.002);
}

TEST(MeasureCurveDeviation, AgreesWithDenseSamplingOfTheCurve) {
  const catenary::Catenary planned = Curve(1.1);
  const std::vector<Eigen::Vector3d> points = Joints(Curve(1.35), 40);
  const std::vector<Eigen::Vector3d> dense = catenary::SamplePoints(planned, 200001);
  double sum = 0.0;
  double worst = 0.0;
  for (const Eigen::Vector3d& p : points) {
    double nearest = INFINITY;
    for (const Eigen::Vector3d& q : dense) nearest = std::min(nearest, (p - q).norm());
    sum += nearest;
    worst = std::max(worst, nearest);
  }
  const CurveDeviation d = MeasureCurveDeviation(planned, points);
  EXPECT_GT(d.mean, 0.1);  // the two curves differ visibly
  EXPECT_NEAR(d.mean, sum / points.size(), 1e-4);
  EXPECT_NEAR(d.max, worst, 1e-4);
}

TEST(MeasureTetherShape, ThePaperFigureDropsJointsNearTheOutlet) {
  const catenary::Catenary curve = Curve(1.2);
  const std::vector<Eigen::Vector3d> joints = Joints(curve, 101);
  TetherShapeOptions drop_all;
  drop_all.outlet_exclusion = 2.0 * curve.length;
  EXPECT_EQ(MeasureTetherShape(joints, drop_all).nearest_sample, 0.0);
  EXPECT_GT(MeasureTetherShape(joints, drop_all).mean_perpendicular, 0.0);
  // On a tether on its catenary the dropped joints change little: the figure is the floor.
  TetherShapeOptions keep_all;
  keep_all.outlet_exclusion = 0.0;
  const double kept = MeasureTetherShape(joints, keep_all).nearest_sample;
  EXPECT_NEAR(MeasureTetherShape(joints).nearest_sample, kept, 0.2 * kept);
}

TEST(MeasureTetherShape, NeedsThreeJoints) {
  const std::vector<Eigen::Vector3d> two{kUav, kOutlet};
  EXPECT_FALSE(MeasureTetherShape(two).valid);
  EXPECT_FALSE(MeasureTetherShape(std::vector<Eigen::Vector3d>{}).valid);
}

TEST(MeasureTetherShape, RestsOnGivenGround) {
  // Ends 1 m above the ground, 3 m apart, 6 m of tether: most of it lies on the ground.
  const Eigen::Vector3d a(3.0, 0.0, 1.0);
  const Eigen::Vector3d o(0.0, 0.0, 1.0);
  const catenary::Catenary curve =
      catenary::SolveCatenary({.p_WO = o, .p_WA = a, .length = 6.0, .ground_z = 0.0});
  ASSERT_EQ(curve.status, catenary::CatenaryStatus::kTouchesGround);
  std::vector<Eigen::Vector3d> joints = catenary::SamplePoints(curve, 121);
  std::reverse(joints.begin(), joints.end());
  TetherShapeOptions ground;
  ground.ground_z = 0.0;
  const TetherShapeError on_ground = MeasureTetherShape(joints, ground);
  const TetherShapeError hanging = MeasureTetherShape(joints);
  EXPECT_EQ(on_ground.status, catenary::CatenaryStatus::kTouchesGround);
  EXPECT_LT(on_ground.mean_perpendicular, 5e-3);
  EXPECT_GT(hanging.mean_perpendicular, 0.1);
}

}  // namespace
}  // namespace marsupial::eval
