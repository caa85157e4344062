// Plan: start and goal checks, the sampling search, densifying, optimising and re-checking.
#include "marsupial/planner/plan.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <random>
#include <sstream>
#include <unordered_map>

#include <Eigen/Geometry>

#include "marsupial/maps/clearance.hpp"
#include "marsupial/planner/tether_search.hpp"

#include "corner_stops.hpp"
#include "drivable_field.hpp"
#include "law_timing.hpp"
#include "length_repair.hpp"
#include "sampling_search.hpp"
#include "trajectory_optimizer.hpp"

namespace marsupial::planner {
namespace {

using Clock = std::chrono::steady_clock;

// Waypoints of the output are at most this far apart (UGV or UAV) [m].
constexpr double kWaypointSpacing = 0.5;
// Goal configurations tried and kept.
constexpr int kGoalAttempts = 400;
constexpr std::size_t kGoalStates = 12;
// Draws of a drivable point per random goal candidate, until one is close enough to the goal.
constexpr int kGoalDraws = 200;
// Longest motion the tree planners add at once [m of UGV + UAV displacement].
constexpr double kRange = 1.5;

double Seconds(Clock::time_point since) {
  return std::chrono::duration<double>(Clock::now() - since).count();
}

std::string Format(const Eigen::Vector3d& p) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return out.str();
}

std::string Format(double value) {
  std::ostringstream out;
  out.precision(2);
  out << std::fixed << value;
  return out.str();
}

PlanResult Refuse(PlanStatus status, std::string reason) {
  PlanResult result;
  result.status = status;
  result.reason = std::move(reason);
  return result;
}

std::string StateProblem(const StateCheck& check, const FeasibilityOptions& options) {
  switch (check.status) {
    case StateStatus::kValid:
      return "valid";
    case StateStatus::kUgvNotDrivable:
      return "no drivable ground under the UGV";
    case StateStatus::kUgvTooClose:
      return "UGV body " + Format(check.clearance.ugv) + " m from the obstacles, below " +
             Format(options.ugv_clearance) + " m";
    case StateStatus::kUavOutsideWorkspace:
      return "UAV outside the workspace";
    case StateStatus::kUavTooClose:
      return "UAV " + Format(check.clearance.uav) + " m from the obstacles, below " +
             Format(options.uav_clearance) + " m";
    case StateStatus::kUavTooLow:
      return "UAV centre less than " + Format(options.uav_ground_clearance) +
             " m above the ground (its radius plus " + Format(kUavGroundMargin) + " m)";
    case StateStatus::kTetherBlocked:
      return "no tether length up to " + Format(options.max_tether_length) +
             " m keeps the tether " + Format(options.tether_clearance) + " m from the obstacles";
    case StateStatus::kTetherTooTense:
      return "every tether length that keeps the clearance pulls the UAV beyond "
             "tether.max_tension or its thrust share";
  }
  return "";
}

std::vector<Waypoint> ToVerify(const std::vector<PlannedWaypoint>& waypoints) {
  std::vector<Waypoint> out;
  out.reserve(waypoints.size());
  for (const PlannedWaypoint& w : waypoints) {
    out.push_back({.p_WG = w.p_WG,
                   .yaw_WG = w.yaw_WG,
                   .p_WA = w.p_WA,
                   .tether_length = w.tether_length,
                   .time_s = w.time_s});
  }
  return out;
}

// The holonomic UGV keeps its start heading, the one its body was checked at. Times: the
// trajectory's, stretched where its time law would break a limit of the robots.
std::vector<PlannedWaypoint> ToWaypoints(const Trajectory& trajectory,
                                         double yaw,
                                         const RobotConfig& robot) {
  Mission mission;
  double time = 0.0;
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const TrajectoryPoint& p = trajectory.points[i];
    if (i > 0) time += trajectory.dt[i - 1];
    mission.waypoints.push_back({.p_WG = p.p_WG,
                                 .yaw_WG = yaw,
                                 .p_WA = p.p_WA,
                                 .tether_length = p.tether_length,
                                 .time_s = time});
  }
  StretchToLimits(&mission, robot);
  std::vector<PlannedWaypoint> out;
  for (const Waypoint& w : mission.waypoints) {
    out.push_back({.p_WG = w.p_WG,
                   .yaw_WG = w.yaw_WG,
                   .p_WA = w.p_WA,
                   .tether_length = w.tether_length,
                   .time_s = *w.time_s});
  }
  return out;
}

// The tensions each waypoint's catenary predicts at the UAV and at the outlet.
void AddPredictedTensions(std::vector<PlannedWaypoint>& waypoints,
                          const Eigen::Vector3d& p_GO,
                          double weight_per_length) {
  for (PlannedWaypoint& w : waypoints) {
    const TetherLoad load = PredictTetherLoad({.p_WO = UgvPointInWorld(w.p_WG, w.yaw_WG, p_GO),
                                               .p_WA = w.p_WA,
                                               .length = w.tether_length,
                                               .weight_per_length = weight_per_length,
                                               .ground_z = w.p_WG.z()});
    w.predicted_tension_uav_n = load.tension_uav;
    w.predicted_tension_outlet_n = load.tension_outlet;
  }
}

PathFigures Figures(const Trajectory& trajectory, const VerifyReport& report) {
  PathFigures figures;
  figures.min_tether_length = std::numeric_limits<double>::infinity();
  figures.max_tether_length = 0.0;
  std::vector<Eigen::Vector3d> ugv;
  std::vector<Eigen::Vector3d> uav;
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const TrajectoryPoint& p = trajectory.points[i];
    if (i > 0) {
      figures.ugv_length += (p.p_WG - trajectory.points[i - 1].p_WG).norm();
      figures.uav_length += (p.p_WA - trajectory.points[i - 1].p_WA).norm();
    }
    figures.min_tether_length = std::min(figures.min_tether_length, p.tether_length);
    figures.max_tether_length = std::max(figures.max_tether_length, p.tether_length);
    ugv.push_back(p.p_WG);
    uav.push_back(p.p_WA);
  }
  for (const double dt : trajectory.dt) figures.duration_s += dt;
  figures.turning_angle = TurningAngle(ugv) + TurningAngle(uav);
  figures.smoothness = TurningCost(ugv) + TurningCost(uav);
  figures.clearance = report.minimum;
  figures.min_slack_ratio = report.min_slack_ratio;
  figures.violations = report.violations.size();
  return figures;
}

// Smallest clearance beyond the required one over UGV, UAV and tether [m].
double WorstMargin(const Clearances& c, const VerifyOptions& options) {
  double margin = std::min(c.uav - options.uav_clearance, c.tether - options.tether_clearance);
  if (options.check_ugv) margin = std::min(margin, c.ugv - options.ugv_clearance);
  return margin;
}

// input + alpha (optimised - input) per waypoint: the UGV on the ground below, lengths at least
// the minimum slack, times at the limits; nullopt when a UGV position has no ground.
std::optional<Trajectory> Blend(const Trajectory& input,
                                const Trajectory& optimised,
                                double alpha,
                                const FeasibilityChecker& checker,
                                const MotionLimits& limits) {
  if (alpha >= 1.0) return optimised;
  const FeasibilityOptions& o = checker.options();
  Trajectory out = input;
  for (std::size_t i = 1; i < input.points.size(); ++i) {
    const TrajectoryPoint& a = input.points[i];
    const TrajectoryPoint& b = optimised.points[i];
    TrajectoryPoint& p = out.points[i];
    const Eigen::Vector2d xy = a.p_WG.head<2>() + alpha * (b.p_WG - a.p_WG).head<2>();
    const std::optional<double> z = checker.GroundHeight(xy, out.points[i - 1].p_WG.z());
    if (!z) return std::nullopt;
    p.p_WG = Eigen::Vector3d(xy.x(), xy.y(), *z);
    p.p_WA = a.p_WA + alpha * (b.p_WA - a.p_WA);
    const double distance = (p.p_WA - checker.Outlet(p.p_WG, o.ugv_yaw)).norm();
    p.tether_length = std::max({a.tether_length + alpha * (b.tether_length - a.tether_length),
                                o.min_slack_ratio * distance,
                                o.min_tether_length});
  }
  for (std::size_t j = 0; j < out.dt.size(); ++j) {
    out.dt[j] = input.dt[j] + alpha * (optimised.dt[j] - input.dt[j]);
  }
  EnforceSpeedLimits(out, limits);
  return out;
}

// The field check of a whole trajectory with its own tether lengths.
bool TrajectoryValid(const Trajectory& trajectory, const FeasibilityChecker& checker) {
  std::vector<StateCheck> states;
  for (const TrajectoryPoint& p : trajectory.points) {
    StateCheck s;
    s.p_WG = p.p_WG;
    s.p_WO = checker.Outlet(p.p_WG, checker.options().ugv_yaw);
    s.p_WA = p.p_WA;
    s.tether_length = p.tether_length;
    states.push_back(s);
  }
  for (std::size_t i = 1; i < states.size(); ++i) {
    if (!checker.CheckMotion(states[i - 1], states[i])) return false;
  }
  return true;
}

// Checked states by their exact coordinates: the planners ask about the same states again and
// again (as a sample, then as the ends of each motion). Safe across threads (PRM* grows its
// roadmap in a second one).
class StateCache {
 public:
  explicit StateCache(const FeasibilityChecker& checker) : checker_(checker) {}
  /// Sets the check of `s` (a start or goal state with its exact tether).
  void Insert(const JointState& s, const StateCheck& check) {
    const std::lock_guard<std::mutex> lock(mutex_);
    const Key key{s.ugv.x(), s.ugv.y(), s.uav.x(), s.uav.y(), s.uav.z()};
    map_[key] = check;
    pinned_.push_back(key);
  }
  StateCheck Check(const JointState& s) const {
    const Key key{s.ugv.x(), s.ugv.y(), s.uav.x(), s.uav.y(), s.uav.z()};
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (const auto it = map_.find(key); it != map_.end()) return it->second;
    }
    StateCheck check = checker_.CheckState(s.ugv, s.uav);
    const std::lock_guard<std::mutex> lock(mutex_);
    if (map_.size() >= kCapacity) {
      // Keep the inserted states, drop the rest.
      std::unordered_map<Key, StateCheck, Hash> kept;
      for (const Key& k : pinned_) kept.emplace(k, map_.at(k));
      map_ = std::move(kept);
    }
    map_.emplace(key, check);
    return check;
  }

 private:
  static constexpr std::size_t kCapacity = 100000;
  using Key = std::array<double, 5>;
  struct Hash {
    std::size_t operator()(const Key& key) const {
      std::size_t h = 0;
      for (const double v : key) h = h * 1000003u ^ std::hash<double>{}(v);
      return h;
    }
  };
  const FeasibilityChecker& checker_;
  mutable std::mutex mutex_;
  mutable std::unordered_map<Key, StateCheck, Hash> map_;
  std::vector<Key> pinned_;
};

// Smallest exact distance from the tether polyline to the voxels, searched up to `cap` [m].
double ExactTetherClearance(const std::vector<Eigen::Vector3d>& points,
                            const maps::OccupancyMap& obstacles,
                            double cap) {
  double clearance = cap;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    clearance = std::min(
        clearance, maps::ExactSegmentClearance(obstacles, points[k], points[k + 1], clearance));
  }
  return clearance;
}

// Lengthens the tether of a valid state until its exact clearance (the voxels, as VerifyPath
// sees them, over the tracking tolerances with robust lengths) keeps the required one: the start
// and the goal states are the path's ends and get no interpolation margin. False when no length
// up to the maximum does.
bool MakeTetherExact(StateCheck& state,
                     const FeasibilityChecker& checker,
                     const maps::OccupancyMap& obstacles,
                     const VerifyOptions& verify_options) {
  const FeasibilityOptions& o = checker.options();
  const auto margin = [&](double length) {
    if (o.robust) {
      VerifyOptions v = verify_options;
      v.check_ugv = false;
      const VerifyReport report = VerifyPath(
          {{.p_WG = state.p_WG, .yaw_WG = o.ugv_yaw, .p_WA = state.p_WA, .tether_length = length}},
          obstacles,
          v);
      return std::min(report.min_length_excess,
                      report.minimum.tether - (o.tether_clearance + 0.005));
    }
    const std::vector<Eigen::Vector3d> points =
        checker.TetherPoints(state.p_WO, state.p_WA, length, state.p_WG.z());
    // 5 mm for the exact check's own, coarser polyline.
    return ExactTetherClearance(points, obstacles, o.tether_clearance + 0.05) -
           (o.tether_clearance + 0.005);
  };
  if (margin(state.tether_length) >= 0.0) return true;
  TetherSearchOptions search;
  search.tolerance = o.length_tolerance;
  const TetherSearchResult found =
      FindShortestTether(margin, state.tether_length, o.max_tether_length, search);
  if (!found.found) return false;
  state.tether_length = found.length;
  return true;
}

double UnknownFraction(const Trajectory& trajectory, const maps::OccupancyMap& map) {
  std::size_t unknown = 0;
  std::size_t total = 0;
  for (std::size_t i = 1; i < trajectory.points.size(); ++i) {
    const Eigen::Vector3d& a = trajectory.points[i - 1].p_WA;
    const Eigen::Vector3d& b = trajectory.points[i].p_WA;
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / 0.05)));
    for (int k = 0; k < steps; ++k) {
      ++total;
      if (map.Query(a + (b - a) * (static_cast<double>(k) / steps)) ==
          maps::OccupancyMap::Cell::kUnknown) {
        ++unknown;
      }
    }
  }
  return total == 0 ? 0.0 : static_cast<double>(unknown) / static_cast<double>(total);
}

}  // namespace

const char* ToString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kStartNotDrivable:
      return "start_not_drivable";
    case PlanStatus::kStartOutsideWorkspace:
      return "start_outside_workspace";
    case PlanStatus::kStartInCollision:
      return "start_in_collision";
    case PlanStatus::kGoalOutsideWorkspace:
      return "goal_outside_workspace";
    case PlanStatus::kGoalInCollision:
      return "goal_in_collision";
    case PlanStatus::kGoalUnreachable:
      return "goal_unreachable";
    case PlanStatus::kTetherTooTense:
      return "tether_too_tense";
    case PlanStatus::kNoSolution:
      return "no_solution";
    case PlanStatus::kVerificationFailed:
      return "verification_failed";
    case PlanStatus::kInterrupted:
      return "interrupted";
  }
  return "";
}

VerifyOptions MakeVerifyOptions(const Scenario& scenario) {
  VerifyOptions options;
  options.ugv_clearance = scenario.robot.ugv.clearance;
  options.uav_clearance = scenario.robot.uav.clearance;
  options.tether_clearance = scenario.tether.clearance;
  options.ugv_body = maps::UgvBody::Of(scenario.robot.ugv);
  options.p_GO = scenario.robot.winch.p_GO;
  options.weight_per_length = scenario.tether.WeightPerLength();
  if (scenario.planner.robust_lengths) {
    options.robust = TrackingTolerances{.uav = scenario.planner.uav_tracking_tolerance,
                                        .length = scenario.planner.length_tracking_tolerance};
  }
  options.max_tension = scenario.tether.max_tension;
  options.loads =
      MakeFeasibilityOptions(scenario.robot, scenario.tether, scenario.planner).uav_loads;
  return options;
}

PlanResult Plan(const Scenario& scenario,
                const maps::World& world,
                const PlanOptions& plan_options) {
  const auto t_start = Clock::now();
  FeasibilityOptions options =
      MakeFeasibilityOptions(scenario.robot, scenario.tether, scenario.planner);
  options.margin = 0.5 * world.field.resolution();
  options.ugv_yaw = scenario.start.yaw_WG;
  const VerifyOptions verify_options = MakeVerifyOptions(scenario);

  // The goal.
  const Eigen::Vector3d goal = scenario.goal.p_WA;
  if (!world.workspace.Contains(goal)) {
    return Refuse(PlanStatus::kGoalOutsideWorkspace,
                  "UAV goal " + Format(goal) + " outside the workspace " +
                      Format(world.workspace.min) + ".." + Format(world.workspace.max));
  }
  const double goal_clearance = maps::ExactPointClearance(world.obstacles, goal, 2.0);
  if (goal_clearance < options.uav_clearance) {
    return Refuse(PlanStatus::kGoalInCollision,
                  "UAV goal " + Format(goal) + " is " + Format(goal_clearance) +
                      " m from the obstacles, below the UAV clearance " +
                      Format(options.uav_clearance) + " m");
  }
  if (const std::optional<double> floor = world.ground.HeightBelow(goal.x(), goal.y(), goal.z());
      floor && goal.z() - *floor < options.uav_ground_clearance) {
    return Refuse(PlanStatus::kGoalInCollision,
                  "UAV goal " + Format(goal) + " is " + Format(goal.z() - *floor) +
                      " m above the ground, below the UAV's radius plus " +
                      Format(kUavGroundMargin) + " m (" + Format(options.uav_ground_clearance) +
                      " m)");
  }
  // The start.
  const Eigen::Vector2d start_xy = scenario.start.p_WG_xy;
  FeasibilityChecker exact_margin_checker(world, [&] {
    FeasibilityOptions o = options;
    o.margin = 0.0;
    return o;
  }());
  const std::optional<double> start_z = exact_margin_checker.GroundHeight(start_xy);
  if (!start_z) {
    return Refuse(PlanStatus::kStartNotDrivable,
                  "no drivable ground under the UGV start (" + Format(start_xy.x()) + ", " +
                      Format(start_xy.y()) + ")");
  }
  const Eigen::Vector3d start_uav =
      UavStartsOnPlatform(scenario.start, scenario.robot.winch, *start_z)
          ? StartPlatformPosition(scenario.start, scenario.robot.winch, *start_z)
          : *scenario.start.p_WA;
  if (!world.workspace.Contains(start_uav)) {
    return Refuse(PlanStatus::kStartOutsideWorkspace,
                  "UAV start " + Format(start_uav) + " outside the workspace " +
                      Format(world.workspace.min) + ".." + Format(world.workspace.max));
  }
  const StateCheck start_check = exact_margin_checker.CheckState(start_xy, start_uav);
  if (start_check.status == StateStatus::kUgvTooClose) {
    // The body's exact distance to the voxels at its heading, as VerifyPath measures it.
    const double exact = maps::UgvBodyClearance(
        world.obstacles, options.ugv_body, start_check.p_WG, options.ugv_yaw, 2.0);
    const std::string where = " at heading " + Format(options.ugv_yaw) + " rad";
    return Refuse(PlanStatus::kStartInCollision,
                  exact < options.ugv_clearance
                      ? "start: UGV body " + Format(exact) + " m from the obstacle voxels" + where +
                            ", below " + Format(options.ugv_clearance) + " m"
                      : "start: UGV body " + Format(exact) + " m from the obstacle voxels" + where +
                            ", but the distance field's bound " +
                            Format(start_check.clearance.ugv) + " m is below " +
                            Format(options.ugv_clearance) + " m");
  }
  if (start_check.status != StateStatus::kValid) {
    return Refuse(start_check.status == StateStatus::kUgvNotDrivable
                      ? PlanStatus::kStartNotDrivable
                      : PlanStatus::kStartInCollision,
                  "start: " + StateProblem(start_check, options));
  }

  // Plan with the margin unless the start or the goal leaves no room for it.
  if (FeasibilityChecker(world, options).CheckState(start_xy, start_uav).status !=
          StateStatus::kValid ||
      FeasibilityChecker(world, options).UavClearance(goal) <
          options.uav_clearance + options.margin) {
    options.margin = 0.0;
  }
  const FeasibilityChecker checker(world, options);
  StateCache states(checker);
  {
    StateCheck start_state = checker.CheckState(start_xy, start_uav);
    if (start_state.status == StateStatus::kValid &&
        !MakeTetherExact(start_state, checker, world.obstacles, verify_options)) {
      return Refuse(PlanStatus::kStartInCollision,
                    "start: no tether length up to " + Format(options.max_tether_length) +
                        " m keeps the tether " + Format(options.tether_clearance) +
                        " m from the obstacle voxels");
    }
    states.Insert({start_xy, start_uav}, start_state);
  }

  // Goal configurations: the UGV where it starts, under the goal, on the way, and around it.
  std::vector<JointState> goal_states;
  int too_tense = 0;
  {
    std::mt19937_64 rng(scenario.seed);
    const Eigen::Vector2d goal_xy = goal.head<2>();
    std::vector<Eigen::Vector2d> candidates = {start_xy, goal_xy};
    for (const double f : {0.25, 0.5, 0.75})
      candidates.push_back(start_xy + f * (goal_xy - start_xy));
    // Random candidates on the drivable ground: the first half within 6 m of the goal, the rest
    // anywhere within the tether's reach.
    const double near_radius = std::min(0.8 * options.max_tether_length, 6.0);
    const double reach = options.max_tether_length / options.min_slack_ratio;
    for (int attempt = 0; attempt < kGoalAttempts && goal_states.size() < kGoalStates; ++attempt) {
      Eigen::Vector2d xy;
      if (static_cast<std::size_t>(attempt) < candidates.size()) {
        xy = candidates[attempt];
      } else {
        const double radius = attempt < kGoalAttempts / 2 ? near_radius : reach;
        for (int draw = 0; draw < kGoalDraws; ++draw) {
          xy = world.ground.SampleDrivable(rng).head<2>();
          if ((xy - goal_xy).norm() <= radius) break;
        }
      }
      StateCheck goal_state = checker.CheckState(xy, goal);
      if (goal_state.status == StateStatus::kTetherTooTense) ++too_tense;
      if (goal_state.status == StateStatus::kValid &&
          MakeTetherExact(goal_state, checker, world.obstacles, verify_options)) {
        goal_states.push_back({xy, goal});
        states.Insert(goal_states.back(), goal_state);
      }
    }
  }
  if (goal_states.empty() && too_tense > 0) {
    return Refuse(PlanStatus::kTetherTooTense,
                  "at " + std::to_string(too_tense) + " UGV position(s) a tether that keeps " +
                      Format(options.tether_clearance) + " m from the obstacles to the UAV goal " +
                      Format(goal) + " pulls the UAV harder than tether.max_tension = " +
                      (options.max_tension ? Format(*options.max_tension) : std::string("-")) +
                      " N or " + Format(options.uav_loads ? options.uav_loads->thrust_share : 1.0) +
                      " of its thrust limit allows (over the tracking tolerances); none other "
                      "keeps the clearance");
  }
  if (goal_states.empty()) {
    return Refuse(PlanStatus::kGoalUnreachable,
                  "no UGV position on the drivable ground within reach gives a tether that keeps " +
                      Format(options.tether_clearance) + " m from the obstacles to the UAV goal " +
                      Format(goal));
  }

  // The sampling search.
  SamplingProblem problem;
  const Box ugv_box = world.workspace.Intersection(world.ground.bounds());
  problem.ugv_min = ugv_box.min.head<2>();
  problem.ugv_max = ugv_box.max.head<2>();
  problem.ugv_min = problem.ugv_min.cwiseMin(start_xy);
  problem.ugv_max = problem.ugv_max.cwiseMax(start_xy);
  problem.uav_min = world.workspace.min;
  problem.uav_max = world.workspace.max;
  problem.start = {start_xy, start_uav};
  problem.goal_states = goal_states;
  problem.goal_uav = goal;
  problem.goal_tolerance = scenario.goal.tolerance;
  problem.config = scenario.planner;
  problem.config.time_limit_s = std::max(0.01, scenario.planner.time_limit_s - Seconds(t_start));
  problem.range = kRange;
  problem.seed = static_cast<std::uint32_t>(scenario.seed ^ (scenario.seed >> 32));
  problem.sample_ugv = [&world](std::mt19937_64& rng) -> Eigen::Vector2d {
    return world.ground.SampleDrivable(rng).head<2>();
  };
  problem.state_valid = [&](const JointState& s) {
    return states.Check(s).status == StateStatus::kValid;
  };
  problem.motion_valid = [&](const JointState& a, const JointState& b) {
    const StateCheck from = states.Check(a);
    const StateCheck to = states.Check(b);
    return from.status == StateStatus::kValid && to.status == StateStatus::kValid &&
           checker.CheckMotion(from, to);
  };
  problem.should_stop = plan_options.should_stop;
  const SamplingResult search = RunSamplingSearch(problem);

  PlanResult result;
  result.iterations = search.iterations;
  if (search.stopped) {
    result.status = PlanStatus::kInterrupted;
    result.reason = "stopped during the search after " + Format(search.planning_time_s) + " s";
    result.planning_time_s = Seconds(t_start);
    return result;
  }
  if (!search.solved) {
    result.status = PlanStatus::kNoSolution;
    result.reason = "no path found in " + Format(search.planning_time_s) + " s (" +
                    std::to_string(search.iterations) + " iterations)";
    result.planning_time_s = Seconds(t_start);
    return result;
  }
  result.time_to_first_solution_s = search.time_to_first_solution_s;

  // Densify: tether lengths interpolated linearly, as the motion check assumed.
  Trajectory input;
  std::vector<std::size_t> corners;  // The search path's inner states.
  {
    const StateCache& cache = states;
    std::vector<StateCheck> states;
    for (const JointState& s : search.path) states.push_back(cache.Check(s));
    input.points.push_back({states[0].p_WG, states[0].p_WA, states[0].tether_length});
    for (std::size_t i = 1; i < states.size(); ++i) {
      const StateCheck& a = states[i - 1];
      const StateCheck& b = states[i];
      const double longest = std::max((b.p_WG - a.p_WG).norm(), (b.p_WA - a.p_WA).norm());
      const int pieces = std::max(1, static_cast<int>(std::ceil(longest / kWaypointSpacing)));
      for (int k = 1; k <= pieces; ++k) {
        const double t = static_cast<double>(k) / pieces;
        TrajectoryPoint p{
            .p_WG = a.p_WG + t * (b.p_WG - a.p_WG),
            .p_WA = a.p_WA + t * (b.p_WA - a.p_WA),
            .tether_length = a.tether_length + t * (b.tether_length - a.tether_length)};
        if (k < pieces) {
          p.p_WG.z() = checker.GroundHeight(p.p_WG.head<2>(), input.points.back().p_WG.z())
                           .value_or(p.p_WG.z());
        } else {
          p.p_WG = b.p_WG;
        }
        input.points.push_back(p);
      }
      if (i + 1 < states.size()) corners.push_back(input.points.size() - 1);
    }
  }
  const MotionLimits limits = MakeMotionLimits(scenario.robot);
  input.dt = TimeAtLimits(input.points, limits);
  // The sampled path as flown: held at its corners, so that its law keeps to the checked motions.
  const Trajectory sampled = StopAtCorners(input, corners, limits.min_dt);
  const double start_yaw = scenario.start.yaw_WG;
  const auto verify_waypoints = [&](const std::vector<PlannedWaypoint>& waypoints) {
    return VerifyPath(ToVerify(waypoints), world.obstacles, verify_options, &world.field);
  };
  // The exact check of a trajectory as it is flown: timed, along its time law.
  const auto verify_trajectory = [&](const Trajectory& t) {
    return verify_waypoints(ToWaypoints(t, start_yaw, scenario.robot));
  };
  std::vector<PlannedWaypoint> input_waypoints = ToWaypoints(sampled, start_yaw, scenario.robot);
  const VerifyReport input_report = verify_waypoints(input_waypoints);
  result.before = Figures(sampled, input_report);
  result.after = result.before;
  result.planning_time_s = Seconds(t_start);

  // Optimise and keep the result only when it passes both checks and is no worse.
  const auto t_optimize = Clock::now();
  Trajectory output = sampled;
  std::vector<PlannedWaypoint> output_waypoints = input_waypoints;
  VerifyReport output_report = input_report;
  if (scenario.optimizer.enabled && input.points.size() >= 3) {
    result.optimized = true;
    const DrivableField drivable = DrivableField::Build(
        world.ground, world.workspace, std::max(world.ground.resolution(), 0.05));
    // The optimiser places the outlet without a heading: give it the outlet at the plan's one.
    FeasibilityOptions optimizer_options = options;
    optimizer_options.p_GO =
        Eigen::AngleAxisd(options.ugv_yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix() *
        options.p_GO;
    // Straighten (partial shortcuts with the planner's checks), then solve.
    const Trajectory shortcut =
        scenario.optimizer.shortcut ? ShortcutTrajectory(input, checker, limits) : input;
    const auto find_violations = [&](const Trajectory& t) {
      std::vector<WaypointSpan> spans;
      for (const Violation& v : verify_trajectory(t).violations) {
        spans.push_back({.first = v.first_waypoint, .last = v.last_waypoint});
      }
      return spans;
    };
    const OptimizerOutcome outcome = OptimizeTrajectory(shortcut,
                                                        world,
                                                        drivable,
                                                        optimizer_options,
                                                        limits,
                                                        scenario.optimizer,
                                                        find_violations,
                                                        0.1,
                                                        plan_options.should_stop);
    if (ShouldStop(plan_options.should_stop)) {
      result.status = PlanStatus::kInterrupted;
      result.reason = "stopped during the optimisation";
      result.optimization_time_s = Seconds(t_optimize);
      return result;
    }
    bool shortened = false;
    for (std::size_t i = 0; i < input.points.size() && !shortened; ++i) {
      shortened = shortcut.points[i].p_WG != input.points[i].p_WG ||
                  shortcut.points[i].p_WA != input.points[i].p_WA;
    }
    // The optimised path, steps back towards the shortcut one, then the shortcut one: the first
    // that passes both checks and is no worse than the sampled path is kept.
    std::vector<double> alphas;
    if (outcome.usable) alphas = {1.0, 0.5, 0.25};
    if (shortened) alphas.push_back(0.0);
    std::string why = outcome.usable ? "" : outcome.message;
    const double margin_in = WorstMargin(input_report.minimum, verify_options);
    for (const double alpha : alphas) {
      const std::optional<Trajectory> blended =
          Blend(shortcut, outcome.trajectory, alpha, checker, limits);
      if (!blended) {
        why = "the optimised one leaves the ground";
        continue;
      }
      const std::vector<PlannedWaypoint> candidate =
          ToWaypoints(*blended, start_yaw, scenario.robot);
      const VerifyReport report = verify_waypoints(candidate);
      const PathFigures figures = Figures(*blended, report);
      // Better: at least 1 % shorter in time or 0.05 less turning cost; never 1 % longer.
      const bool faster = figures.duration_s < 0.99 * result.before.duration_s;
      const bool better = faster || figures.smoothness < result.before.smoothness - 0.05;
      const double margin_out = WorstMargin(report.minimum, verify_options);
      if (!report.ok()) {
        why = "the optimised one has " + std::to_string(report.violations.size()) +
              " violation(s), first: " + report.violations[0].reason;
      } else if (figures.duration_s > 1.01 * result.before.duration_s) {
        why = "the optimised one takes longer (" + Format(figures.duration_s) + " s > " +
              Format(result.before.duration_s) + " s)";
      } else if (!faster && figures.smoothness > result.before.smoothness + 0.05) {
        why = "the optimised one is no faster and turns more (turning cost " +
              Format(figures.smoothness) + " > " + Format(result.before.smoothness) + ")";
      } else if (!better && input_report.ok() && margin_out < margin_in - 0.01) {
        why =
            "the optimised one is no shorter or smoother and has a lower minimum clearance "
            "margin (" +
            Format(margin_out) + " m < " + Format(margin_in) + " m)";
      } else if (!TrajectoryValid(*blended, checker)) {
        why = "the optimised one fails the motion check (swept tether or drivable ground)";
      } else {
        output = *blended;
        output_waypoints = candidate;
        output_report = report;
        result.optimized_kept = true;
        result.optimization_note = alpha == 0.0  ? "shortcut only (" + why + ")"
                                   : alpha < 1.0 ? "optimised, step " + Format(alpha) +
                                                       " of the solver's: " + outcome.message
                                                 : "optimised: " + outcome.message;
        break;
      }
    }
    if (!result.optimized_kept) {
      result.optimization_note = why.empty() ? "kept the sampled path: nothing to shorten"
                                             : "kept the sampled path: " + why;
    }
    result.after = Figures(output, output_report);
  } else {
    result.optimization_note = "optimiser disabled";
  }
  result.optimization_time_s = Seconds(t_optimize);
  result.unknown_fraction = UnknownFraction(output, world.map);

  if (!output_report.ok()) {
    const std::optional<RepairedPath> repaired = RepairLengths(
        output, output_report, verify_trajectory, {.max_length = options.max_tether_length});
    if (repaired) {
      output = repaired->trajectory;
      output_waypoints = ToWaypoints(output, start_yaw, scenario.robot);
      output_report = repaired->report;
      result.after = Figures(output, output_report);
      result.lengths_repaired = true;
    }
  }
  if (!output_report.ok()) {
    result.status = PlanStatus::kVerificationFailed;
    result.reason = "the path fails the exact check: " + output_report.violations[0].reason;
    return result;
  }
  result.status = PlanStatus::kSolved;
  result.reason = "UAV within " + Format(scenario.goal.tolerance) + " m of " + Format(goal);
  AddPredictedTensions(output_waypoints, options.p_GO, options.weight_per_length);
  result.waypoints = std::move(output_waypoints);
  return result;
}

}  // namespace marsupial::planner
