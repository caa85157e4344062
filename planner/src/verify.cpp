// The exact verification of a path: interpolated states, catenaries, exact voxel distances.
#include "marsupial/planner/verify.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/robot_config.hpp"
#include "marsupial/mission/time_law.hpp"

#include "field_bounds.hpp"

namespace marsupial::planner {
namespace {

// Clearances are searched this far [m]: larger ones are reported as this value.
constexpr double kSearchCap = 0.8;
// The UGV body's field bound is refined down to cells this size [m].
constexpr double kBoxFinestCell = 0.05;

// Tracks one rule's runs of violating states.
class RunTracker {
 public:
  RunTracker(ViolationKind kind, double required, bool robust = false)
      : kind_(kind), required_(required), robust_(robust) {}
  void Add(bool violated,
           double position,
           double value,
           const Eigen::Vector3d& where,
           std::vector<Violation>& out) {
    if (!violated) {
      Close(out);
      return;
    }
    if (!open_) {
      open_ = Violation{.kind = kind_,
                        .first_waypoint = position,
                        .last_waypoint = position,
                        .worst_value = value,
                        .required = required_,
                        .where = where,
                        .reason = {}};
    }
    open_->last_waypoint = position;
    if (value < open_->worst_value) {
      open_->worst_value = value;
      open_->where = where;
    }
  }
  void Close(std::vector<Violation>& out) {
    if (!open_) return;
    std::ostringstream reason;
    reason.precision(3);
    reason << std::fixed;
    switch (kind_) {
      case ViolationKind::kUavClearance:
        reason << "UAV " << open_->worst_value << " m from the obstacles (required " << required_
               << " m)";
        break;
      case ViolationKind::kUgvClearance:
        reason << "UGV body " << open_->worst_value << " m from the obstacles (required "
               << required_ << " m)";
        break;
      case ViolationKind::kTetherClearance:
        reason << "tether " << open_->worst_value << " m from the obstacles (required " << required_
               << " m)";
        break;
      case ViolationKind::kTetherTooShort:
        if (robust_) {
          reason << "tether taut within the tracking tolerances: length less its tolerance is "
                 << -open_->worst_value
                 << " m shorter than the straight outlet-UAV distance plus the UAV's";
        } else {
          reason << "tether length " << -open_->worst_value
                 << " m shorter than the straight outlet-UAV distance";
        }
        break;
      case ViolationKind::kTetherLoad:
        reason << "tether load " << -open_->worst_value
               << " N beyond its limit (tether.max_tension at the UAV, or the thrust share)";
        break;
    }
    reason << " at waypoints " << open_->first_waypoint << ".." << open_->last_waypoint
           << ", worst at (" << open_->where.x() << ", " << open_->where.y() << ", "
           << open_->where.z() << ")";
    open_->reason = reason.str();
    out.push_back(*open_);
    open_.reset();
  }

 private:
  ViolationKind kind_;
  double required_;
  bool robust_;
  std::optional<Violation> open_;
};

// The time law of timed waypoints; nothing when a waypoint has no time.
std::optional<TimeLaw> LawOf(const std::vector<Waypoint>& waypoints) {
  Mission mission;
  for (const Waypoint& w : waypoints) {
    if (!w.time_s) return std::nullopt;
    mission.waypoints.push_back({.p_WG = w.p_WG,
                                 .yaw_WG = w.yaw_WG,
                                 .p_WA = w.p_WA,
                                 .tether_length = w.tether_length,
                                 .time_s = w.time_s});
  }
  return TimeLaw(mission);
}

}  // namespace

const char* ToString(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::kUavClearance:
      return "uav_clearance";
    case ViolationKind::kUgvClearance:
      return "ugv_clearance";
    case ViolationKind::kTetherClearance:
      return "tether_clearance";
    case ViolationKind::kTetherTooShort:
      return "tether_too_short";
    case ViolationKind::kTetherLoad:
      return "tether_load";
  }
  return "";
}

VerifyReport VerifyPath(const std::vector<Waypoint>& waypoints,
                        const maps::OccupancyMap& obstacles,
                        const VerifyOptions& options,
                        const maps::DistanceField* field) {
  VerifyReport report;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  report.minimum = {kInf, kInf, kInf};
  report.min_length_excess = kInf;
  report.min_slack_ratio = kInf;
  RunTracker uav(ViolationKind::kUavClearance, options.uav_clearance);
  RunTracker ugv(ViolationKind::kUgvClearance, options.ugv_clearance);
  RunTracker tether(ViolationKind::kTetherClearance, options.tether_clearance);
  RunTracker length(ViolationKind::kTetherTooShort, 0.0, options.robust.has_value());
  RunTracker load(ViolationKind::kTetherLoad, 0.0);

  // The field's bounds on the exact distance at p: [interpolant - slack, interpolant + slack]
  // inside its grid, else [-inf, inf].
  const double slack = field != nullptr ? InterpolationSlack(*field) : 0.0;
  const auto field_bounds = [&](const Eigen::Vector3d& p) -> std::pair<double, double> {
    if (field == nullptr || !field->bounds().Contains(p)) return {-kInf, kInf};
    const double d = field->Distance(p);
    return {d - slack, d + slack};
  };
  // Each state is searched only as far as the smallest clearance so far (never below the
  // required one): the minimum and every violation stay exact, farther obstacles cannot matter.
  const auto search_cap = [](double required, double minimum) {
    return std::max(required, std::min(kSearchCap, minimum));
  };

  // The occupied voxels the UGV body could come within the search cap of.
  std::optional<maps::VoxelIndex> voxels;
  if (options.check_ugv) {
    Box pose_points = Box::Empty();
    for (const Waypoint& w : waypoints) pose_points = pose_points.Including(w.p_WG);
    voxels.emplace(obstacles, options.ugv_body.Reach(pose_points, kSearchCap));
  }

  const auto check = [&](const Waypoint& s, double position) {
    ++report.states_checked;
    // UAV.
    {
      const double cap = search_cap(options.uav_clearance, report.minimum.uav);
      const auto [low, high] = field_bounds(s.p_WA);
      const double d_uav =
          low >= cap ? cap : maps::ExactPointClearance(obstacles, s.p_WA, std::min(cap, high));
      report.minimum.uav = std::min(report.minimum.uav, d_uav);
      uav.Add(d_uav < options.uav_clearance, position, d_uav, s.p_WA, report.violations);
    }
    // UGV body box, against the voxels above the ground it stands on (the field's bound, which
    // counts every voxel, only ever says it is farther).
    if (options.check_ugv) {
      const Eigen::Isometry3d X_WB = options.ugv_body.CheckedPose(s.p_WG, s.yaw_WG);
      const Eigen::Vector3d half = 0.5 * options.ugv_body.CheckedSize();
      const double cap = search_cap(options.ugv_clearance, report.minimum.ugv);
      const bool far = field != nullptr && field->bounds().Contains(X_WB.translation()) &&
                       BoxClearanceBound(*field, X_WB, half, cap, kBoxFinestCell, slack) >= cap;
      const double d_ugv =
          far ? cap : maps::UgvBodyClearance(*voxels, options.ugv_body, s.p_WG, s.yaw_WG, cap);
      report.minimum.ugv = std::min(report.minimum.ugv, d_ugv);
      ugv.Add(d_ugv < options.ugv_clearance, position, d_ugv, s.p_WG, report.violations);
    }
    // Tether length and shape.
    const Eigen::Vector3d p_WO = UgvPointInWorld(s.p_WG, s.yaw_WG, options.p_GO);
    std::optional<double> ground_z;
    if (options.ground_contact) ground_z = s.p_WG.z();
    const TetherState tether_state{.p_WO = p_WO,
                                   .p_WA = s.p_WA,
                                   .length = s.tether_length,
                                   .weight_per_length = options.weight_per_length,
                                   .ground_z = ground_z};
    const double straight = (s.p_WA - p_WO).norm();
    const double excess =
        options.robust ? RobustSlack(tether_state, *options.robust) : s.tether_length - straight;
    report.min_length_excess = std::min(report.min_length_excess, excess);
    if (straight > 1e-9)
      report.min_slack_ratio = std::min(report.min_slack_ratio, s.tether_length / straight);
    length.Add(excess < 0.0, position, excess, s.p_WA, report.violations);
    if (options.max_tension || options.loads) {
      const TetherState worst =
          options.robust ? WorstTensionState(tether_state, *options.robust) : tether_state;
      const TetherLoad predicted = PredictTetherLoad(worst);
      double headroom = std::numeric_limits<double>::infinity();
      if (options.max_tension) headroom = *options.max_tension - predicted.tension_uav;
      if (options.loads) {
        headroom =
            std::min(headroom,
                     options.loads->thrust_share * ThrustLimit(*options.loads, worst.length) -
                         ThrustNeeded(predicted, *options.loads));
      }
      if (std::isnan(headroom)) headroom = -std::numeric_limits<double>::infinity();
      load.Add(headroom < 0.0, position, headroom, s.p_WA, report.violations);
    }
    const catenary::Catenary shape =
        catenary::SolveCatenary({.p_WO = p_WO,
                                 .p_WA = s.p_WA,
                                 .length = std::max(s.tether_length, 1e-6),
                                 .weight_per_length = options.weight_per_length,
                                 .ground_z = ground_z});
    const int count =
        std::max(2, static_cast<int>(std::ceil(shape.length / options.tether_spacing)) + 1);
    const std::vector<Eigen::Vector3d> points = catenary::SamplePoints(shape, count);
    // With robust lengths, a displaced tether's segment lies within the larger end bound of the
    // planned one.
    std::vector<double> bound(points.size(), 0.0);
    if (options.robust) bound = TetherDisplacementBound(tether_state, *options.robust, count);
    // Segment by segment; a segment lies within half its length of its midpoint.
    double d_tether = search_cap(options.tether_clearance, report.minimum.tether);
    std::size_t nearest = points.size();
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const Eigen::Vector3d mid = 0.5 * (points[k] + points[k + 1]);
      const double half_length = 0.5 * (points[k + 1] - points[k]).norm();
      const double moved = std::max(bound[k], bound[k + 1]);
      const auto [low, high] = field_bounds(mid);
      if (low - half_length - moved >= d_tether) continue;
      const double d = maps::ExactSegmentClearance(
                           obstacles, points[k], points[k + 1], std::min(d_tether + moved, high)) -
                       moved;
      if (d < d_tether) {
        d_tether = d;
        nearest = k;
      }
    }
    report.minimum.tether = std::min(report.minimum.tether, d_tether);
    Eigen::Vector3d where = s.p_WA;
    if (d_tether < options.tether_clearance && nearest < points.size()) {
      where = maps::ExactPolylineClearance(
                  obstacles, {points[nearest], points[nearest + 1]}, kSearchCap)
                  .point;
    }
    tether.Add(d_tether < options.tether_clearance, position, d_tether, where, report.violations);
  };

  const std::optional<TimeLaw> law = LawOf(waypoints);
  check(waypoints.front(), 0.0);
  for (std::size_t i = 1; i < waypoints.size(); ++i) {
    const Waypoint& a = waypoints[i - 1];
    const Waypoint& b = waypoints[i];
    const double longest = std::max((b.p_WG - a.p_WG).norm(), (b.p_WA - a.p_WA).norm());
    // The law stays inside the box of its segment's ends, so its path is at most sqrt(3) times
    // the chord.
    const double travel = law ? std::sqrt(3.0) * longest : longest;
    // A pay-out or a reel-in moves the curve too: it is stepped like motion.
    const double reach = std::max(travel, std::abs(b.tether_length - a.tether_length));
    const int steps = std::max(1, static_cast<int>(std::ceil(reach / options.step)));
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      Waypoint s = k == steps ? b : a;
      if (k != steps && law) {
        const MissionState m = law->At(*a.time_s + t * (*b.time_s - *a.time_s));
        s.p_WG = m.p_WG;
        s.p_WA = m.p_WA;
        s.tether_length = m.tether_length;
        s.yaw_WG = m.yaw_WG;
      } else if (k != steps) {
        s.p_WG = a.p_WG + t * (b.p_WG - a.p_WG);
        s.p_WA = a.p_WA + t * (b.p_WA - a.p_WA);
        s.tether_length = a.tether_length + t * (b.tether_length - a.tether_length);
        // Heading: the shorter way round.
        const double turn = std::remainder(b.yaw_WG - a.yaw_WG, 2.0 * M_PI);
        s.yaw_WG = a.yaw_WG + t * turn;
      }
      check(s, static_cast<double>(i - 1) + t);
    }
  }
  uav.Close(report.violations);
  ugv.Close(report.violations);
  tether.Close(report.violations);
  length.Close(report.violations);
  load.Close(report.violations);
  std::sort(report.violations.begin(), report.violations.end(), [](const auto& x, const auto& y) {
    return x.first_waypoint < y.first_waypoint;
  });
  if (!options.check_ugv) report.minimum.ugv = kInf;
  return report;
}

}  // namespace marsupial::planner
