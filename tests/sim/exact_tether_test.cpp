// Tests of the exact backend's contacts: a tether pulled around a voxel column (capstan).
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/sim/exact_chain.hpp"

#include "wrap_scene.hpp"

namespace marsupial::sim {
namespace {

using Eigen::Vector3d;

constexpr double kPi = 3.14159265358979323846;

// Distance from the segment [a, b] to an axis-aligned cube: the distance of a point on the
// segment to the cube is convex along it, so a golden-section search finds the minimum.
double SegmentCubeDistance(const Vector3d& a,
                           const Vector3d& b,
                           const Vector3d& centre,
                           double size) {
  const Vector3d lo = centre.array() - 0.5 * size;
  const Vector3d hi = centre.array() + 0.5 * size;
  auto distance = [&](double t) {
    const Vector3d p = a + t * (b - a);
    return (p - p.cwiseMax(lo).cwiseMin(hi)).norm();
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double t0 = 0.0;
  double t1 = 1.0;
  for (int it = 0; it < 80; ++it) {
    const double m0 = t1 - g * (t1 - t0);
    const double m1 = t0 + g * (t1 - t0);
    if (distance(m0) < distance(m1)) {
      t1 = m1;
    } else {
      t0 = m0;
    }
  }
  return std::min({distance(0.0), distance(1.0), distance(0.5 * (t0 + t1))});
}

// Turning angle of the chain at joint j (between elements j - 1 and j) [rad].
double TurningAngle(const ExactChain& chain, int j) {
  const Vector3d a0 = chain.axis(j - 1);
  const Vector3d a1 = chain.axis(j);
  return std::atan2(a0.cross(a1).norm(), a0.dot(a1));
}

// A vertical round column of voxels (radius 0.5 m, 0.05 m cubes), the tether laid around it as
// a U in the plane z = 0.025 (a voxel layer's middle), its end A pulled along +x at constant
// speed, its end B a 0.5 kg mass held back by a constant 10 N along +x: the tether slides around
// the column by half a turn, so the tension ratio across the wrap is the capstan's e^(mu pi).
TEST(ExactTetherContacts, TetherSlidingAroundAVoxelColumnFollowsTheCapstanEquation) {
  const bench::WrapScene scene;
  const std::vector<Vector3d> voxels = scene.Voxels();
  TetherConfig tether;
  tether.friction = 0.3;
  const double mu = tether.friction;
  bench::WrapRun run(scene, tether);
  const ExactChain& chain = run.chain();
  const double dt = 0.001;
  double deepest = 0.0;  // Most negative capsule gap to a cube [m].
  double capstan_sum = 0.0;
  double angle_sum = 0.0;
  int samples = 0;
  const double end_s = 6.0;
  const int steps = static_cast<int>(std::round(end_s / dt));
  long long sliding_solves = 0;   // Contact re-solves while the tether slides.
  bench::RatioTrace ratio_trace;  // Every step of the last two seconds.
  for (int step = 1; step <= steps; ++step) {
    const ChainStepResult result = run.Step(dt, true);
    const double t = run.time();
    ASSERT_EQ(result.status, ChainStepStatus::kOk) << "t = " << t;
    if (t > scene.settle_s) sliding_solves += result.contact_solves;
    if (t > end_s - 2.0) ratio_trace.Add(chain.Tension(0) / chain.Tension(chain.size()));
    if (step % 20 != 0) continue;

    // Penetration of every capsule into the exact voxel cubes, and which elements touch.
    std::vector<bool> touching(chain.size(), false);
    for (int i = 0; i < chain.size(); ++i) {
      const Vector3d p0 = chain.JointPosition(i);
      const Vector3d p1 = chain.JointPosition(i + 1);
      for (const Vector3d& centre : voxels) {
        if (std::abs(centre.z() - scene.z) > scene.resolution) continue;
        if ((centre - 0.5 * (p0 + p1)).norm() > 0.5 * chain.element_length(i) + 0.1) continue;
        const double gap = SegmentCubeDistance(p0, p1, centre, scene.resolution) - tether.radius;
        deepest = std::min(deepest, gap);
        if (gap < 1e-3) touching[i] = true;
      }
    }
    // Steady sliding in the last two seconds: tension ratio and the capstan product over the
    // angle the tether turns where it touches.
    if (t <= end_s - 2.0) continue;
    double angle = 0.0;
    for (int j = 1; j < chain.size(); ++j) {
      if (touching[j - 1] || touching[j]) angle += TurningAngle(chain, j);
    }
    capstan_sum += std::exp(mu * angle);
    angle_sum += angle;
    ++samples;
  }
  ASSERT_GT(samples, 0);
  ASSERT_GT(ratio_trace.count(), 0);
  const double ratio = ratio_trace.mean();
  const double turning = ratio_trace.turning();
  const double capstan_measured = capstan_sum / samples;
  const double capstan_ideal = std::exp(mu * kPi);
  RecordProperty("tension_ratio", std::to_string(ratio));
  RecordProperty("capstan_measured_angles", std::to_string(capstan_measured));
  RecordProperty("wrap_angle_rad", std::to_string(angle_sum / samples));
  RecordProperty("deepest_m", std::to_string(deepest));
  RecordProperty("ratio_turning_steps", std::to_string(turning));
  const double solves_per_step =
      static_cast<double>(sliding_solves) / std::round((end_s - scene.settle_s) / dt);
  RecordProperty("contact_solves_per_step", std::to_string(solves_per_step));
  std::printf(
      "tension ratio %.4f, e^(mu pi) %.4f, capstan over measured angles %.4f "
      "(mean wrap %.4f rad), deepest %.2e m, %.2f contact re-solves per step sliding, ratio's "
      "change turning at %.3f of the steps\n",
      ratio,
      capstan_ideal,
      capstan_measured,
      angle_sum / samples,
      deepest,
      solves_per_step,
      turning);
  // The far end slid towards the column: the tether really moved round it.
  EXPECT_LT(run.end_b().p_W.x(), scene.leg - 0.3);
  EXPECT_NEAR(ratio, capstan_ideal, 0.10 * capstan_ideal);
  EXPECT_NEAR(ratio, capstan_measured, 0.05 * capstan_measured);
  // Steady sliding, not a tension jumping up and down from step to step (a chain chattering
  // between contacts turns at nearly every other step).
  EXPECT_LT(turning, 0.1);
  EXPECT_GT(deepest, -2e-3);
}

}  // namespace
}  // namespace marsupial::sim
