// The trajectory optimisation problem: parameter blocks, residual blocks, solve, post-process.
#include "trajectory_optimizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "cost_functors.hpp"

namespace marsupial::planner {
namespace {

// Parameter blocks of one waypoint.
struct Block {
  std::array<double, 2> ugv{};
  std::array<double, 3> uav{};
  std::array<double, 1> length{};
};

double PathLength(const std::vector<Eigen::Vector3d>& points) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) length += (points[i] - points[i - 1]).norm();
  return length;
}

}  // namespace

MotionLimits MakeMotionLimits(const RobotConfig& robot) {
  MotionLimits limits;
  limits.ugv_speed = robot.ugv.cruise_speed;
  limits.uav_speed = robot.uav.cruise_speed;
  limits.winch_rate = robot.winch.MaxPayoutRate();
  limits.ugv_accel = robot.ugv.max_accel;
  limits.uav_accel = robot.uav.max_accel;
  limits.winch_accel = robot.winch.drum_radius * robot.winch.max_accel;
  return limits;
}

std::vector<double> TimeAtLimits(const std::vector<TrajectoryPoint>& points,
                                 const MotionLimits& limits) {
  std::vector<double> dt;
  for (std::size_t i = 1; i < points.size(); ++i) {
    const TrajectoryPoint& a = points[i - 1];
    const TrajectoryPoint& b = points[i];
    dt.push_back(std::max({(b.p_WG - a.p_WG).head<2>().norm() / limits.ugv_speed,
                           (b.p_WA - a.p_WA).norm() / limits.uav_speed,
                           std::abs(b.tether_length - a.tether_length) / limits.winch_rate,
                           limits.min_dt}));
  }
  return dt;
}

void EnforceSpeedLimits(Trajectory& trajectory, const MotionLimits& limits) {
  const std::vector<double> needed = TimeAtLimits(trajectory.points, limits);
  for (std::size_t i = 0; i < needed.size(); ++i) {
    trajectory.dt[i] = std::max(trajectory.dt[i], needed[i]);
  }
}

double TurningAngle(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : points) {
    if (kept.empty() || (p - kept.back()).norm() > 1e-3) kept.push_back(p);
  }
  double angle = 0.0;
  for (std::size_t i = 1; i + 1 < kept.size(); ++i) {
    const Eigen::Vector3d u = (kept[i] - kept[i - 1]).normalized();
    const Eigen::Vector3d v = (kept[i + 1] - kept[i]).normalized();
    angle += std::atan2(u.cross(v).norm(), u.dot(v));
  }
  return angle;
}

double TurningCost(const std::vector<Eigen::Vector3d>& points) {
  std::vector<Eigen::Vector3d> kept;
  for (const Eigen::Vector3d& p : points) {
    if (kept.empty() || (p - kept.back()).norm() > 1e-3) kept.push_back(p);
  }
  double cost = 0.0;
  for (std::size_t i = 1; i + 1 < kept.size(); ++i) {
    const Eigen::Vector3d u = (kept[i] - kept[i - 1]).normalized();
    const Eigen::Vector3d v = (kept[i + 1] - kept[i]).normalized();
    cost += 1.0 - u.dot(v);
  }
  return cost;
}

OptimizerOutcome OptimizeTrajectory(const Trajectory& input,
                                    const maps::World& world,
                                    const DrivableField& drivable,
                                    const FeasibilityOptions& feasibility,
                                    const MotionLimits& limits,
                                    const OptimizerConfig& config,
                                    double buffer) {
  OptimizerOutcome outcome;
  outcome.trajectory = input;
  const std::size_t n = input.points.size();
  if (n < 3) {
    outcome.message = "fewer than 3 waypoints: nothing to optimise";
    return outcome;
  }
  const OptimizerWeights& w = config.weights;
  std::vector<Block> blocks(n);
  std::vector<double> dt = input.dt;
  const std::vector<double> dt_reference = TimeAtLimits(input.points, limits);
  std::vector<Eigen::Vector3d> ugv_path;
  std::vector<Eigen::Vector3d> uav_path;
  for (std::size_t i = 0; i < n; ++i) {
    const TrajectoryPoint& p = input.points[i];
    blocks[i].ugv = {p.p_WG.x(), p.p_WG.y()};
    blocks[i].uav = {p.p_WA.x(), p.p_WA.y(), p.p_WA.z()};
    blocks[i].length = {p.tether_length};
    ugv_path.push_back(p.p_WG);
    uav_path.push_back(p.p_WA);
  }
  const double ugv_spacing = PathLength(ugv_path) / static_cast<double>(n - 1);
  const double uav_spacing = PathLength(uav_path) / static_cast<double>(n - 1);

  ceres::Problem problem;
  const auto add = [&](ceres::CostFunction* cost, std::vector<double*> blocks_of) {
    problem.AddResidualBlock(cost, nullptr, blocks_of);
  };
  const double ugv_threshold =
      feasibility.ugv_radius + feasibility.ugv_clearance + feasibility.margin + buffer;
  const double uav_threshold = feasibility.uav_clearance + feasibility.margin + buffer;
  const double tether_threshold = feasibility.tether_clearance + feasibility.margin + buffer;

  for (std::size_t i = 0; i < n; ++i) {
    Block& b = blocks[i];
    const double z = input.points[i].p_WG.z();
    if (w.ugv_clearance > 0.0) {
      const double bottom = z + feasibility.ugv_ground_gap;
      const double top = z + feasibility.ugv_height;
      add(new ceres::AutoDiffCostFunction<UgvClearanceResidual<3>, 3, 2>(
              new UgvClearanceResidual<3>(world.field,
                                          {bottom, 0.5 * (bottom + top), top},
                                          ugv_threshold,
                                          w.ugv_clearance)),
          {b.ugv.data()});
    }
    if (w.ugv_traversability > 0.0) {
      add(new ceres::AutoDiffCostFunction<DrivableResidual, 1, 2>(
              new DrivableResidual(drivable, buffer, w.ugv_traversability)),
          {b.ugv.data()});
    }
    if (w.uav_clearance > 0.0) {
      add(new ceres::AutoDiffCostFunction<PointClearanceResidual, 1, 3>(
              new PointClearanceResidual(world.field, uav_threshold, w.uav_clearance)),
          {b.uav.data()});
    }
    if (w.tether_clearance > 0.0) {
      add(new ceres::AutoDiffCostFunction<TetherClearanceResidual,
                                          TetherClearanceResidual::kPoints,
                                          2,
                                          3,
                                          1>(new TetherClearanceResidual(
              world.field, z, feasibility.p_GO, tether_threshold, w.tether_clearance)),
          {b.ugv.data(), b.uav.data(), b.length.data()});
    }
    if (w.tether_length > 0.0) {
      add(new ceres::AutoDiffCostFunction<TetherLengthResidual, 2, 2, 3, 1>(
              new TetherLengthResidual{.z_ground = z,
                                       .p_GO = feasibility.p_GO,
                                       .min_slack_ratio = feasibility.min_slack_ratio,
                                       .max_length = feasibility.max_tether_length,
                                       .weight = w.tether_length}),
          {b.ugv.data(), b.uav.data(), b.length.data()});
    }
  }
  for (std::size_t j = 0; j + 1 < n; ++j) {
    Block& a = blocks[j];
    Block& b = blocks[j + 1];
    double* t = &dt[j];
    if (w.ugv_equal_spacing > 0.0) {
      add(new ceres::AutoDiffCostFunction<SpacingResidual<2>, 1, 2, 2>(
              new SpacingResidual<2>{.target = ugv_spacing, .weight = w.ugv_equal_spacing}),
          {a.ugv.data(), b.ugv.data()});
    }
    if (w.uav_equal_spacing > 0.0) {
      add(new ceres::AutoDiffCostFunction<SpacingResidual<3>, 1, 3, 3>(
              new SpacingResidual<3>{.target = uav_spacing, .weight = w.uav_equal_spacing}),
          {a.uav.data(), b.uav.data()});
    }
    if (w.time > 0.0) {
      add(new ceres::AutoDiffCostFunction<TimeResidual, 1, 1>(
              new TimeResidual{.weight = w.time / dt_reference[j]}),
          {t});
    }
    if (w.ugv_velocity > 0.0) {
      add(new ceres::AutoDiffCostFunction<VelocityResidual<2>, 1, 2, 2, 1>(new VelocityResidual<2>{
              .limit = limits.ugv_speed, .weight = w.ugv_velocity / limits.ugv_speed}),
          {a.ugv.data(), b.ugv.data(), t});
    }
    if (w.uav_velocity > 0.0) {
      add(new ceres::AutoDiffCostFunction<VelocityResidual<3>, 1, 3, 3, 1>(new VelocityResidual<3>{
              .limit = limits.uav_speed, .weight = w.uav_velocity / limits.uav_speed}),
          {a.uav.data(), b.uav.data(), t});
    }
    if (w.winch_rate > 0.0) {
      add(new ceres::AutoDiffCostFunction<VelocityResidual<1>, 1, 1, 1, 1>(new VelocityResidual<1>{
              .limit = limits.winch_rate, .weight = w.winch_rate / limits.winch_rate}),
          {a.length.data(), b.length.data(), t});
    }
  }
  for (std::size_t j = 1; j + 1 < n; ++j) {
    Block& a = blocks[j - 1];
    Block& b = blocks[j];
    Block& c = blocks[j + 1];
    if (w.ugv_smoothness > 0.0) {
      add(new ceres::AutoDiffCostFunction<SmoothnessResidual<2>, 2, 2, 2, 2>(
              new SmoothnessResidual<2>{.weight = w.ugv_smoothness}),
          {a.ugv.data(), b.ugv.data(), c.ugv.data()});
    }
    if (w.uav_smoothness > 0.0) {
      add(new ceres::AutoDiffCostFunction<SmoothnessResidual<3>, 3, 3, 3, 3>(
              new SmoothnessResidual<3>{.weight = w.uav_smoothness}),
          {a.uav.data(), b.uav.data(), c.uav.data()});
    }
    if (w.ugv_acceleration > 0.0) {
      add(new ceres::AutoDiffCostFunction<AccelerationResidual<2>, 1, 2, 2, 2, 1, 1>(
              new AccelerationResidual<2>{.limit = limits.ugv_accel,
                                          .weight = w.ugv_acceleration / limits.ugv_accel}),
          {a.ugv.data(), b.ugv.data(), c.ugv.data(), &dt[j - 1], &dt[j]});
    }
    if (w.uav_acceleration > 0.0) {
      add(new ceres::AutoDiffCostFunction<AccelerationResidual<3>, 1, 3, 3, 3, 1, 1>(
              new AccelerationResidual<3>{.limit = limits.uav_accel,
                                          .weight = w.uav_acceleration / limits.uav_accel}),
          {a.uav.data(), b.uav.data(), c.uav.data(), &dt[j - 1], &dt[j]});
    }
  }
  // The start is where the robots are; the UAV must end at the goal.
  const auto set_constant = [&](double* block) {
    if (problem.HasParameterBlock(block)) problem.SetParameterBlockConstant(block);
  };
  set_constant(blocks.front().ugv.data());
  set_constant(blocks.front().uav.data());
  set_constant(blocks.front().length.data());
  set_constant(blocks.back().uav.data());
  for (double& t : dt) {
    if (problem.HasParameterBlock(&t)) problem.SetParameterLowerBound(&t, 0, limits.min_dt);
  }
  for (Block& b : blocks) {
    if (problem.HasParameterBlock(b.length.data()) &&
        !problem.IsParameterBlockConstant(b.length.data())) {
      problem.SetParameterLowerBound(b.length.data(), 0, 1e-3);
    }
  }

  ceres::Solver::Options options;
  options.max_num_iterations = config.max_iterations;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.minimizer_progress_to_stdout = false;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  outcome.iterations = static_cast<int>(summary.iterations.size());
  outcome.initial_cost = summary.initial_cost;
  outcome.final_cost = summary.final_cost;
  outcome.message = summary.BriefReport();
  if (!summary.IsSolutionUsable()) return outcome;

  // Back to waypoints: UGV height from the ground, lengths within bounds, times at the limits.
  Trajectory& out = outcome.trajectory;
  for (std::size_t i = 0; i < n; ++i) {
    TrajectoryPoint& p = out.points[i];
    const Block& b = blocks[i];
    const double z_previous = i == 0 ? input.points[0].p_WG.z() : out.points[i - 1].p_WG.z();
    const std::optional<double> z = world.ground.HeightBelow(b.ugv[0], b.ugv[1], z_previous);
    if (!z) {
      outcome.message = "waypoint " + std::to_string(i) + ": UGV off the drivable ground";
      return outcome;
    }
    p.p_WG = Eigen::Vector3d(b.ugv[0], b.ugv[1], *z);
    p.p_WA = Eigen::Vector3d(b.uav[0], b.uav[1], b.uav[2]);
    const double distance = (p.p_WA - UgvPointInWorld(p.p_WG, 0.0, feasibility.p_GO)).norm();
    p.tether_length =
        std::clamp(b.length[0],
                   feasibility.min_slack_ratio * distance,
                   std::max(feasibility.max_tether_length, feasibility.min_slack_ratio * distance));
  }
  out.points.front() = input.points.front();
  out.dt = dt;
  EnforceSpeedLimits(out, limits);
  outcome.usable = true;
  return outcome;
}

}  // namespace marsupial::planner
