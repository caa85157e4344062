// Tests of the exact backend's contacts: a tether pulled around a voxel column (capstan).
#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/sim/exact_chain.hpp"
#include "marsupial/sim/model.hpp"

#include "contact_geometry.hpp"
#include "exact/chain_contacts.hpp"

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
  const double resolution = 0.05;
  const double column_radius = 0.5;
  const double mu = 0.3;
  const double z = 0.025;
  std::vector<Vector3d> voxels;
  for (int ix = -12; ix < 12; ++ix) {
    for (int iy = -12; iy < 12; ++iy) {
      const double x = (ix + 0.5) * resolution;
      const double y = (iy + 0.5) * resolution;
      if (std::hypot(x, y) > column_radius) continue;
      for (int iz = -4; iz < 4; ++iz) voxels.emplace_back(x, y, (iz + 0.5) * resolution);
    }
  }
  Box workspace;
  workspace.min = Vector3d(-1.0, -1.0, -0.5);
  workspace.max = Vector3d(3.0, 1.0, 0.5);
  const maps::World world = maps::MakeWorld(
      maps::OccupancyMap::FromVoxels(resolution, voxels), std::nullopt, std::nullopt, workspace);
  TetherConfig tether;
  tether.friction = mu;
  const Model model = MakeModel(RobotConfig{}, tether, SimConfig{}, &world);
  const ContactGeometry geometry(model);
  ASSERT_TRUE(geometry.has_map());

  // The U: a leg at y = +r from x = 2 to 0, a half circle round the far side, a leg at y = -r.
  const double r = 0.56;
  const double leg = 2.0;
  const double total = 2.0 * leg + kPi * r;
  auto point_at = [&](double s) -> Vector3d {
    if (s <= leg) return {leg - s, r, z};
    if (s <= leg + kPi * r) {
      const double phi = 0.5 * kPi + (s - leg) / r;
      return {r * std::cos(phi), r * std::sin(phi), z};
    }
    return {s - leg - kPi * r, -r, z};
  };
  std::vector<Vector3d> joints;
  const int n = static_cast<int>(std::round(total / tether.element_length));
  for (int j = 0; j <= n; ++j) joints.push_back(point_at(total * j / n));
  ExactChainParams params = ExactChainParamsFrom(tether);
  params.gravity = Vector3d::Zero();
  ExactChain chain(params, joints);

  const double mass_b = 0.5;
  const Vector3d pull_b(10.0, 0.0, 0.0);
  const double speed_a = 0.1;
  const double dt = 0.001;
  ChainEnd a;
  a.p_W = joints.front();
  ChainEnd b;
  b.p_W = joints.back();
  b.mobility = Eigen::Matrix3d::Identity() / mass_b;
  b.a_W = pull_b / mass_b;

  std::vector<ContactCache> caches;
  std::vector<ContactBox> boxes;
  std::vector<ChainContact> contacts;
  double deepest = 0.0;  // Most negative capsule gap to a cube [m].
  double ratio_sum = 0.0;
  double capstan_sum = 0.0;
  double angle_sum = 0.0;
  int samples = 0;
  const double settle_s = 2.0;
  const double end_s = 6.0;
  const int steps = static_cast<int>(std::round(end_s / dt));
  for (int step = 1; step <= steps; ++step) {
    const double t = step * dt;
    a.v_W = t > settle_s ? Vector3d(speed_a, 0.0, 0.0) : Vector3d::Zero();
    FindChainContacts(chain, geometry, tether.radius, 0.02, &caches, &boxes, &contacts);
    const ChainStepResult result = chain.Step(dt, a, b, 0.0, contacts, mu);
    ASSERT_EQ(result.status, ChainStepStatus::kOk) << "t = " << t;
    a.p_W += dt * a.v_W;
    b.v_W += dt * (b.a_W + result.f_W_b / mass_b);
    b.p_W += dt * b.v_W;
    if (step % 20 != 0) continue;

    // Penetration of every capsule into the exact voxel cubes, and which elements touch.
    std::vector<bool> touching(chain.size(), false);
    for (int i = 0; i < chain.size(); ++i) {
      const Vector3d p0 = chain.JointPosition(i);
      const Vector3d p1 = chain.JointPosition(i + 1);
      for (const Vector3d& centre : voxels) {
        if (std::abs(centre.z() - z) > resolution) continue;
        if ((centre - 0.5 * (p0 + p1)).norm() > 0.5 * chain.element_length(i) + 0.1) continue;
        const double gap = SegmentCubeDistance(p0, p1, centre, resolution) - tether.radius;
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
    ratio_sum += chain.Tension(0) / chain.Tension(chain.size());
    capstan_sum += std::exp(mu * angle);
    angle_sum += angle;
    ++samples;
  }
  ASSERT_GT(samples, 0);
  const double ratio = ratio_sum / samples;
  const double capstan_measured = capstan_sum / samples;
  const double capstan_ideal = std::exp(mu * kPi);
  RecordProperty("tension_ratio", std::to_string(ratio));
  RecordProperty("capstan_measured_angles", std::to_string(capstan_measured));
  RecordProperty("wrap_angle_rad", std::to_string(angle_sum / samples));
  RecordProperty("deepest_m", std::to_string(deepest));
  std::printf(
      "tension ratio %.4f, e^(mu pi) %.4f, capstan over measured angles %.4f "
      "(mean wrap %.4f rad), deepest %.2e m\n",
      ratio,
      capstan_ideal,
      capstan_measured,
      angle_sum / samples,
      deepest);
  // The far end slid towards the column: the tether really moved round it.
  EXPECT_LT(b.p_W.x(), leg - 0.3);
  EXPECT_NEAR(ratio, capstan_ideal, 0.10 * capstan_ideal);
  EXPECT_NEAR(ratio, capstan_measured, 0.05 * capstan_measured);
  EXPECT_GT(deepest, -2e-3);
}

}  // namespace
}  // namespace marsupial::sim
