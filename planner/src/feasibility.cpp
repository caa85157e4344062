// State and motion validity: UGV on drivable ground, body, UAV and tether clearances.
#include "marsupial/planner/feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Geometry>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/planner/tether_search.hpp"

#include "field_bounds.hpp"

namespace marsupial::planner {
namespace {

constexpr int kMinTetherPoints = 8;
constexpr int kMaxTetherPoints = 400;
// The UGV body's field bound is refined down to cells this size [m].
constexpr double kUgvFinestCell = 0.04;
// The exact UGV body distance is searched this far beyond the needed clearance [m], so that a
// motion check can skip the states within the excess.
constexpr double kUgvExactReach = 0.1;

// Clearance beyond `required` along a catenary at points at most `spacing` apart in arclength,
// stepping farther where the clearance excess allows (a point at arclength Δs from a checked one is
// within Δs of it, and the distance changes no faster): the smallest excess at the checked points
// when all keep it, else the (negative) excess of the first that does not.
double TracedTetherMargin(const maps::DistanceField& field,
                          const catenary::Catenary& shape,
                          double spacing,
                          double required) {
  double margin = std::numeric_limits<double>::infinity();
  double s = 0.0;
  while (true) {
    const double excess = field.Distance(catenary::PointAtArclength(shape, s)) - required;
    if (excess < 0.0) return excess;
    margin = std::min(margin, excess);
    if (s >= shape.length) return margin;
    s = std::min(shape.length, s + std::max(spacing, excess));
  }
}

// True when every point keeps `required`: the points are evenly spaced `step` apart in arclength,
// so those within a point's clearance excess of it are skipped.
bool PointsKeep(const maps::DistanceField& field,
                const std::vector<Eigen::Vector3d>& points,
                double step,
                double required) {
  std::size_t k = 0;
  while (k < points.size()) {
    const double excess = field.Distance(points[k]) - required;
    if (excess < 0.0) return false;
    k += std::max<std::size_t>(1, static_cast<std::size_t>(excess / step));
  }
  return true;
}

// The catenary of a tether of `length` [m] from the outlet to the UAV (lengths clamped above 0).
catenary::Catenary TetherShape(const Eigen::Vector3d& p_WO,
                               const Eigen::Vector3d& p_WA,
                               double length,
                               double weight_per_length,
                               std::optional<double> ground_z) {
  return catenary::SolveCatenary({.p_WO = p_WO,
                                  .p_WA = p_WA,
                                  .length = std::max(length, 1e-6),
                                  .weight_per_length = weight_per_length,
                                  .ground_z = ground_z});
}

}  // namespace

const char* ToString(StateStatus status) {
  switch (status) {
    case StateStatus::kValid:
      return "valid";
    case StateStatus::kUgvNotDrivable:
      return "ugv_not_drivable";
    case StateStatus::kUgvTooClose:
      return "ugv_too_close";
    case StateStatus::kUavOutsideWorkspace:
      return "uav_outside_workspace";
    case StateStatus::kUavTooClose:
      return "uav_too_close";
    case StateStatus::kUavTooLow:
      return "uav_too_low";
    case StateStatus::kTetherBlocked:
      return "tether_blocked";
    case StateStatus::kTetherTooTense:
      return "tether_too_tense";
  }
  return "";
}

FeasibilityOptions MakeFeasibilityOptions(const RobotConfig& robot,
                                          const TetherConfig& tether,
                                          const PlannerConfig& planner) {
  FeasibilityOptions options;
  options.ugv_clearance = robot.ugv.clearance;
  options.uav_clearance = robot.uav.clearance;
  options.tether_clearance = tether.clearance;
  options.min_slack_ratio = tether.min_slack_ratio;
  options.min_tether_length = tether.MinHangingLength();
  options.max_tether_length = tether.max_length;
  options.weight_per_length = tether.WeightPerLength();
  options.motion_resolution = planner.motion_check_resolution;
  options.length_tolerance = planner.length_search_tolerance;
  options.robust = std::nullopt;
  if (planner.robust_lengths) {
    options.robust = TrackingTolerances{.uav = planner.uav_tracking_tolerance,
                                        .length = planner.length_tracking_tolerance};
  }
  options.uav_ground_clearance = robot.uav.radius + kUavGroundMargin;
  options.max_tension = tether.max_tension;
  options.uav_loads = UavLoadLimits{.mass = robot.uav.mass,
                                    .max_accel = robot.uav.max_accel,
                                    .thrust_headroom = robot.uav.thrust_headroom,
                                    .linear_density = tether.linear_density};
  options.ugv_radius = robot.ugv.FootprintRadius();
  options.ugv_body = maps::UgvBody::Of(robot.ugv);
  options.p_GO = robot.winch.p_GO;
  return options;
}

FeasibilityChecker::FeasibilityChecker(const maps::World& world, const FeasibilityOptions& options)
    : world_(world), options_(options) {}

std::optional<double> FeasibilityChecker::GroundHeight(const Eigen::Vector2d& xy,
                                                       std::optional<double> near_z) const {
  if (near_z) return world_.ground.HeightBelow(xy.x(), xy.y(), *near_z);
  return world_.ground.HeightAt(xy.x(), xy.y());
}

double FeasibilityChecker::UgvClearance(const Eigen::Vector3d& p_WG) const {
  return UgvClearance(p_WG, options_.ugv_clearance);
}

// The body box at the plan's heading, from the field: cells of it lie in the balls through their
// corners, split where their bound falls below `needed` plus the margin (field_bounds.hpp). The
// field also counts the voxels at and under the floor the UGV stands on, so a bound below that is
// settled by the exact distance to the voxels above the floor (the rule VerifyPath applies),
// which needs no margin.
double FeasibilityChecker::UgvClearance(const Eigen::Vector3d& p_WG, double needed) const {
  const maps::UgvBody& body = options_.ugv_body;
  const Eigen::Isometry3d X_WB = body.CheckedPose(p_WG, options_.ugv_yaw);
  const Eigen::Vector3d half = 0.5 * body.CheckedSize();
  const double bound =
      BoxClearanceBound(world_.field, X_WB, half, needed + options_.margin, kUgvFinestCell, 0.0);
  if (bound >= needed + options_.margin) return bound - options_.margin;
  return maps::UgvBodyClearance(
      world_.obstacles, body, p_WG, options_.ugv_yaw, needed + kUgvExactReach);
}

double FeasibilityChecker::UavClearance(const Eigen::Vector3d& p_WA) const {
  return world_.field.Distance(p_WA);
}

bool FeasibilityChecker::UavAboveGround(const Eigen::Vector3d& p_WA) const {
  const std::optional<double> ground = world_.ground.HeightBelow(p_WA.x(), p_WA.y(), p_WA.z());
  return !ground || p_WA.z() - *ground >= options_.uav_ground_clearance;
}

double FeasibilityChecker::ShortestAllowedLength(const Eigen::Vector3d& p_WO,
                                                 const Eigen::Vector3d& p_WA) const {
  const double distance = (p_WA - p_WO).norm();
  double shortest = options_.min_slack_ratio * distance;
  if (options_.robust) {
    shortest =
        options_.min_slack_ratio * (distance + options_.robust->uav) + options_.robust->length;
  }
  return std::max(shortest, options_.min_tether_length);
}

bool FeasibilityChecker::LoadsAllow(const Eigen::Vector3d& p_WO,
                                    const Eigen::Vector3d& p_WA,
                                    double length,
                                    double ground_z) const {
  if (!options_.max_tension && !options_.uav_loads) return true;
  TetherState state{.p_WO = p_WO,
                    .p_WA = p_WA,
                    .length = length,
                    .weight_per_length = options_.weight_per_length,
                    .ground_z = ground_z};
  if (options_.robust) state = WorstTensionState(state, *options_.robust);
  const TetherLoad load = PredictTetherLoad(state);
  if (options_.max_tension && !(load.tension_uav <= *options_.max_tension)) return false;
  if (!options_.uav_loads) return true;
  return ThrustNeeded(load, *options_.uav_loads) <=
         options_.uav_loads->thrust_share * ThrustLimit(*options_.uav_loads, state.length);
}

double FeasibilityChecker::RobustTetherMargin(const Eigen::Vector3d& p_WO,
                                              const Eigen::Vector3d& p_WA,
                                              double length,
                                              double ground_z,
                                              double required,
                                              int count) const {
  const double slack_excess = length - ShortestAllowedLength(p_WO, p_WA);
  if (slack_excess < -1e-9) return -1.0 + slack_excess;
  if (count <= 0) {
    count = static_cast<int>(std::ceil(length / options_.tether_sample_spacing)) + 1;
    count = std::clamp(count, kMinTetherPoints, kMaxTetherPoints);
  }
  const std::vector<Eigen::Vector3d> points = TetherPoints(p_WO, p_WA, length, ground_z, count);
  std::vector<double> distance(points.size());
  double nominal = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points.size(); ++k) {
    distance[k] = world_.field.Distance(points[k]);
    nominal = std::min(nominal, distance[k] - required);
  }
  if (!options_.robust || nominal < 0.0) return nominal;
  const std::vector<double> bound =
      TetherDisplacementBound({.p_WO = p_WO,
                               .p_WA = p_WA,
                               .length = length,
                               .weight_per_length = options_.weight_per_length,
                               .ground_z = ground_z},
                              *options_.robust,
                              count);
  // Segment by segment: the displaced one lies within the larger end bound of the planned one,
  // whose points are within half its length of an end.
  double margin = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double half = 0.5 * (points[k + 1] - points[k]).norm();
    margin = std::min(margin,
                      std::min(distance[k], distance[k + 1]) - std::max(bound[k], bound[k + 1]) -
                          half - required);
  }
  return margin;
}

std::vector<Eigen::Vector3d> FeasibilityChecker::TetherPoints(const Eigen::Vector3d& p_WO,
                                                              const Eigen::Vector3d& p_WA,
                                                              double length,
                                                              double ground_z,
                                                              int count) const {
  if (count <= 0) {
    count = static_cast<int>(std::ceil(length / options_.tether_sample_spacing)) + 1;
    count = std::clamp(count, kMinTetherPoints, kMaxTetherPoints);
  }
  const catenary::Catenary shape =
      TetherShape(p_WO, p_WA, length, options_.weight_per_length, ground_z);
  return catenary::SamplePoints(shape, count);
}

double FeasibilityChecker::TetherClearance(const std::vector<Eigen::Vector3d>& points) const {
  double clearance = std::numeric_limits<double>::infinity();
  for (const Eigen::Vector3d& p : points) clearance = std::min(clearance, world_.field.Distance(p));
  return clearance;
}

std::optional<double> FeasibilityChecker::ShortestTether(const Eigen::Vector3d& p_WO,
                                                         const Eigen::Vector3d& p_WA,
                                                         double ground_z,
                                                         bool loads,
                                                         bool* loads_refused) const {
  const double required = options_.tether_clearance + options_.margin;
  TetherSearchOptions search;
  search.tolerance = options_.length_tolerance;
  const TetherSearchResult result = FindShortestTether(
      [&](double length) {
        // Tension falls as the length grows: a refused length is one more to lengthen.
        if (loads && !LoadsAllow(p_WO, p_WA, length, ground_z)) {
          if (loads_refused != nullptr) *loads_refused = true;
          return -1.0;
        }
        if (options_.robust) return RobustTetherMargin(p_WO, p_WA, length, ground_z, required);
        const catenary::Catenary shape =
            TetherShape(p_WO, p_WA, length, options_.weight_per_length, ground_z);
        return TracedTetherMargin(world_.field, shape, options_.tether_sample_spacing, required);
      },
      ShortestAllowedLength(p_WO, p_WA),
      options_.max_tether_length,
      search);
  if (!result.found) return std::nullopt;
  return result.length;
}

Eigen::Vector3d FeasibilityChecker::Outlet(const Eigen::Vector3d& p_WG, double yaw) const {
  return UgvPointInWorld(p_WG, yaw, options_.p_GO);
}

StateCheck FeasibilityChecker::CheckState(const Eigen::Vector2d& ugv_xy,
                                          const Eigen::Vector3d& p_WA,
                                          std::optional<double> near_z) const {
  StateCheck check;
  check.p_WA = p_WA;
  const std::optional<double> z = GroundHeight(ugv_xy, near_z);
  if (!z) {
    check.status = StateStatus::kUgvNotDrivable;
    return check;
  }
  check.p_WG = Eigen::Vector3d(ugv_xy.x(), ugv_xy.y(), *z);
  check.p_WO = Outlet(check.p_WG, options_.ugv_yaw);
  if (!world_.workspace.Contains(p_WA)) {
    check.status = StateStatus::kUavOutsideWorkspace;
    return check;
  }
  check.clearance.ugv = UgvClearance(check.p_WG);
  if (check.clearance.ugv < options_.ugv_clearance) {
    check.status = StateStatus::kUgvTooClose;
    return check;
  }
  check.clearance.uav = UavClearance(p_WA);
  if (check.clearance.uav < options_.uav_clearance + options_.margin) {
    check.status = StateStatus::kUavTooClose;
    return check;
  }
  if (!UavAboveGround(p_WA)) {
    check.status = StateStatus::kUavTooLow;
    return check;
  }
  bool loads_refused = false;
  const std::optional<double> length = ShortestTether(check.p_WO, p_WA, *z, true, &loads_refused);
  if (!length) {
    check.status = loads_refused && ShortestTether(check.p_WO, p_WA, *z, false)
                       ? StateStatus::kTetherTooTense
                       : StateStatus::kTetherBlocked;
    return check;
  }
  check.tether_length = *length;
  check.clearance.tether = TetherClearance(TetherPoints(check.p_WO, p_WA, *length, *z));
  return check;
}

bool FeasibilityChecker::CheckMotion(const StateCheck& from, const StateCheck& to) const {
  return CheckMotion(from, to, from.tether_length, to.tether_length);
}

bool FeasibilityChecker::CheckMotion(const StateCheck& from,
                                     const StateCheck& to,
                                     double from_length,
                                     double to_length) const {
  const double ugv_step = (to.p_WG - from.p_WG).norm();
  const double uav_step = (to.p_WA - from.p_WA).norm();
  const double longest = std::max({ugv_step, uav_step, std::abs(to_length - from_length)});
  const int steps = std::max(1, static_cast<int>(std::ceil(longest / options_.motion_resolution)));
  const double max_length = std::max(from_length, to_length);
  const int count =
      std::clamp(static_cast<int>(std::ceil(max_length / options_.tether_sample_spacing)) + 1,
                 kMinTetherPoints,
                 kMaxTetherPoints);
  const double ugv_required = options_.ugv_clearance;
  const double uav_required = options_.uav_clearance + options_.margin;
  const double tether_required = options_.tether_clearance + options_.margin;

  std::vector<Eigen::Vector3d> previous =
      TetherPoints(from.p_WO, from.p_WA, from_length, from.p_WG.z(), count);
  double z = from.p_WG.z();
  // Clearances change no faster than the body moves: a state within the last checked state's
  // excess clearance of it (the UGV's on the same floor height) needs no new check.
  Eigen::Vector3d ugv_checked = from.p_WG;
  double ugv_excess = from.clearance.ugv - ugv_required;
  Eigen::Vector3d uav_checked = from.p_WA;
  double uav_excess = from.clearance.uav - uav_required;
  for (int i = 1; i <= steps; ++i) {
    const double t = static_cast<double>(i) / steps;
    const Eigen::Vector2d xy = (from.p_WG + t * (to.p_WG - from.p_WG)).head<2>();
    const Eigen::Vector3d p_WA = from.p_WA + t * (to.p_WA - from.p_WA);
    const double length = from_length + t * (to_length - from_length);
    Eigen::Vector3d p_WG;
    if (i == steps) {
      p_WG = to.p_WG;
    } else {
      const std::optional<double> ground = GroundHeight(xy, z);
      if (!ground) return false;
      p_WG = Eigen::Vector3d(xy.x(), xy.y(), *ground);
      // The body's obstacles are the voxels above its floor: a new floor height changes them.
      if ((p_WG - ugv_checked).norm() > ugv_excess || p_WG.z() != ugv_checked.z()) {
        const double clearance = UgvClearance(p_WG, ugv_required);
        if (clearance < ugv_required) return false;
        ugv_checked = p_WG;
        ugv_excess = clearance - ugv_required;
      }
      if ((p_WA - uav_checked).norm() > uav_excess) {
        const double clearance = UavClearance(p_WA);
        if (clearance < uav_required) return false;
        uav_checked = p_WA;
        uav_excess = clearance - uav_required;
      }
      if (!UavAboveGround(p_WA)) return false;
    }
    if (std::abs(p_WG.z() - z) > world_.field.resolution() * 2.0 + 0.1) return false;
    z = p_WG.z();
    const Eigen::Vector3d p_WO = Outlet(p_WG, options_.ugv_yaw);
    if (length > options_.max_tether_length + 1e-9) return false;
    if (length < ShortestAllowedLength(p_WO, p_WA) - 1e-9) return false;
    if (!LoadsAllow(p_WO, p_WA, length, p_WG.z())) return false;
    std::vector<Eigen::Vector3d> points = TetherPoints(p_WO, p_WA, length, p_WG.z(), count);
    if (options_.robust
            ? RobustTetherMargin(p_WO, p_WA, length, p_WG.z(), tether_required, count) < 0.0
            : !PointsKeep(world_.field, points, length / (count - 1), tether_required)) {
      return false;
    }
    if (!SweptSurfaceClear(previous, points)) return false;
    previous = std::move(points);
  }
  return true;
}

// Each quad between corresponding samples of two catenaries lies in the ball around its centre
// through its farthest corner; the quad is free when that ball is (split once when it is not).
bool FeasibilityChecker::SweptSurfaceClear(const std::vector<Eigen::Vector3d>& a,
                                           const std::vector<Eigen::Vector3d>& b) const {
  const auto ball_clear = [&](const Eigen::Vector3d& p00,
                              const Eigen::Vector3d& p01,
                              const Eigen::Vector3d& p10,
                              const Eigen::Vector3d& p11) {
    const Eigen::Vector3d centre = 0.25 * (p00 + p01 + p10 + p11);
    const double radius = std::max({(p00 - centre).norm(),
                                    (p01 - centre).norm(),
                                    (p10 - centre).norm(),
                                    (p11 - centre).norm()});
    return world_.field.Distance(centre) > radius;
  };
  for (std::size_t k = 0; k + 1 < a.size(); ++k) {
    const Eigen::Vector3d& p00 = a[k];
    const Eigen::Vector3d& p01 = a[k + 1];
    const Eigen::Vector3d& p10 = b[k];
    const Eigen::Vector3d& p11 = b[k + 1];
    if (ball_clear(p00, p01, p10, p11)) continue;
    // Bilinear split into four quads.
    const auto lerp = [](const Eigen::Vector3d& p, const Eigen::Vector3d& q) -> Eigen::Vector3d {
      return 0.5 * (p + q);
    };
    const Eigen::Vector3d m0 = lerp(p00, p01);
    const Eigen::Vector3d m1 = lerp(p10, p11);
    const Eigen::Vector3d n0 = lerp(p00, p10);
    const Eigen::Vector3d n1 = lerp(p01, p11);
    const Eigen::Vector3d c = lerp(m0, m1);
    if (!ball_clear(p00, m0, n0, c) || !ball_clear(m0, p01, c, n1) || !ball_clear(n0, c, p10, m1) ||
        !ball_clear(c, n1, m1, p11)) {
      return false;
    }
  }
  return true;
}

}  // namespace marsupial::planner
