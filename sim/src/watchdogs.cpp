// Watchdogs: takeoff, below the ground, out of the workspace, stalled.
#include "watchdogs.hpp"

#include <sstream>

namespace marsupial::sim {
namespace {

constexpr double kStallSample = 1.0;       // [s] between distance samples.
constexpr double kStallGrowth = 1e-4;      // [m] less is not growth.
constexpr double kTargetUnchanged = 1e-6;  // [m] a target moved less is the same target.

std::string Point(const Eigen::Vector3d& p) {
  std::ostringstream s;
  s << "(" << p.x() << " " << p.y() << " " << p.z() << ")";
  return s.str();
}

}  // namespace

bool StallWatch::Update(double t, const Eigen::Vector3d& target, double distance) {
  if (!target_ || (target - *target_).norm() > kTargetUnchanged) {
    target_ = target;
    growing_since_.reset();
    sample_t_ = t;
    sample_distance_ = distance;
    return false;
  }
  if (t - sample_t_ < kStallSample) return false;
  if (distance > sample_distance_ + kStallGrowth) {
    if (!growing_since_) {
      growing_since_ = sample_t_;
      start_distance_ = sample_distance_;
    }
  } else {
    growing_since_.reset();
  }
  sample_t_ = t;
  sample_distance_ = distance;
  return growing_since_ && t - *growing_since_ >= stall_time_s_;
}

Watchdogs::Watchdogs(const SimConfig& sim, const Box& workspace, GroundDepth depth)
    : config_(sim.watchdogs),
      takeoff_timeout_s_(sim.takeoff_timeout_s),
      workspace_(workspace.Inflated(sim.watchdogs.workspace_margin_m)),
      depth_(std::move(depth)),
      uav_stall_(sim.watchdogs.stall_time_s),
      ugv_stall_(sim.watchdogs.stall_time_s) {}

std::string Watchdogs::Check(const WatchdogState& state) {
  std::string why;
  if (config_.takeoff) why = Takeoff(state);
  if (why.empty() && config_.below_ground) why = BelowGround(state);
  if (why.empty() && config_.workspace) why = Workspace(state);
  if (why.empty() && config_.stall) why = Stall(state);
  return why;
}

std::string Watchdogs::Takeoff(const WatchdogState& state) const {
  if (!state.takeoff_began_s || state.t - *state.takeoff_began_s <= takeoff_timeout_s_) return "";
  std::ostringstream s;
  s << "the UAV is not airborne " << takeoff_timeout_s_ << " s after take-off began";
  return s.str();
}

std::string Watchdogs::BelowGround(const WatchdogState& state) {
  // The deepest point: -2 the UAV, -1 the UGV, k >= 0 tether joint k.
  long long deepest_point = -3;
  double deepest = config_.below_ground_depth_m;
  auto consider = [&](const Eigen::Vector3d& p, long long point) {
    const double d = depth_(p);
    if (d > deepest) {
      deepest = d;
      deepest_point = point;
    }
  };
  consider(state.p_WA, -2);
  consider(state.p_WG, -1);
  if (state.p_W_joints != nullptr) {
    for (std::size_t k = 0; k < state.p_W_joints->size(); ++k) {
      consider((*state.p_W_joints)[k], static_cast<long long>(k));
    }
  }
  std::string what;
  if (deepest_point == -2) what = "the UAV";
  if (deepest_point == -1) what = "the UGV";
  if (deepest_point >= 0) what = "tether joint " + std::to_string(deepest_point);
  if (what.empty()) {
    below_since_.reset();
    return "";
  }
  if (!below_since_) below_since_ = state.t;
  if (state.t - *below_since_ < config_.below_ground_hold_s) return "";
  std::ostringstream s;
  s << what << " is " << deepest << " m below the ground after " << config_.below_ground_hold_s
    << " s deeper than " << config_.below_ground_depth_m << " m";
  return s.str();
}

std::string Watchdogs::Workspace(const WatchdogState& state) const {
  if (workspace_.Contains(state.p_WA)) return "";
  std::ostringstream s;
  s << "the UAV at " << Point(state.p_WA) << " m is outside the workspace grown by "
    << config_.workspace_margin_m << " m";
  return s.str();
}

std::string Watchdogs::Stall(const WatchdogState& state) {
  const double uav_distance = (state.p_WA - state.uav_target).norm();
  Eigen::Vector3d p_WG = state.p_WG;
  p_WG.z() = 0.0;
  const double ugv_distance = (p_WG - state.ugv_target).norm();
  const bool uav = uav_stall_.Update(state.t, state.uav_target, uav_distance);
  const bool ugv = ugv_stall_.Update(state.t, state.ugv_target, ugv_distance);
  if (!uav && !ugv) return "";
  const StallWatch& watch = uav ? uav_stall_ : ugv_stall_;
  std::ostringstream s;
  s << "the " << (uav ? "UAV" : "UGV") << "'s distance to its target grew for "
    << config_.stall_time_s << " s, from " << watch.start_distance() << " to "
    << (uav ? uav_distance : ugv_distance) << " m";
  return s.str();
}

}  // namespace marsupial::sim
