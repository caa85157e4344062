// Computes the paper's metrics of a recorded run and compares the run with its plan.
#include "marsupial/eval/metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "marsupial/catenary/solver.hpp"
#include "marsupial/eval/plan_reference.hpp"
#include "marsupial/eval/tether_shape.hpp"
#include "marsupial/maps/ugv_body.hpp"
#include "marsupial/maps/voxel_index.hpp"
#include "marsupial/maps/world.hpp"

#include "nearest_in_time.hpp"

namespace marsupial::eval {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

Eigen::Vector3d Horizontal(const Eigen::Vector3d& p) { return {p.x(), p.y(), 0.0}; }

bool EndsWaypoint(sim::SimEvent kind, bool* reached) {
  if (kind == sim::SimEvent::kWaypointReached) {
    *reached = true;
    return true;
  }
  if (kind == sim::SimEvent::kWaypointMissed) {
    *reached = false;
    return true;
  }
  return false;
}

// When each waypoint ended (reached or missed); NaN for those that never did.
void WaypointEnds(const Recording& recording,
                  std::size_t count,
                  std::vector<double>* t_end,
                  std::vector<bool>* reached) {
  t_end->assign(count, kNan);
  reached->assign(count, false);
  for (const Event& event : recording.events) {
    bool hit = false;
    if (!EndsWaypoint(event.kind, &hit)) continue;
    if (event.waypoint < 0 || static_cast<std::size_t>(event.waypoint) >= count) continue;
    const auto k = static_cast<std::size_t>(event.waypoint);
    if (!std::isnan((*t_end)[k])) continue;
    (*t_end)[k] = event.t;
    (*reached)[k] = hit;
  }
}

// The waypoint being tracked at time t: the first one not ended before t; count when all have.
std::size_t ActiveWaypoint(const std::vector<double>& t_end, double t) {
  for (std::size_t k = 0; k < t_end.size(); ++k) {
    if (std::isnan(t_end[k]) || t_end[k] >= t) return k;
  }
  return t_end.size();
}

PaperMetrics ComputePaperMetrics(const Recording& recording,
                                 const std::vector<bool>& reached,
                                 double sim_time) {
  PaperMetrics paper;
  double last = 0.0;
  if (!recording.uav.empty()) last = std::max(last, recording.uav.back().t);
  if (!recording.ugv.empty()) last = std::max(last, recording.ugv.back().t);
  paper.sim_time = std::isfinite(sim_time) ? sim_time : last;
  paper.targets_total = static_cast<int>(reached.size());
  paper.targets_reached = static_cast<int>(std::count(reached.begin(), reached.end(), true));
  std::vector<Eigen::Vector3d> uav;
  uav.reserve(recording.uav.size());
  for (const UavSample& s : recording.uav) uav.push_back(s.p_WA);
  std::vector<Eigen::Vector3d> ugv;
  std::vector<double> lengths;
  ugv.reserve(recording.ugv.size());
  lengths.reserve(recording.ugv.size());
  for (const UgvSample& s : recording.ugv) {
    ugv.push_back(s.p_WG);
    lengths.push_back(s.tether_length);
  }
  paper.dist_uav = PathLength(uav);
  paper.dist_ugv = PathLength(ugv);
  const LengthChanges changes = SumLengthChanges(lengths);
  paper.tether_released = changes.released;
  paper.tether_collected = changes.collected;
  return paper;
}

CatenaryErrorMetrics ComputeCatenaryError(const Recording& recording,
                                          const EvaluationSetup& setup) {
  CatenaryErrorMetrics m;
  std::vector<double> percent;
  std::vector<double> nearest;
  std::vector<double> nearest_percent;
  const TetherShapeOptions options{.weight_per_length = setup.weight_per_length,
                                   .outlet_exclusion = setup.outlet_exclusion,
                                   .ground_z = setup.ground_z};
  for (const TetherFrame& frame : recording.tether) {
    const std::vector<Eigen::Vector3d> hanging = frame.Hanging();
    const TetherShapeError e = MeasureTetherShape(hanging, options);
    if (!e.valid) {
      ++m.skipped;
      continue;
    }
    ++m.frames;
    m.t.push_back(frame.t);
    m.perpendicular_series.push_back(e.mean_perpendicular);
    percent.push_back(100.0 * e.mean_perpendicular / e.length);
    nearest.push_back(e.nearest_sample);
    nearest_percent.push_back(100.0 * e.nearest_sample / e.length);
  }
  m.perpendicular = Summarize(m.perpendicular_series);
  m.perpendicular_percent = Summarize(percent);
  m.nearest_sample = Summarize(nearest);
  m.nearest_sample_percent = Summarize(nearest_percent);
  return m;
}

// The obstacle voxels the UGV body could come within the search cap of along its recording.
maps::VoxelIndex UgvVoxels(const maps::World& world,
                           const Recording& recording,
                           const EvaluationSetup& setup) {
  Box pose_points = Box::Empty();
  for (const UgvSample& s : recording.ugv) pose_points = pose_points.Including(s.p_WG);
  return maps::VoxelIndex(world.obstacles, setup.ugv_body.Reach(pose_points, setup.clearance_max));
}

// The body's exact clearance, searched out to twice as far each time up to clearance_max.
double UgvClearance(const maps::VoxelIndex& voxels,
                    const EvaluationSetup& setup,
                    const UgvSample& s) {
  for (double cap = std::min(0.5, setup.clearance_max);;
       cap = std::min(2.0 * cap, setup.clearance_max)) {
    const double d = maps::UgvBodyClearance(voxels, setup.ugv_body, s.p_WG, s.yaw, cap);
    if (d < cap || cap >= setup.clearance_max) return d;
  }
}

ClearanceMetrics ComputeClearances(const Recording& recording,
                                   const EvaluationSetup& setup,
                                   const maps::World& world) {
  ClearanceMetrics m;
  m.measured = true;
  m.uav = m.ugv = m.tether = std::numeric_limits<double>::infinity();
  m.t_uav = m.t_ugv = m.t_tether = kNan;
  const auto uav_distance = [&](const Eigen::Vector3d& p) {
    return std::min(world.field.Distance(p), setup.clearance_max);
  };
  for (const UavSample& s : recording.uav) {
    const double d = uav_distance(s.p_WA);
    if (d < m.uav) {
      m.uav = d;
      m.t_uav = s.t;
    }
  }
  // The series (and the UGV's exact body query) at the tether frames' times, or every 0.2 s.
  std::vector<double> times;
  for (const TetherFrame& frame : recording.tether) times.push_back(frame.t);
  if (times.empty()) {
    double next = -std::numeric_limits<double>::infinity();
    for (const UgvSample& s : recording.ugv) {
      if (s.t >= next) {
        times.push_back(s.t);
        next = s.t + 0.2;
      }
    }
  }
  const maps::VoxelIndex ugv_voxels = UgvVoxels(world, recording, setup);
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i];
    m.t.push_back(t);
    m.uav_series.push_back(recording.uav.empty()
                               ? kNan
                               : uav_distance(recording.uav[NearestInTime(recording.uav, t)].p_WA));
    double ugv = kNan;
    if (!recording.ugv.empty()) {
      const UgvSample& s = recording.ugv[NearestInTime(recording.ugv, t)];
      ugv = UgvClearance(ugv_voxels, setup, s);
      if (ugv < m.ugv) {
        m.ugv = ugv;
        m.t_ugv = s.t;
      }
    }
    m.ugv_series.push_back(ugv);
    double tether = kNan;
    if (!recording.tether.empty()) {
      const std::vector<Eigen::Vector3d> hanging = recording.tether[i].Hanging();
      if (!hanging.empty()) {
        tether = std::min(maps::FieldPolylineClearance(world.field, hanging).distance,
                          setup.clearance_max);
        if (tether < m.tether) {
          m.tether = tether;
          m.t_tether = t;
        }
      }
    }
    m.tether_series.push_back(tether);
  }
  return m;
}

PlanComparison ComparePlan(const Recording& recording,
                           const EvaluationSetup& setup,
                           const std::vector<double>& t_end,
                           const std::vector<bool>& reached) {
  PlanComparison c;
  const std::vector<Waypoint>& w = setup.waypoints;
  const std::size_t n = w.size();
  c.waypoints.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    c.waypoints[k].index = static_cast<int>(k);
    c.waypoints[k].reached = reached[k];
    c.waypoints[k].t_end = t_end[k];
    c.waypoints[k].planned_length = w[k].tether_length;
    c.waypoints[k].actual_length = kNan;
    c.waypoints[k].uav_error = c.waypoints[k].ugv_error = kNan;
    c.waypoints[k].catenary_mean = c.waypoints[k].catenary_max = kNan;
  }
  if (n == 0) return c;

  // Cross-track distance from the leg (previous waypoint, or the start, to the active one).
  const Eigen::Vector3d uav_start = recording.uav.empty() ? w[0].p_WA : recording.uav.front().p_WA;
  const Eigen::Vector3d ugv_start = recording.ugv.empty() ? w[0].p_WG : recording.ugv.front().p_WG;
  std::vector<double> uav_track;
  for (const UavSample& s : recording.uav) {
    const std::size_t k = ActiveWaypoint(t_end, s.t);
    if (k >= n) continue;
    const double d = DistanceToSegment(s.p_WA, k == 0 ? uav_start : w[k - 1].p_WA, w[k].p_WA);
    uav_track.push_back(d);
    c.waypoints[k].uav_leg_max = std::max(c.waypoints[k].uav_leg_max, d);
  }
  std::vector<double> ugv_track;
  std::vector<double> length_tracking;
  for (const UgvSample& s : recording.ugv) {
    length_tracking.push_back(std::abs(s.tether_length - s.length_target));
    const std::size_t k = ActiveWaypoint(t_end, s.t);
    if (k >= n) continue;
    const double d = DistanceToSegment(
        Horizontal(s.p_WG), Horizontal(k == 0 ? ugv_start : w[k - 1].p_WG), Horizontal(w[k].p_WG));
    ugv_track.push_back(d);
    c.waypoints[k].ugv_leg_max = std::max(c.waypoints[k].ugv_leg_max, d);
  }
  c.uav_cross_track = Summarize(uav_track);
  c.ugv_cross_track = Summarize(ugv_track);
  c.length_tracking = Summarize(length_tracking);

  // The state when each waypoint ended.
  std::vector<double> uav_error, ugv_error, length_error, catenary_mean, catenary_max;
  for (std::size_t k = 0; k < n; ++k) {
    WaypointComparison& wc = c.waypoints[k];
    if (std::isnan(wc.t_end)) continue;
    if (!recording.uav.empty()) {
      wc.uav_error =
          (recording.uav[NearestInTime(recording.uav, wc.t_end)].p_WA - w[k].p_WA).norm();
      uav_error.push_back(wc.uav_error);
    }
    if (!recording.ugv.empty()) {
      const UgvSample& s = recording.ugv[NearestInTime(recording.ugv, wc.t_end)];
      wc.ugv_error = (Horizontal(s.p_WG) - Horizontal(w[k].p_WG)).norm();
      wc.actual_length = s.tether_length;
      ugv_error.push_back(wc.ugv_error);
      length_error.push_back(std::abs(wc.actual_length - wc.planned_length));
    }
    if (!recording.tether.empty()) {
      const TetherFrame& frame = recording.tether[NearestInTime(recording.tether, wc.t_end)];
      const std::vector<Eigen::Vector3d> hanging = frame.Hanging();
      if (!hanging.empty()) {
        const CurveDeviation d = MeasureCurveDeviation(PlannedCatenary(w[k], setup), hanging);
        wc.catenary_mean = d.mean;
        wc.catenary_max = d.max;
        catenary_mean.push_back(d.mean);
        catenary_max.push_back(d.max);
      }
    }
  }
  c.uav_waypoint_error = Summarize(uav_error);
  c.ugv_waypoint_error = Summarize(ugv_error);
  c.length_error = Summarize(length_error);
  c.catenary_mean = Summarize(catenary_mean);
  c.catenary_max = Summarize(catenary_max);
  return c;
}

TensionMetrics ComputeTension(const Recording& recording) {
  TensionMetrics m;
  m.uav_min = std::numeric_limits<double>::infinity();
  m.uav_max = m.max = -std::numeric_limits<double>::infinity();
  for (const TetherFrame& frame : recording.tether) {
    if (frame.tension.empty()) continue;
    m.measured = true;
    m.uav_min = std::min(m.uav_min, frame.tension[0]);
    m.uav_max = std::max(m.uav_max, frame.tension[0]);
    for (std::size_t j = 0; j < frame.tension.size(); ++j) {
      if (j < frame.on_drum.size() && frame.on_drum[j]) continue;
      m.max = std::max(m.max, frame.tension[j]);
    }
  }
  if (!m.measured) m.uav_min = m.uav_max = m.max = kNan;
  return m;
}

}  // namespace

std::vector<Eigen::Vector3d> TetherFrame::Hanging() const {
  std::vector<Eigen::Vector3d> hanging;
  hanging.reserve(p_WJ.size());
  for (std::size_t j = 0; j < p_WJ.size(); ++j) {
    if (j < on_drum.size() && on_drum[j]) break;
    hanging.push_back(p_WJ[j]);
  }
  if (p_WO && (hanging.empty() || (hanging.back() - *p_WO).norm() > 1e-6)) hanging.push_back(*p_WO);
  return hanging;
}

Metrics ComputeMetrics(const Recording& recording,
                       const EvaluationSetup& setup,
                       const maps::World* world,
                       double sim_time) {
  std::vector<double> t_end;
  std::vector<bool> reached;
  WaypointEnds(recording, setup.waypoints.size(), &t_end, &reached);

  Metrics m;
  m.paper = ComputePaperMetrics(recording, reached, sim_time);
  m.cat_error = ComputeCatenaryError(recording, setup);
  if (world != nullptr) m.min_dist = ComputeClearances(recording, setup, *world);
  m.plan = ComparePlan(recording, setup, t_end, reached);
  m.tension = ComputeTension(recording);
  m.validation = ValidateRun(recording, setup, world, m.paper, m.plan);
  for (const Event& event : recording.events) ++m.events[std::string(EnumName(event.kind))];
  return m;
}

}  // namespace marsupial::eval
