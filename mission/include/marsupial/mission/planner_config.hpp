// PlannerConfig: which sampling planner runs, how long, and what its cost weighs.
#pragma once

#include <array>
#include <string_view>
#include <utility>

#include "marsupial/mission/enum_names.hpp"

namespace marsupial {

/// The sampling planner, by its OMPL name.
enum class PlannerKind { kRrtStar, kRrtConnect, kPrmStar, kBitStar, kInformedRrtStar };

template <>
struct EnumNames<PlannerKind> {
  static constexpr std::array<std::pair<PlannerKind, std::string_view>, 5> kNames{{
      {PlannerKind::kRrtStar, "rrtstar"},
      {PlannerKind::kRrtConnect, "rrtconnect"},
      {PlannerKind::kPrmStar, "prmstar"},
      {PlannerKind::kBitStar, "bitstar"},
      {PlannerKind::kInformedRrtStar, "informedrrtstar"},
  }};
};

/// When planning stops (the time limit applies in every mode).
enum class StopRule {
  kTimeLimit,   ///< Run until time_limit.
  kConverged,   ///< After the first solution, once the cost improves by less than
                ///< convergence_ratio over convergence_window_s.
  kIterations,  ///< After `iterations` planner iterations (deterministic).
};

template <>
struct EnumNames<StopRule> {
  static constexpr std::array<std::pair<StopRule, std::string_view>, 3> kNames{{
      {StopRule::kTimeLimit, "time_limit"},
      {StopRule::kConverged, "converged"},
      {StopRule::kIterations, "iterations"},
  }};
};

/// The sampling planner's settings: the `planner` block of a scenario.
struct PlannerConfig {
  PlannerKind planner = PlannerKind::kRrtStar;  ///< Which planner.
  double time_limit_s = 30.0;                   ///< Wall-time limit [s], > 0.
  StopRule stop_rule = StopRule::kConverged;    ///< When to stop before the time limit.
  int iterations = 5000;                        ///< Iterations for kIterations, >= 1.
  double convergence_ratio = 0.01;         ///< Relative cost improvement counted as progress, > 0.
  double convergence_window_s = 0.5;       ///< Window for that improvement [s], > 0.
  double ugv_cost_weight = 1.0;            ///< Cost per metre of UGV path, >= 0.
  double uav_cost_weight = 1.0;            ///< Cost per metre of UAV path, >= 0; not both zero.
  double motion_check_resolution = 0.05;   ///< Spacing of checked states along a motion [m], > 0.
  double length_search_tolerance = 0.005;  ///< Precision of the tether length search [m], > 0.
  /// Plan tether lengths that keep the tether clearance, and the tether slack, for every state
  /// within the tracking tolerances below (docs/planner.md).
  bool robust_lengths = true;
  double uav_tracking_tolerance = 0.1;      ///< UAV anywhere within this of its plan [m], >= 0.
  double length_tracking_tolerance = 0.05;  ///< Length within this of its plan [m], >= 0.

  /// Throws InputError naming the first field that breaks its rule.
  void Validate() const;
  bool operator==(const PlannerConfig&) const = default;
};

template <class V>
void VisitFields(PlannerConfig& c, V&& v) {
  v("planner", c.planner);
  v("time_limit", c.time_limit_s);
  v("stop_rule", c.stop_rule);
  v("iterations", c.iterations);
  v("convergence_ratio", c.convergence_ratio);
  v("convergence_window", c.convergence_window_s);
  v("ugv_cost_weight", c.ugv_cost_weight);
  v("uav_cost_weight", c.uav_cost_weight);
  v("motion_check_resolution", c.motion_check_resolution);
  v("length_search_tolerance", c.length_search_tolerance);
  v("robust_lengths", c.robust_lengths);
  v("uav_tracking_tolerance", c.uav_tracking_tolerance);
  v("length_tracking_tolerance", c.length_tracking_tolerance);
}

}  // namespace marsupial
