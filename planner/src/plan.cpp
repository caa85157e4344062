// Plan: start and goal checks, the sampling search, densifying, optimising and re-checking.
#include "marsupial/planner/plan.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>
#include <sstream>

#include "marsupial/maps/clearance.hpp"

#include "drivable_field.hpp"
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
    case StateStatus::kTetherBlocked:
      return "no tether length up to " + Format(options.max_tether_length) +
             " m keeps the tether " + Format(options.tether_clearance) + " m from the obstacles";
  }
  return "";
}

std::vector<VerifyWaypoint> ToVerify(const std::vector<PlannedWaypoint>& waypoints) {
  std::vector<VerifyWaypoint> out;
  for (const PlannedWaypoint& w : waypoints) {
    out.push_back(
        {.p_WG = w.p_WG, .yaw_WG = w.yaw_WG, .p_WA = w.p_WA, .tether_length = w.tether_length});
  }
  return out;
}

// Headings along the UGV path: the direction of the next move, held while the UGV stands.
std::vector<PlannedWaypoint> ToWaypoints(const Trajectory& trajectory, double start_yaw) {
  std::vector<PlannedWaypoint> out;
  double yaw = start_yaw;
  double time = 0.0;
  for (std::size_t i = 0; i < trajectory.points.size(); ++i) {
    const TrajectoryPoint& p = trajectory.points[i];
    if (i > 0) time += trajectory.dt[i - 1];
    if (i + 1 < trajectory.points.size()) {
      const Eigen::Vector2d step = (trajectory.points[i + 1].p_WG - p.p_WG).head<2>();
      if (step.norm() > 0.02 && i > 0) yaw = std::atan2(step.y(), step.x());
    }
    out.push_back({.p_WG = p.p_WG,
                   .yaw_WG = yaw,
                   .p_WA = p.p_WA,
                   .tether_length = p.tether_length,
                   .time_s = time});
  }
  return out;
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
  figures.clearance = report.minimum;
  figures.violations = report.violations.size();
  return figures;
}

// Smallest clearance beyond the required one over UGV, UAV and tether [m].
double WorstMargin(const Clearances& c, const VerifyOptions& options) {
  double margin = std::min(c.uav - options.uav_clearance, c.tether - options.tether_clearance);
  if (options.check_ugv) margin = std::min(margin, c.ugv - options.ugv_clearance);
  return margin;
}

// The field check of a whole trajectory with its own tether lengths.
bool TrajectoryValid(const Trajectory& trajectory, const FeasibilityChecker& checker) {
  std::vector<StateCheck> states;
  for (const TrajectoryPoint& p : trajectory.points) {
    StateCheck s;
    s.p_WG = p.p_WG;
    s.p_WO = checker.Outlet(p.p_WG);
    s.p_WA = p.p_WA;
    s.tether_length = p.tether_length;
    states.push_back(s);
  }
  for (std::size_t i = 1; i < states.size(); ++i) {
    if (!checker.CheckMotion(states[i - 1], states[i])) return false;
  }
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
    case PlanStatus::kNoSolution:
      return "no_solution";
    case PlanStatus::kVerificationFailed:
      return "verification_failed";
  }
  return "";
}

VerifyOptions MakeVerifyOptions(const Scenario& scenario) {
  VerifyOptions options;
  options.ugv_clearance = scenario.robot.ugv.clearance;
  options.uav_clearance = scenario.robot.uav.clearance;
  options.tether_clearance = scenario.tether.clearance;
  options.ugv_body_size = scenario.robot.ugv.body_size;
  options.p_GO = scenario.robot.winch.p_GO;
  options.weight_per_length = scenario.tether.WeightPerLength();
  return options;
}

PlanResult Plan(const Scenario& scenario, const maps::World& world) {
  const auto t_start = Clock::now();
  FeasibilityOptions options =
      MakeFeasibilityOptions(scenario.robot, scenario.tether, scenario.planner);
  options.margin = 0.5 * world.field.resolution();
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

  // Goal configurations: the UGV where it starts, under the goal, on the way, and around it.
  std::vector<JointState> goal_states;
  {
    std::mt19937_64 rng(scenario.seed);
    const Eigen::Vector2d goal_xy = goal.head<2>();
    std::vector<Eigen::Vector2d> candidates = {start_xy, goal_xy};
    for (const double f : {0.25, 0.5, 0.75})
      candidates.push_back(start_xy + f * (goal_xy - start_xy));
    const double radius = std::min(0.8 * options.max_tether_length, 6.0);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int attempt = 0; attempt < kGoalAttempts && goal_states.size() < kGoalStates; ++attempt) {
      Eigen::Vector2d xy;
      if (static_cast<std::size_t>(attempt) < candidates.size()) {
        xy = candidates[attempt];
      } else {
        const double r = radius * std::sqrt(unit(rng));
        const double phi = 2.0 * M_PI * unit(rng);
        xy = goal_xy + r * Eigen::Vector2d(std::cos(phi), std::sin(phi));
      }
      if (checker.CheckState(xy, goal).status == StateStatus::kValid) {
        goal_states.push_back({xy, goal});
      }
    }
  }
  if (goal_states.empty()) {
    return Refuse(PlanStatus::kGoalUnreachable,
                  "no UGV position on the drivable ground within reach gives a tether that keeps " +
                      Format(options.tether_clearance) + " m from the obstacles to the UAV goal " +
                      Format(goal));
  }

  // The sampling search.
  SamplingProblem problem;
  const maps::Box ugv_box = world.workspace.Intersection(world.ground.bounds());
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
  problem.state_valid = [&](const JointState& s) {
    return checker.CheckState(s.ugv, s.uav).status == StateStatus::kValid;
  };
  problem.motion_valid = [&](const JointState& a, const JointState& b) {
    const StateCheck from = checker.CheckState(a.ugv, a.uav);
    const StateCheck to = checker.CheckState(b.ugv, b.uav);
    return from.status == StateStatus::kValid && to.status == StateStatus::kValid &&
           checker.CheckMotion(from, to);
  };
  const SamplingResult search = RunSamplingSearch(problem);

  PlanResult result;
  result.iterations = search.iterations;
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
  {
    std::vector<StateCheck> states;
    for (const JointState& s : search.path) states.push_back(checker.CheckState(s.ugv, s.uav));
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
    }
  }
  const MotionLimits limits = MakeMotionLimits(scenario.robot);
  input.dt = TimeAtLimits(input.points, limits);
  const double start_yaw = scenario.start.yaw_WG;
  std::vector<PlannedWaypoint> input_waypoints = ToWaypoints(input, start_yaw);
  const VerifyReport input_report =
      VerifyPath(ToVerify(input_waypoints), world.obstacles, world.collision, verify_options);
  result.before = Figures(input, input_report);
  result.after = result.before;
  result.planning_time_s = Seconds(t_start);

  // Optimise and keep the result only when it passes both checks and is no worse.
  const auto t_optimize = Clock::now();
  Trajectory output = input;
  std::vector<PlannedWaypoint> output_waypoints = input_waypoints;
  VerifyReport output_report = input_report;
  if (scenario.optimizer.enabled && input.points.size() >= 3) {
    result.optimized = true;
    const DrivableField drivable = DrivableField::Build(
        world.ground, world.workspace, std::max(world.ground.resolution(), 0.05));
    const OptimizerOutcome outcome =
        OptimizeTrajectory(input, world, drivable, options, limits, scenario.optimizer);
    if (!outcome.usable) {
      result.optimization_note = "kept the sampled path: " + outcome.message;
    } else {
      const std::vector<PlannedWaypoint> candidate = ToWaypoints(outcome.trajectory, start_yaw);
      const VerifyReport report =
          VerifyPath(ToVerify(candidate), world.obstacles, world.collision, verify_options);
      const bool field_valid = TrajectoryValid(outcome.trajectory, checker);
      const double margin_in = WorstMargin(input_report.minimum, verify_options);
      const double margin_out = WorstMargin(report.minimum, verify_options);
      if (!report.ok()) {
        result.optimization_note = "kept the sampled path: the optimised one has " +
                                   std::to_string(report.violations.size()) +
                                   " violation(s), first: " + report.violations[0].reason;
      } else if (!field_valid) {
        result.optimization_note =
            "kept the sampled path: the optimised one fails the motion check (swept tether or "
            "drivable ground)";
      } else if (input_report.ok() && margin_out < margin_in) {
        result.optimization_note =
            "kept the sampled path: the optimised one has a lower minimum "
            "clearance margin (" +
            Format(margin_out) + " m < " + Format(margin_in) + " m)";
      } else {
        output = outcome.trajectory;
        output_waypoints = candidate;
        output_report = report;
        result.optimized_kept = true;
        result.optimization_note = "optimised: " + outcome.message;
      }
    }
    result.after = Figures(output, output_report);
  } else {
    result.optimization_note = "optimiser disabled";
  }
  result.optimization_time_s = Seconds(t_optimize);
  result.unknown_fraction = UnknownFraction(output, world.map);

  if (!output_report.ok()) {
    result.status = PlanStatus::kVerificationFailed;
    result.reason = "the path fails the exact check: " + output_report.violations[0].reason;
    return result;
  }
  result.status = PlanStatus::kSolved;
  result.reason = "UAV within " + Format(scenario.goal.tolerance) + " m of " + Format(goal);
  result.waypoints = std::move(output_waypoints);
  return result;
}

}  // namespace marsupial::planner
