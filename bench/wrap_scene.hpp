// The "wrap" scene: a vertical round column of 0.05 m voxels (radius 0.5 m) and a tether laid half
// round it as a U in the plane z = 0.025 (a voxel layer's middle), without gravity; its end A is
// pulled along the legs at 0.1 m/s after 2 s, its end B is a 0.5 kg mass held back by 10 N along
// +x, so the tether slides round the column. The capstan test and exact_chain_bench share it.
#pragma once

#include <cmath>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/sim/exact_chain.hpp"
#include "marsupial/sim/model.hpp"

#include "contact_geometry.hpp"
#include "exact/chain_contacts.hpp"

namespace marsupial::bench {

struct WrapScene {
  static constexpr double kPi = 3.14159265358979323846;
  double resolution = 0.05;    ///< Voxel edge [m].
  double column_radius = 0.5;  ///< [m]
  double u_radius = 0.56;      ///< The U's half circle [m].
  double leg = 2.0;            ///< Each straight leg of the U, along +x from x = 0 [m].
  double z = 0.025;            ///< [m]
  double mass_b = 0.5;         ///< [kg]
  double pull_b = 10.0;        ///< Holding end B back, along +x [N].
  double speed_a = 0.1;        ///< End A's pull along +x [m/s].
  double settle_s = 2.0;       ///< End A still until then [s].

  double Length() const { return 2.0 * leg + kPi * u_radius; }  ///< [m]

  /// Centres of the column's cubes, over z in [-0.2, 0.2] m.
  std::vector<Eigen::Vector3d> Voxels() const {
    std::vector<Eigen::Vector3d> voxels;
    for (int ix = -12; ix < 12; ++ix) {
      for (int iy = -12; iy < 12; ++iy) {
        const double x = (ix + 0.5) * resolution;
        const double y = (iy + 0.5) * resolution;
        if (std::hypot(x, y) > column_radius) continue;
        for (int iz = -4; iz < 4; ++iz) voxels.emplace_back(x, y, (iz + 0.5) * resolution);
      }
    }
    return voxels;
  }

  /// The column in a workspace of x in [-1, 3] m.
  maps::World MakeWorld() const {
    Box workspace;
    workspace.min = Eigen::Vector3d(-1.0, -1.0, -0.5);
    workspace.max = Eigen::Vector3d(3.0, 1.0, 0.5);
    return maps::MakeWorld(maps::OccupancyMap::FromVoxels(resolution, Voxels()),
                           std::nullopt,
                           std::nullopt,
                           workspace);
  }

  /// n + 1 joints at equal arc length: a leg at y = +r from x = leg to 0, the half circle round
  /// the far side, a leg at y = -r back out.
  std::vector<Eigen::Vector3d> Joints(int n) const {
    const double r = u_radius;
    std::vector<Eigen::Vector3d> joints;
    for (int j = 0; j <= n; ++j) {
      const double s = Length() * j / n;
      if (s <= leg) {
        joints.emplace_back(leg - s, r, z);
      } else if (s <= leg + kPi * r) {
        const double phi = 0.5 * kPi + (s - leg) / r;
        joints.emplace_back(r * std::cos(phi), r * std::sin(phi), z);
      } else {
        joints.emplace_back(s - leg - kPi * r, -r, z);
      }
    }
    return joints;
  }
};

/// A tension ratio taken every step: its mean and the share of steps at which its change turned
/// (a tension jumping up and down from step to step turns at nearly every other one).
class RatioTrace {
 public:
  void Add(double ratio) {
    const double change = ratio - last_;
    if (count_ > 1 && change * last_change_ < 0.0) ++turns_;
    sum_ += ratio;
    ++count_;
    last_ = ratio;
    last_change_ = change;
  }
  int count() const { return count_; }
  double mean() const { return sum_ / count_; }
  double turning() const { return static_cast<double>(turns_) / count_; }

 private:
  double sum_ = 0.0;
  double last_ = 0.0;
  double last_change_ = 0.0;
  int count_ = 0;
  int turns_ = 0;
};

/// The scene's tether of `tether`'s elements stepped with its ends at a fixed step.
class WrapRun {
 public:
  WrapRun(const WrapScene& scene, const TetherConfig& tether)
      : scene_(scene),
        tether_(tether),
        world_(scene.MakeWorld()),
        geometry_(sim::MakeModel(RobotConfig{}, tether, SimConfig{}, &world_)),
        chain_(Params(tether),
               scene.Joints(static_cast<int>(std::round(scene.Length() / tether.element_length)))) {
    a_.p_W = chain_.JointPosition(0);
    b_.p_W = chain_.JointPosition(chain_.size());
    b_.mobility = Eigen::Matrix3d::Identity() / scene.mass_b;
    b_.a_W = Eigen::Vector3d(scene.pull_b / scene.mass_b, 0.0, 0.0);
  }

  /// One step of `dt` [s], with the voxel contacts (margin 2 cm) or without.
  sim::ChainStepResult Step(double dt, bool with_contacts) {
    t_ += dt;
    a_.v_W =
        t_ > scene_.settle_s ? Eigen::Vector3d(scene_.speed_a, 0.0, 0.0) : Eigen::Vector3d::Zero();
    contacts_.clear();
    if (with_contacts) {
      sim::FindChainContacts(chain_, geometry_, tether_.radius, 0.02, &caches_, &contacts_);
    }
    const sim::ChainStepResult result = chain_.Step(dt, a_, b_, 0.0, contacts_, tether_.friction);
    a_.p_W += dt * a_.v_W;
    b_.v_W += dt * (b_.a_W + result.f_W_b / scene_.mass_b);
    b_.p_W += dt * b_.v_W;
    return result;
  }

  const sim::ExactChain& chain() const { return chain_; }
  const sim::ChainEnd& end_b() const { return b_; }
  double time() const { return t_; }  ///< [s]

 private:
  static sim::ExactChainParams Params(const TetherConfig& tether) {
    sim::ExactChainParams params = sim::ExactChainParamsFrom(tether);
    params.gravity = Eigen::Vector3d::Zero();
    return params;
  }

  WrapScene scene_;
  TetherConfig tether_;
  maps::World world_;
  sim::ContactGeometry geometry_;
  sim::ExactChain chain_;
  sim::ChainEnd a_, b_;
  std::vector<sim::ElementContactCache> caches_;
  std::vector<sim::ChainContact> contacts_;
  double t_ = 0.0;
};

}  // namespace marsupial::bench
