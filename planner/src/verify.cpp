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
#include "voxel_index.hpp"

namespace marsupial::planner {
namespace {

// Clearances are searched this far [m]: larger ones are reported as this value.
constexpr double kSearchCap = 0.8;
// The UGV body's field bound is refined down to cells this size [m].
constexpr double kBoxFinestCell = 0.05;

// Tracks one rule's runs of violating states.
class RunTracker {
 public:
  RunTracker(ViolationKind kind, double required) : kind_(kind), required_(required) {}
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
        reason << "tether length " << -open_->worst_value
               << " m shorter than the straight outlet-UAV distance";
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
  std::optional<Violation> open_;
};

// The time law of timed waypoints; nothing when a waypoint has no time.
std::optional<TimeLaw> LawOf(const std::vector<VerifyWaypoint>& waypoints) {
  Mission mission;
  for (const VerifyWaypoint& w : waypoints) {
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
  }
  return "";
}

VerifyReport VerifyPath(const std::vector<VerifyWaypoint>& waypoints,
                        const maps::OccupancyMap& obstacles,
                        const VerifyOptions& options,
                        const maps::DistanceField* field) {
  VerifyReport report;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  report.minimum = {kInf, kInf, kInf};
  report.min_length_excess = kInf;
  RunTracker uav(ViolationKind::kUavClearance, options.uav_clearance);
  RunTracker ugv(ViolationKind::kUgvClearance, options.ugv_clearance);
  RunTracker tether(ViolationKind::kTetherClearance, options.tether_clearance);
  RunTracker length(ViolationKind::kTetherTooShort, 0.0);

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
  std::optional<VoxelIndex> voxels;
  if (options.check_ugv) {
    maps::Box region = maps::Box::Empty();
    for (const VerifyWaypoint& w : waypoints) {
      region = region.Including(w.p_WG + Eigen::Vector3d(0, 0, options.ugv_ground_gap))
                   .Including(w.p_WG + Eigen::Vector3d(0, 0, options.ugv_body_size.z()));
    }
    const double reach = 0.5 * options.ugv_body_size.head<2>().norm() + kSearchCap + 0.1;
    region.min -= Eigen::Vector3d(reach, reach, kSearchCap + 0.1);
    region.max += Eigen::Vector3d(reach, reach, kSearchCap + 0.1);
    voxels.emplace(obstacles, region);
  }

  const auto check = [&](const VerifyWaypoint& s, double position) {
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
      const double height = options.ugv_body_size.z() - options.ugv_ground_gap;
      Eigen::Isometry3d X_WB = Eigen::Isometry3d::Identity();
      X_WB.linear() = Eigen::AngleAxisd(s.yaw_WG, Eigen::Vector3d::UnitZ()).toRotationMatrix();
      X_WB.translation() = s.p_WG + Eigen::Vector3d(0, 0, options.ugv_ground_gap + 0.5 * height);
      const Eigen::Vector3d size(options.ugv_body_size.x(), options.ugv_body_size.y(), height);
      const double cap = search_cap(options.ugv_clearance, report.minimum.ugv);
      const bool far =
          field != nullptr && field->bounds().Contains(X_WB.translation()) &&
          BoxClearanceBound(*field, X_WB, 0.5 * size, cap, kBoxFinestCell, slack) >= cap;
      const double d_ugv =
          far ? cap
              : voxels->UprightBoxClearance(X_WB.translation(), s.yaw_WG, size, cap, s.p_WG.z());
      report.minimum.ugv = std::min(report.minimum.ugv, d_ugv);
      ugv.Add(d_ugv < options.ugv_clearance, position, d_ugv, s.p_WG, report.violations);
    }
    // Tether length and shape.
    const Eigen::Vector3d p_WO = UgvPointInWorld(s.p_WG, s.yaw_WG, options.p_GO);
    const double excess = s.tether_length - (s.p_WA - p_WO).norm();
    report.min_length_excess = std::min(report.min_length_excess, excess);
    length.Add(excess < 0.0, position, excess, s.p_WA, report.violations);
    std::optional<double> ground_z;
    if (options.ground_contact) ground_z = s.p_WG.z();
    const catenary::Catenary shape =
        catenary::SolveCatenary({.p_WO = p_WO,
                                 .p_WA = s.p_WA,
                                 .length = std::max(s.tether_length, 1e-6),
                                 .weight_per_length = options.weight_per_length,
                                 .ground_z = ground_z});
    const int count =
        std::max(2, static_cast<int>(std::ceil(shape.length / options.tether_spacing)) + 1);
    const std::vector<Eigen::Vector3d> points = catenary::SamplePoints(shape, count);
    // Segment by segment; a segment lies within half its length of its midpoint.
    double d_tether = search_cap(options.tether_clearance, report.minimum.tether);
    std::size_t nearest = points.size();
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const Eigen::Vector3d mid = 0.5 * (points[k] + points[k + 1]);
      const double half_length = 0.5 * (points[k + 1] - points[k]).norm();
      const auto [low, high] = field_bounds(mid);
      if (low - half_length >= d_tether) continue;
      const double d = maps::ExactSegmentClearance(
          obstacles, points[k], points[k + 1], std::min(d_tether, high));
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
    const VerifyWaypoint& a = waypoints[i - 1];
    const VerifyWaypoint& b = waypoints[i];
    const double longest = std::max((b.p_WG - a.p_WG).norm(), (b.p_WA - a.p_WA).norm());
    // The law stays inside the box of its segment's ends, so its path is at most sqrt(3) times
    // the chord.
    const double reach = law ? std::sqrt(3.0) * longest : longest;
    const int steps = std::max(1, static_cast<int>(std::ceil(reach / options.step)));
    for (int k = 1; k <= steps; ++k) {
      const double t = static_cast<double>(k) / steps;
      VerifyWaypoint s = k == steps ? b : a;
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
  std::sort(report.violations.begin(), report.violations.end(), [](const auto& x, const auto& y) {
    return x.first_waypoint < y.first_waypoint;
  });
  if (!options.check_ugv) report.minimum.ugv = kInf;
  return report;
}

}  // namespace marsupial::planner
