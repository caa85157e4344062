// Simulation: the ODE world of one run (UGV, winch, UAV, tether) stepped under a mission tracker.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "marsupial/mission/mission.hpp"
#include "marsupial/sim/controllers.hpp"
#include "marsupial/sim/live_command.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/recorder.hpp"
#include "marsupial/sim/sim_status.hpp"

namespace marsupial::sim {

/// What a run did.
struct SimSummary {
  SimStatus status = SimStatus::kRunning;
  double sim_time_s = 0.0;        ///< Simulated time [s].
  double wall_time_s = 0.0;       ///< Wall time spent stepping and recording [s].
  double real_time_factor = 0.0;  ///< sim_time_s / wall_time_s.
  int targets_total = 0;          ///< Mission waypoints.
  int targets_reached = 0;
  int targets_missed = 0;
  TetherBackend backend = TetherBackend::kOde;
  TrackingMode tracking = TrackingMode::kWaypoints;  ///< The tracking used (kAuto resolved).
  double step_s = 0.0;                               ///< Physics step [s].
  long long steps = 0;                               ///< Physics steps taken.
  /// Shortest step the tether backend took [s]: step_s, or shorter sub-steps of the exact
  /// backend where the tether's tension needed them.
  double tether_step_min_s = 0.0;
  /// Longest step the tether took [s]: step_s, or the exact chain's own longer step where it
  /// runs ahead of the world.
  double tether_step_max_s = 0.0;
  std::string message;  ///< Why it stopped when not completed (the divergence's step and reason).
};

/// Options of one run beyond the model.
struct SimulationOptions {
  /// UAV start [m]; default on the platform. Within platform_radius of it means on the platform.
  std::optional<Eigen::Vector3d> uav_start;
  /// Hanging tether at start [m]; default the initial free elements (raised to 1.05 x the
  /// outlet-to-UAV distance when that is longer).
  std::optional<double> deployed_length;
  /// Tether shape at start, at rest: the physical joints k <= LastHangingJoint of the hanging
  /// length (joint 0 at the UAV's start), then the outlet. Default: for an airborne UAV the
  /// static catenary (CatenaryStart), else a V (VShapeJoints).
  std::optional<std::vector<Eigen::Vector3d>> initial_joints;
  std::unique_ptr<UavController> uav_controller;      ///< Null: the default controller.
  std::unique_ptr<UgvController> ugv_controller;      ///< Null: the default controller.
  std::unique_ptr<WinchController> winch_controller;  ///< Null: the default controller.
  CommandSource* commands = nullptr;  ///< Live commands, polled at the robot recording rate.
  std::function<bool()> should_stop;  ///< Polled every 100 steps; true stops as interrupted.
};

/// One run: build, then Step until the status is not kRunning.
class Simulation {
 public:
  /// Builds the world. Throws InputError for an invalid mission, an unavailable backend, or
  /// trajectory tracking of a mission without times (or whose times do not make a TimeLaw).
  Simulation(const Model& model, const Mission& mission, SimulationOptions options = {});
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// One physics step of model.sim.step_s; returns the status after it.
  SimStatus Step();
  /// Marks the run interrupted (from outside, e.g. a signal).
  void Interrupt();

  SimStatus status() const;
  double time() const;  ///< Simulated time [s].
  long long steps() const;
  UavState uav() const;
  UgvState ugv() const;
  WinchState winch() const;
  /// Waypoint being tracked (== waypoints when done).
  int waypoint() const;
  /// The tracking this run uses (kAuto resolved).
  TrackingMode tracking() const;
  /// Trajectory tracking: the time of the law now [s], from when waypoint 0 was reached;
  /// nothing before that and when tracking waypoints.
  std::optional<double> law_time() const;
  UavRow uav_row() const;
  UgvRow ugv_row() const;
  /// Every joint of the tether, hanging and coiled, joint 0 at the UAV.
  void TetherJoints(std::vector<TetherJointRow>* joints) const;
  /// Events since the last call, in order.
  std::vector<EventRow> TakeEvents();
  /// Status, times and targets so far (wall time left 0).
  SimSummary summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Runs to the end, streaming rows to `recorder` (may be null) at model.sim's rates, pacing to
/// the wall clock when model.sim.realtime.
SimSummary Simulate(const Model& model,
                    const Mission& mission,
                    SimulationOptions options,
                    Recorder* recorder);

}  // namespace marsupial::sim
