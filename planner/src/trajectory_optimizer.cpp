// The trajectory optimisation problem: parameter blocks, residual blocks, solve, post-process.
#include "trajectory_optimizer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <random>

#include "cost_functors.hpp"

namespace marsupial::planner {
namespace {

// Re-solves after a failed check, each aiming this much farther around the violations [m].
constexpr int kContinuationRounds = 2;
constexpr double kContinuationStep = 0.1;
// Clearance residuals are set up where the input is nearer than their threshold plus this [m].
constexpr double kActivation = 1.0;
// The solver stops once an iteration changes the cost by less than this fraction.
constexpr double kFunctionTolerance = 1e-4;
// Waypoint spacing the smoothness weights are stated for [m].
constexpr double kNominalSpacing = 0.5;
// Equal spacing is kept only for a robot whose waypoints are farther apart on average [m].
constexpr double kMinSpacing = 0.05;
// The UGV body's face patches are at most this large [m].
constexpr double kBodyPatch = 0.2;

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

namespace {

// A waypoint as the checker sees it, with the clearances its motion checks start from.
StateCheck AsState(const TrajectoryPoint& p, const FeasibilityChecker& checker) {
  StateCheck s;
  s.p_WG = p.p_WG;
  s.p_WO = checker.Outlet(p.p_WG, checker.options().ugv_yaw);
  s.p_WA = p.p_WA;
  s.tether_length = p.tether_length;
  s.clearance.ugv = checker.UgvClearance(p.p_WG);
  s.clearance.uav = checker.UavClearance(p.p_WA);
  return s;
}

// Fractions of the path's length covered at each of points[i..j] (0 at i, 1 at j), or nothing
// when that stretch is straight already.
std::optional<std::vector<double>> Fractions(const std::vector<Eigen::Vector3d>& path,
                                             std::size_t i,
                                             std::size_t j) {
  std::vector<double> covered = {0.0};
  for (std::size_t k = i + 1; k <= j; ++k) {
    covered.push_back(covered.back() + (path[k] - path[k - 1]).norm());
  }
  if (covered.back() - (path[j] - path[i]).norm() < 1e-3) return std::nullopt;
  for (double& c : covered) c /= covered.back();
  return covered;
}

}  // namespace

Trajectory ShortcutTrajectory(const Trajectory& input,
                              const FeasibilityChecker& checker,
                              const MotionLimits& limits,
                              const ShortcutOptions& options) {
  Trajectory out = input;
  std::vector<TrajectoryPoint>& points = out.points;
  const std::size_t n = points.size();
  if (n < 3) return out;
  std::vector<StateCheck> states;
  states.reserve(n);
  for (const TrajectoryPoint& p : points) states.push_back(AsState(p, checker));
  std::mt19937 rng(options.seed);
  const int attempts =
      std::min(options.max_attempts, options.attempts_per_waypoint * static_cast<int>(n));
  for (int attempt = 0; attempt < attempts; ++attempt) {
    std::uniform_int_distribution<std::size_t> pick(0, n - 1);
    std::size_t i = pick(rng);
    std::size_t j = pick(rng);
    if (i > j) std::swap(i, j);
    if (j < i + 2) continue;
    // Which robots move: both, the UGV, the UAV in turn.
    const int mode = attempt % 3;
    std::vector<Eigen::Vector3d> ugv;
    std::vector<Eigen::Vector3d> uav;
    for (const TrajectoryPoint& p : points) {
      ugv.push_back(p.p_WG);
      uav.push_back(p.p_WA);
    }
    const std::optional<std::vector<double>> f_ugv =
        mode == 2 ? std::nullopt : Fractions(ugv, i, j);
    const std::optional<std::vector<double>> f_uav =
        mode == 1 ? std::nullopt : Fractions(uav, i, j);
    if (!f_ugv && !f_uav) continue;
    std::vector<StateCheck> candidate;
    bool valid = true;
    double z = points[i].p_WG.z();
    for (std::size_t k = i + 1; k < j && valid; ++k) {
      const Eigen::Vector2d xy =
          f_ugv ? Eigen::Vector2d((ugv[i] + (*f_ugv)[k - i] * (ugv[j] - ugv[i])).head<2>())
                : Eigen::Vector2d(ugv[k].head<2>());
      const Eigen::Vector3d p_WA = f_uav ? uav[i] + (*f_uav)[k - i] * (uav[j] - uav[i]) : uav[k];
      StateCheck s = checker.CheckState(xy, p_WA, z);
      valid = s.status == StateStatus::kValid;
      z = s.p_WG.z();
      candidate.push_back(s);
    }
    if (!valid) continue;
    for (std::size_t k = i; k < j && valid; ++k) {
      const StateCheck& a = k == i ? states[i] : candidate[k - i - 1];
      const StateCheck& b = k + 1 == j ? states[j] : candidate[k - i];
      valid = checker.CheckMotion(a, b);
    }
    if (!valid) continue;
    for (std::size_t k = i + 1; k < j; ++k) {
      const StateCheck& s = candidate[k - i - 1];
      points[k] = {.p_WG = s.p_WG, .p_WA = s.p_WA, .tether_length = s.tether_length};
      states[k] = s;
    }
  }
  out.dt = TimeAtLimits(points, limits);
  return out;
}

namespace {

// One solve; `extra` (per waypoint, or empty) is added to the clearance targets there [m].
// Ends a Ceres solve when the caller's stop condition asks.
class StopCallback final : public ceres::IterationCallback {
 public:
  explicit StopCallback(const StopCondition& should_stop) : should_stop_(should_stop) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& /*summary*/) override {
    return ShouldStop(should_stop_) ? ceres::SOLVER_ABORT : ceres::SOLVER_CONTINUE;
  }

 private:
  const StopCondition& should_stop_;
};

OptimizerOutcome Solve(const Trajectory& input,
                       const maps::World& world,
                       const DrivableField& drivable,
                       const FeasibilityOptions& feasibility,
                       const MotionLimits& limits,
                       const OptimizerConfig& config,
                       double buffer,
                       const std::vector<double>& extra,
                       const Trajectory* start,
                       const StopCondition& should_stop) {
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
    // The variables start from `start` (a previous solve) when given.
    const TrajectoryPoint& s = start != nullptr ? start->points[i] : p;
    blocks[i].ugv = {s.p_WG.x(), s.p_WG.y()};
    blocks[i].uav = {s.p_WA.x(), s.p_WA.y(), s.p_WA.z()};
    blocks[i].length = {s.tether_length};
    ugv_path.push_back(p.p_WG);
    uav_path.push_back(p.p_WA);
  }
  if (start != nullptr) dt = start->dt;
  const double ugv_spacing = PathLength(ugv_path) / static_cast<double>(n - 1);
  const double uav_spacing = PathLength(uav_path) / static_cast<double>(n - 1);
  // Second differences in units of the nominal spacing: a robot taking short steps bends as
  // little as one taking nominal ones.
  const double ugv_stiffness = kNominalSpacing / std::max(ugv_spacing, 0.01);
  const double uav_stiffness = kNominalSpacing / std::max(uav_spacing, 0.01);

  ceres::Problem problem;
  const auto add = [&](ceres::CostFunction* cost, const std::vector<double*>& blocks_of) {
    problem.AddResidualBlock(cost, nullptr, blocks_of);
  };
  const auto extra_at = [&](std::size_t i) { return extra.empty() ? 0.0 : extra[i]; };
  // The face patches' radius is slack enough for the UGV: half the buffer.
  const double ugv_threshold = feasibility.ugv_clearance + feasibility.margin + 0.5 * buffer;
  const std::vector<BodyPoint> body = BodySurfacePoints(feasibility.ugv_body.size.x(),
                                                        feasibility.ugv_body.size.y(),
                                                        feasibility.ugv_body.ground_gap,
                                                        feasibility.ugv_body.size.z(),
                                                        feasibility.ugv_yaw,
                                                        kBodyPatch);
  const double uav_threshold = feasibility.uav_clearance + feasibility.margin + buffer;
  const double tether_threshold = feasibility.tether_clearance + feasibility.margin + buffer;
  // What a clearance residual aims for: its threshold where the input keeps that, else what the
  // input keeps (the input is valid: pushing it farther only bends the path); `add` (after a
  // failed check) on top of the threshold.
  const auto aim = [&](double threshold, double input_distance, double add) {
    return add > 0.0 ? threshold + add : std::min(threshold, input_distance);
  };
  const auto field_distance = [&](const Eigen::Vector3d& p) { return world.field.Distance(p); };
  std::vector<double> tether_fractions;
  tether_fractions.reserve(TetherClearanceResidual::kPoints);
  for (int k = 0; k < TetherClearanceResidual::kPoints; ++k)
    tether_fractions.push_back(TetherClearanceResidual::Fraction(k));
  // The targets of the tether points of UGV (x, y) on ground z, UAV and length.
  const auto tether_targets = [&](const Eigen::Vector2d& ugv,
                                  double z,
                                  const Eigen::Vector3d& uav,
                                  double length,
                                  double add,
                                  double& nearest) {
    std::array<double, TetherClearanceResidual::kPoints> targets{};
    nearest = std::numeric_limits<double>::infinity();
    const Eigen::Vector3d p_WO(
        ugv.x() + feasibility.p_GO.x(), ugv.y() + feasibility.p_GO.y(), z + feasibility.p_GO.z());
    const catenary::CatenaryCurve<double> curve(p_WO, uav, length);
    // With robust lengths each point aims farther by how far the tether moves within the
    // tracking tolerances.
    std::vector<double> moved(TetherClearanceResidual::kPoints, 0.0);
    if (feasibility.robust) {
      moved = TetherDisplacementBound({.p_WO = p_WO,
                                       .p_WA = uav,
                                       .length = length,
                                       .weight_per_length = feasibility.weight_per_length},
                                      *feasibility.robust,
                                      tether_fractions);
    }
    for (int k = 0; k < TetherClearanceResidual::kPoints; ++k) {
      const Eigen::Vector3d p = curve.PointAt(TetherClearanceResidual::Fraction(k));
      const double d = field_distance(p) - moved[k];
      nearest = std::min(nearest, d);
      targets[k] = aim(tether_threshold, d, add) + moved[k];
    }
    return targets;
  };
  // A clearance residual is left out where the input (and the start of a re-solve) is farther
  // than its threshold plus kActivation from the obstacles (it would stay zero), unless a
  // failed check asks for it.
  const auto needed = [&](double nearest, double threshold, double add) {
    return add > 0.0 || nearest < threshold + kActivation;
  };

  const TrackingTolerances robust = feasibility.robust.value_or(TrackingTolerances{0.0, 0.0});
  for (std::size_t i = 0; i < n; ++i) {
    Block& b = blocks[i];
    const double z = input.points[i].p_WG.z();
    if (w.ugv_clearance > 0.0) {
      auto residual = std::make_unique<UgvClearanceResidual>(
          world.field, body, z, std::vector<double>{}, w.ugv_clearance);
      const Eigen::Vector2d xy = input.points[i].p_WG.head<2>();
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < body.size(); ++k) {
        const double d = field_distance(residual->PatchAt(xy, k));
        nearest = std::min(nearest, d - body[k].radius);
        residual->targets.push_back(aim(ugv_threshold + body[k].radius, d, extra_at(i)));
      }
      if (start != nullptr) {
        for (std::size_t k = 0; k < body.size(); ++k) {
          nearest = std::min(nearest,
                             field_distance(residual->PatchAt(start->points[i].p_WG.head<2>(), k)) -
                                 body[k].radius);
        }
      }
      if (needed(nearest, ugv_threshold, extra_at(i))) {
        add(MakeUgvClearanceCost(residual.release()), {b.ugv.data()});
      }
    }
    if (w.ugv_traversability > 0.0) {
      add(new ceres::AutoDiffCostFunction<DrivableResidual, 1, 2>(
              new DrivableResidual(drivable, buffer, w.ugv_traversability)),
          {b.ugv.data()});
    }
    const double uav_distance = field_distance(input.points[i].p_WA);
    const double uav_now = start != nullptr ? field_distance(start->points[i].p_WA) : uav_distance;
    if (w.uav_clearance > 0.0 &&
        needed(std::min(uav_distance, uav_now), uav_threshold, extra_at(i))) {
      add(new ceres::AutoDiffCostFunction<PointClearanceResidual, 1, 3>(new PointClearanceResidual(
              world.field, aim(uav_threshold, uav_distance, extra_at(i)), w.uav_clearance)),
          {b.uav.data()});
    }
    double tether_nearest = 0.0;
    const std::array<double, TetherClearanceResidual::kPoints> tether_at =
        tether_targets(input.points[i].p_WG.head<2>(),
                       z,
                       input.points[i].p_WA,
                       input.points[i].tether_length,
                       extra_at(i),
                       tether_nearest);
    if (start != nullptr) {
      const TrajectoryPoint& now = start->points[i];
      double tether_now = 0.0;
      tether_targets(now.p_WG.head<2>(), z, now.p_WA, now.tether_length, 0.0, tether_now);
      tether_nearest = std::min(tether_nearest, tether_now);
    }
    if (w.tether_clearance > 0.0 && needed(tether_nearest, tether_threshold, extra_at(i))) {
      add(new ceres::AutoDiffCostFunction<TetherClearanceResidual,
                                          TetherClearanceResidual::kPoints,
                                          2,
                                          3,
                                          1>(new TetherClearanceResidual(
              world.field, z, feasibility.p_GO, tether_at, w.tether_clearance)),
          {b.ugv.data(), b.uav.data(), b.length.data()});
    }
    if (w.tether_length > 0.0) {
      add(new ceres::AutoDiffCostFunction<TetherLengthResidual, 2, 2, 3, 1>(
              new TetherLengthResidual{.z_ground = z,
                                       .p_GO = feasibility.p_GO,
                                       .min_slack_ratio = feasibility.min_slack_ratio,
                                       .max_length = feasibility.max_tether_length,
                                       .weight = w.tether_length,
                                       .uav_tolerance = robust.uav,
                                       .length_tolerance = robust.length}),
          {b.ugv.data(), b.uav.data(), b.length.data()});
    }
  }
  for (std::size_t j = 0; j + 1 < n; ++j) {
    Block& a = blocks[j];
    Block& b = blocks[j + 1];
    double* t = &dt[j];
    // Halfway between waypoints, where the exact check interpolates.
    const double extra_here = std::max(extra_at(j), extra_at(j + 1));
    const TrajectoryPoint& pa = input.points[j];
    const TrajectoryPoint& pb = input.points[j + 1];
    const double uav_mid_distance = field_distance(0.5 * (pa.p_WA + pb.p_WA));
    const double uav_mid_now =
        start != nullptr ? field_distance(0.5 * (start->points[j].p_WA + start->points[j + 1].p_WA))
                         : uav_mid_distance;
    if (w.uav_clearance > 0.0 &&
        needed(std::min(uav_mid_distance, uav_mid_now), uav_threshold, extra_here)) {
      add(new ceres::AutoDiffCostFunction<PointClearanceResidual, 1, 3, 3>(
              new PointClearanceResidual(
                  world.field, aim(uav_threshold, uav_mid_distance, extra_here), w.uav_clearance)),
          {a.uav.data(), b.uav.data()});
    }
    const double z_mid = 0.5 * (pa.p_WG.z() + pb.p_WG.z());
    double tether_mid_nearest = 0.0;
    const std::array<double, TetherClearanceResidual::kPoints> tether_mid =
        tether_targets(0.5 * (pa.p_WG + pb.p_WG).head<2>(),
                       z_mid,
                       0.5 * (pa.p_WA + pb.p_WA),
                       0.5 * (pa.tether_length + pb.tether_length),
                       extra_here,
                       tether_mid_nearest);
    if (start != nullptr) {
      const TrajectoryPoint& na = start->points[j];
      const TrajectoryPoint& nb = start->points[j + 1];
      double tether_now = 0.0;
      tether_targets(0.5 * (na.p_WG + nb.p_WG).head<2>(),
                     z_mid,
                     0.5 * (na.p_WA + nb.p_WA),
                     0.5 * (na.tether_length + nb.tether_length),
                     0.0,
                     tether_now);
      tether_mid_nearest = std::min(tether_mid_nearest, tether_now);
    }
    if (w.tether_clearance > 0.0 && needed(tether_mid_nearest, tether_threshold, extra_here)) {
      add(new ceres::AutoDiffCostFunction<TetherClearanceResidual,
                                          TetherClearanceResidual::kPoints,
                                          2,
                                          3,
                                          1,
                                          2,
                                          3,
                                          1>(new TetherClearanceResidual(
              world.field, z_mid, feasibility.p_GO, tether_mid, w.tether_clearance)),
          {a.ugv.data(),
           a.uav.data(),
           a.length.data(),
           b.ugv.data(),
           b.uav.data(),
           b.length.data()});
    }
    // A robot that hardly moves has no spacing to keep (it would zig-zag to keep it).
    if (w.ugv_equal_spacing > 0.0 && ugv_spacing > kMinSpacing) {
      add(new ceres::AutoDiffCostFunction<SpacingResidual<2>, 1, 2, 2>(
              new SpacingResidual<2>{.target = ugv_spacing, .weight = w.ugv_equal_spacing}),
          {a.ugv.data(), b.ugv.data()});
    }
    if (w.uav_equal_spacing > 0.0 && uav_spacing > kMinSpacing) {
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
              new SmoothnessResidual<2>{.weight = w.ugv_smoothness * ugv_stiffness}),
          {a.ugv.data(), b.ugv.data(), c.ugv.data()});
    }
    if (w.uav_smoothness > 0.0) {
      add(new ceres::AutoDiffCostFunction<SmoothnessResidual<3>, 3, 3, 3, 3>(
              new SmoothnessResidual<3>{.weight = w.uav_smoothness * uav_stiffness}),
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
  // A path needs no more precision than a relative cost change of 1e-4 per step.
  options.function_tolerance = kFunctionTolerance;
  options.linear_solver_type = ceres::SPARSE_NORMAL_CHOLESKY;
  options.minimizer_progress_to_stdout = false;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  StopCallback stop_callback(should_stop);
  options.callbacks.push_back(&stop_callback);
  ceres::Solver::Summary summary;
  ceres::Solve(options, &problem, &summary);
  outcome.iterations = static_cast<int>(summary.iterations.size());
  outcome.initial_cost = summary.initial_cost;
  outcome.final_cost = summary.final_cost;
  outcome.message = summary.BriefReport();
  if (summary.termination_type == ceres::USER_FAILURE) {
    outcome.message = "stopped by the caller";
    return outcome;
  }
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
    const TrackingTolerances tolerances = feasibility.robust.value_or(TrackingTolerances{0.0, 0.0});
    const double shortest =
        std::max(feasibility.min_slack_ratio * (distance + tolerances.uav) + tolerances.length,
                 feasibility.min_tether_length);
    p.tether_length =
        std::clamp(b.length[0], shortest, std::max(feasibility.max_tether_length, shortest));
  }
  out.points.front() = input.points.front();
  out.dt = dt;
  EnforceSpeedLimits(out, limits);
  outcome.usable = true;
  return outcome;
}

}  // namespace

OptimizerOutcome OptimizeTrajectory(const Trajectory& input,
                                    const maps::World& world,
                                    const DrivableField& drivable,
                                    const FeasibilityOptions& feasibility,
                                    const MotionLimits& limits,
                                    const OptimizerConfig& config,
                                    const ViolationFinder& find_violations,
                                    double buffer,
                                    const StopCondition& should_stop) {
  std::vector<double> extra;
  OptimizerOutcome outcome = Solve(
      input, world, drivable, feasibility, limits, config, buffer, extra, nullptr, should_stop);
  for (int round = 0; round < kContinuationRounds && outcome.usable && find_violations; ++round) {
    if (ShouldStop(should_stop)) break;
    const std::vector<WaypointSpan> spans = find_violations(outcome.trajectory);
    if (spans.empty()) break;
    // Aim farther around each violation (a waypoint either side of it) and solve again.
    extra.resize(input.points.size(), 0.0);
    for (const WaypointSpan& span : spans) {
      const double first = std::max(0.0, std::floor(span.first) - 1.0);
      const double last =
          std::min(static_cast<double>(input.points.size() - 1), std::ceil(span.last) + 1.0);
      for (auto i = static_cast<std::size_t>(first); i <= static_cast<std::size_t>(last); ++i) {
        extra[i] += kContinuationStep;
      }
    }
    OptimizerOutcome next = Solve(input,
                                  world,
                                  drivable,
                                  feasibility,
                                  limits,
                                  config,
                                  buffer,
                                  extra,
                                  &outcome.trajectory,
                                  should_stop);
    if (!next.usable) break;
    next.message += " (after " + std::to_string(round + 1) + " re-solve(s) aiming farther)";
    outcome = std::move(next);
  }
  return outcome;
}

}  // namespace marsupial::planner
