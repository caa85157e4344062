// SamplingSearch: OMPL's sampling planners over joint UGV (x, y) + UAV (x, y, z) states.
#pragma once

#include <cstdint>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/mission/planner_config.hpp"
#include "marsupial/mission/stop_condition.hpp"

namespace marsupial::planner {

/// A joint configuration: UGV position on the ground plane and UAV position [m].
struct JointState {
  Eigen::Vector2d ugv = Eigen::Vector2d::Zero();
  Eigen::Vector3d uav = Eigen::Vector3d::Zero();
};

/// One query for the sampling planner; validity comes from the two callbacks.
struct SamplingProblem {
  Eigen::Vector2d ugv_min = Eigen::Vector2d::Zero();  ///< UGV sampling bounds [m].
  Eigen::Vector2d ugv_max = Eigen::Vector2d::Zero();
  Eigen::Vector3d uav_min = Eigen::Vector3d::Zero();  ///< UAV sampling bounds [m].
  Eigen::Vector3d uav_max = Eigen::Vector3d::Zero();
  JointState start;
  std::vector<JointState> goal_states;  ///< Valid states with the UAV at the goal; not empty.
  Eigen::Vector3d goal_uav = Eigen::Vector3d::Zero();
  double goal_tolerance = 0.15;  ///< A state with its UAV this close to goal_uav is a goal [m].
  PlannerConfig config;
  double range = 1.5;  ///< Longest motion added at once [m of UGV + UAV displacement].
  std::uint32_t seed = 1;
  /// Draws a UGV position for uniform samples (e.g. on the drivable ground); empty: uniform in
  /// the UGV bounds. Draws outside the bounds are drawn again.
  std::function<Eigen::Vector2d(std::mt19937_64&)> sample_ugv;
  std::function<bool(const JointState&)> state_valid;
  std::function<bool(const JointState&, const JointState&)> motion_valid;
  StopCondition should_stop;  ///< Ends the search early, with `stopped` set.
};

/// What the sampling planner returned.
struct SamplingResult {
  bool solved = false;  ///< An exact solution (UAV within the goal tolerance) was found.
  std::vector<JointState> path;
  double time_to_first_solution_s = -1.0;  ///< -1 when none was found.
  double planning_time_s = 0.0;
  long iterations = 0;   ///< Planner iterations (termination-condition checks).
  double cost = 0.0;     ///< Weighted UGV + UAV path length of `path`.
  bool stopped = false;  ///< The caller's stop condition ended the search.
};

/// Runs the configured OMPL planner on `problem` and returns a simplified path.
SamplingResult RunSamplingSearch(const SamplingProblem& problem);

}  // namespace marsupial::planner
