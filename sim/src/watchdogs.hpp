// Watchdogs: what ends a run as diverged when it runs on where no run should (sim.watchdogs).
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/mission/box.hpp"
#include "marsupial/mission/sim_config.hpp"

namespace marsupial::sim {

/// Notices a robot whose distance to a target that has not changed keeps growing.
class StallWatch {
 public:
  explicit StallWatch(double stall_time_s) : stall_time_s_(stall_time_s) {}
  /// True once the distance has grown at every 1 s sample for stall_time_s.
  bool Update(double t, const Eigen::Vector3d& target, double distance);
  /// The distance when the growth began [m].
  double start_distance() const { return start_distance_; }

 private:
  double stall_time_s_;
  std::optional<Eigen::Vector3d> target_;
  double sample_t_ = 0.0;
  double sample_distance_ = 0.0;
  std::optional<double> growing_since_;
  double start_distance_ = 0.0;
};

/// What the watchdogs look at, once per poll.
struct WatchdogState {
  double t = 0.0;                                            ///< Simulated time [s].
  std::optional<double> takeoff_began_s;                     ///< Set while the UAV is taking off.
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();            ///< UAV [m].
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();            ///< UGV [m].
  Eigen::Vector3d uav_target = Eigen::Vector3d::Zero();      ///< [m].
  Eigen::Vector3d ugv_target = Eigen::Vector3d::Zero();      ///< [m], z = 0.
  const std::vector<Eigen::Vector3d>* p_W_joints = nullptr;  ///< Hanging tether joints [m].
};

class Watchdogs {
 public:
  /// Depth of a point below the ground [m]; negative above it.
  using GroundDepth = std::function<double(const Eigen::Vector3d&)>;
  /// `workspace`: where the UAV may go before its margin is added.
  Watchdogs(const SimConfig& sim, const Box& workspace, GroundDepth depth);
  /// Empty while the run is sound; else why it diverged.
  std::string Check(const WatchdogState& state);

 private:
  std::string Takeoff(const WatchdogState& state) const;
  std::string BelowGround(const WatchdogState& state);
  std::string Workspace(const WatchdogState& state) const;
  std::string Stall(const WatchdogState& state);

  WatchdogConfig config_;
  double takeoff_timeout_s_;
  Box workspace_;
  GroundDepth depth_;
  std::optional<double> below_since_;
  StallWatch uav_stall_;
  StallWatch ugv_stall_;
};

}  // namespace marsupial::sim
