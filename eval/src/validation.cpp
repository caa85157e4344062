// The validation verdict: exact clearances, contact episodes, tracking against the time law,
// the tether's shape against its catenaries and the tension at the UAV.
#include "marsupial/eval/validation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "marsupial/catenary/solver.hpp"
#include "marsupial/eval/metrics.hpp"
#include "marsupial/eval/plan_reference.hpp"
#include "marsupial/eval/tether_shape.hpp"
#include "marsupial/maps/clearance.hpp"
#include "marsupial/maps/ugv_body.hpp"
#include "marsupial/maps/world.hpp"

#include "nearest_in_time.hpp"

namespace marsupial::eval {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
// Bodies are measured at most this often [s].
constexpr double kMeasureSpacing = 0.05;
// A UGV body this near an obstacle is in contact with it [m].
constexpr double kUgvContactDistance = 1e-3;
// A tether joint whose centre is this near the ground under it rests on it [m].
constexpr double kRestingHeight = 0.03;

// Indices of the samples at least kMeasureSpacing apart, the last one always included.
template <class Sample>
std::vector<std::size_t> Thinned(const std::vector<Sample>& samples, double t_from) {
  std::vector<std::size_t> out;
  double next = t_from;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    if (samples[i].t >= next || (i + 1 == samples.size() && samples[i].t >= t_from)) {
      out.push_back(i);
      next = samples[i].t + kMeasureSpacing;
    }
  }
  return out;
}

// Follows one body over time: its smallest clearance and its contact episodes.
class BodyMonitor {
 public:
  BodyMonitor(double required, double contact_distance, double slack)
      : required_(required), contact_(contact_distance), slack_(slack) {
    clearance_.required_m = required;
  }
  // How far the next state must be searched: never below the required clearance, the contact
  // distance or the slack's bound, never beyond the smallest clearance so far or the cap.
  double Cap() const {
    return std::max({required_, contact_ + 1e-6, std::min(kValidationSearchCap, clearance_.min_m)});
  }
  void Add(double t, double distance) {
    if (distance < clearance_.min_m) {
      clearance_.min_m = distance;
      clearance_.t_s = t;
    }
    const bool touching = distance <= contact_;
    if (touching) {
      if (!in_contact_) {
        ++episodes_.count;
        if (std::isnan(episodes_.first_t_s)) episodes_.first_t_s = t;
      } else {
        episodes_.duration_s += t - last_t_;
      }
    }
    in_contact_ = touching;
    last_t_ = t;
  }
  const BodyClearance& clearance() const { return clearance_; }
  const ContactEpisodes& episodes() const { return episodes_; }
  bool ClearanceKept() const { return clearance_.min_m >= required_ - slack_; }

 private:
  double required_;
  double contact_;
  double slack_;
  BodyClearance clearance_;
  ContactEpisodes episodes_;
  bool in_contact_ = false;
  double last_t_ = 0.0;
};

// The ground height under p [m], if any: flat ground, else the map's drivable surface.
std::optional<double> GroundUnder(const Eigen::Vector3d& p,
                                  const EvaluationSetup& setup,
                                  const maps::World* world) {
  if (setup.ground_z) return setup.ground_z;
  if (world == nullptr) return std::nullopt;
  return world->ground.HeightBelow(p.x(), p.y(), p.z());
}

// The joints of a hanging tether that do not rest on the ground.
std::vector<Eigen::Vector3d> Airborne(const std::vector<Eigen::Vector3d>& hanging,
                                      const EvaluationSetup& setup,
                                      const maps::World* world) {
  std::vector<Eigen::Vector3d> out;
  for (const Eigen::Vector3d& p : hanging) {
    const std::optional<double> ground = GroundUnder(p, setup, world);
    if (!ground || p.z() > *ground + kRestingHeight) out.push_back(p);
  }
  return out;
}

struct Monitors {
  BodyMonitor uav, ugv, tether;
};

void MeasureClearances(const Recording& r,
                       const EvaluationSetup& setup,
                       const maps::World& world,
                       Monitors* m) {
  constexpr double kWholeRun = -std::numeric_limits<double>::infinity();
  for (const std::size_t i : Thinned(r.uav, kWholeRun)) {
    const UavSample& s = r.uav[i];
    m->uav.Add(s.t, maps::ExactPointClearance(world.obstacles, s.p_WA, m->uav.Cap()));
  }
  for (const std::size_t i : Thinned(r.ugv, kWholeRun)) {
    const UgvSample& s = r.ugv[i];
    m->ugv.Add(s.t,
               maps::UgvBodyClearance(world.voxels, setup.ugv_body, s.p_WG, s.yaw, m->ugv.Cap()));
  }
  for (const TetherFrame& frame : r.tether) {
    const std::vector<Eigen::Vector3d> hanging = frame.Hanging();
    if (hanging.empty()) continue;
    m->tether.Add(frame.t,
                  maps::ExactPolylineClearance(world.obstacles, hanging, m->tether.Cap()).distance);
  }
}

// The planned state at recorded time t: the time law's, or for a plan without times the
// waypoint the UAV was sent to then.
std::optional<Waypoint> PlannedAt(const Recording& r,
                                  const EvaluationSetup& setup,
                                  const PlanReference& reference,
                                  double t) {
  if (reference.timed()) return reference.At(t);
  if (r.uav.empty() || setup.waypoints.empty()) return std::nullopt;
  const int k = r.uav[NearestInTime(r.uav, t)].waypoint;
  if (k < 0 || static_cast<std::size_t>(k) >= setup.waypoints.size()) return std::nullopt;
  return setup.waypoints[static_cast<std::size_t>(k)];
}

Tracking MeasureTracking(const Recording& r,
                         const EvaluationSetup& setup,
                         const PlanReference& reference,
                         const PlanComparison& plan) {
  Tracking tracking;
  tracking.uav_limit_m = setup.eval.uav_tracking_limit;
  tracking.ugv_limit_m = setup.eval.ugv_tracking_limit;
  tracking.length_limit_m = setup.eval.length_tracking_limit;
  if (!reference.timed()) {
    tracking.uav = plan.uav_waypoint_error;
    tracking.ugv = plan.ugv_waypoint_error;
    tracking.length = plan.length_error;
    return tracking;
  }
  tracking.timed = true;
  const LawClock& clock = reference.clock();
  std::vector<double> uav, ugv, length;
  // Appends an error and keeps the time of the largest.
  const auto add = [](std::vector<double>& errors, double e, double t, double* t_max) {
    if (errors.empty() || !(e <= errors.front())) {
      *t_max = t;
      if (!errors.empty()) std::swap(errors.front(), e);
    }
    errors.push_back(e);
  };
  for (const UavSample& s : r.uav) {
    if (!clock.Running(s.t)) continue;
    add(uav, (s.p_WA - reference.At(s.t).p_WA).norm(), s.t, &tracking.uav_max_t_s);
  }
  for (const UgvSample& s : r.ugv) {
    if (!clock.Running(s.t)) continue;
    const Waypoint w = reference.At(s.t);
    add(ugv, (s.p_WG.head<2>() - w.p_WG.head<2>()).norm(), s.t, &tracking.ugv_max_t_s);
    add(length, std::abs(s.tether_length - w.tether_length), s.t, &tracking.length_max_t_s);
  }
  tracking.uav = Summarize(uav);
  tracking.ugv = Summarize(ugv);
  tracking.length = Summarize(length);
  return tracking;
}

// The catenary through a recorded tether's ends with its recorded length, resting on the ground
// at the UGV's height.
catenary::Catenary ThroughEnds(const std::vector<Eigen::Vector3d>& hanging,
                               double ground_z,
                               const EvaluationSetup& setup) {
  catenary::CatenaryProblem problem{.p_WO = hanging.back(),
                                    .p_WA = hanging.front(),
                                    .length = std::max(PathLength(hanging), 1e-6),
                                    .weight_per_length = setup.weight_per_length};
  if (problem.p_WO.z() >= ground_z && problem.p_WA.z() >= ground_z) problem.ground_z = ground_z;
  return catenary::SolveCatenary(problem);
}

void MeasureTether(const Recording& r,
                   const EvaluationSetup& setup,
                   const maps::World* world,
                   const PlanReference& reference,
                   Validation* v) {
  CatenaryDeviation& d = v->catenary_deviation;
  TensionComparison& tension = v->tension_uav;
  tension.limit_n = setup.max_tension;
  std::vector<double> planned_mean, through_mean, relative;
  for (const TetherFrame& frame : r.tether) {
    if (!reference.clock().Running(frame.t)) continue;
    const std::vector<Eigen::Vector3d> hanging = frame.Hanging();
    if (hanging.size() < 2) continue;
    const std::optional<Waypoint> w = PlannedAt(r, setup, reference, frame.t);
    const std::optional<catenary::Catenary> planned =
        w ? std::optional(PlannedCatenary(*w, setup)) : std::nullopt;
    // Shape.
    const std::vector<Eigen::Vector3d> airborne = Airborne(hanging, setup, world);
    if (!airborne.empty()) {
      const double ground_z = r.ugv.empty() ? hanging.back().z() - setup.p_GO.z()
                                            : r.ugv[NearestInTime(r.ugv, frame.t)].p_WG.z();
      const CurveDeviation through =
          MeasureCurveDeviation(ThroughEnds(hanging, ground_z, setup), airborne);
      d.t.push_back(frame.t);
      d.through_ends_series.push_back(through.max);
      through_mean.push_back(through.mean);
      if (planned) {
        const CurveDeviation p = MeasureCurveDeviation(*planned, airborne);
        d.planned_series.push_back(p.max);
        planned_mean.push_back(p.mean);
      } else {
        d.planned_series.push_back(kNan);
      }
    }
    // Tension at the UAV.
    if (frame.tension.empty()) continue;
    tension.measured = true;
    const double simulated = frame.tension.front();
    if (!(simulated <= tension.max_n)) {
      tension.max_n = simulated;
      tension.t_max_s = frame.t;
    }
    double predicted = kNan;
    if (planned && std::isfinite(planned->tension_A) && planned->tension_A > 0.0) {
      predicted = planned->tension_A;
      tension.planned = true;
      relative.push_back(std::abs(simulated / predicted - 1.0));
    }
    tension.t.push_back(frame.t);
    tension.simulated_n.push_back(simulated);
    tension.planned_n.push_back(predicted);
  }
  d.planned_mean = Summarize(planned_mean);
  d.planned_max = Summarize(d.planned_series);
  d.through_ends_mean = Summarize(through_mean);
  d.through_ends_max = Summarize(d.through_ends_series);
  tension.relative_error = Summarize(relative);
}

// The verdict's reasons, one line per broken rule.
void Judge(const EvaluationSetup& setup, const PaperMetrics& paper, Validation* v) {
  std::vector<std::string>& reasons = v->reasons;
  if (paper.targets_reached < paper.targets_total) {
    reasons.push_back(
        fmt::format("{} of {} targets reached", paper.targets_reached, paper.targets_total));
  }
  const auto contact = [&](const char* body, const ContactEpisodes& e) {
    if (e.count == 0) return;
    reasons.push_back(
        fmt::format("{} contact: {} episode(s) with obstacles, the first at t = "
                    "{:.2f} s, {:.2f} s in contact",
                    body,
                    e.count,
                    e.first_t_s,
                    e.duration_s));
  };
  contact("UAV", v->contacts.uav);
  contact("UGV", v->contacts.ugv);
  contact("tether", v->contacts.tether);
  const double slack = setup.eval.clearance_slack;
  const auto clearance = [&](const char* body, const BodyClearance& c) {
    if (!v->clearance.measured || c.min_m >= c.required_m - slack) return;
    reasons.push_back(fmt::format(
        "{} clearance {:.3f} m at t = {:.2f} s, below the required {:.3f} m less the {:.3f} m "
        "slack",
        body,
        c.min_m,
        c.t_s,
        c.required_m,
        slack));
  };
  clearance("UAV", v->clearance.uav);
  clearance("UGV body", v->clearance.ugv);
  clearance("tether", v->clearance.tether);
  const Tracking& tr = v->tracking;
  if (tr.timed) {
    const auto track = [&](const char* what, const Statistics& s, double limit, double t) {
      if (s.count == 0 || s.max <= limit) return;
      reasons.push_back(
          fmt::format("{} tracking error up to {:.3f} m at t = {:.2f} s against the time law "
                      "(limit {:.3f} m, mean {:.3f} m)",
                      what,
                      s.max,
                      t,
                      limit,
                      s.mean));
    };
    track("UAV", tr.uav, tr.uav_limit_m, tr.uav_max_t_s);
    track("UGV", tr.ugv, tr.ugv_limit_m, tr.ugv_max_t_s);
    track("tether length", tr.length, tr.length_limit_m, tr.length_max_t_s);
  }
  const TensionComparison& t = v->tension_uav;
  if (t.limit_n && t.measured && t.max_n > *t.limit_n) {
    reasons.push_back(
        fmt::format("tension at the UAV {:.2f} N at t = {:.2f} s, above "
                    "tether.max_tension = {:.2f} N",
                    t.max_n,
                    t.t_max_s,
                    *t.limit_n));
  }
  v->validated = reasons.empty();
}

}  // namespace

Validation ValidateRun(const Recording& recording,
                       const EvaluationSetup& setup,
                       const maps::World* world,
                       const PaperMetrics& paper,
                       const PlanComparison& plan) {
  Validation v;
  const LawClock clock = ReadLawClock(recording);
  v.law_start_s = clock.start_s;
  const PlanReference reference(setup.waypoints, clock);
  const double slack = setup.eval.clearance_slack;
  Monitors monitors{BodyMonitor(setup.uav_clearance, setup.uav_radius, slack),
                    BodyMonitor(setup.ugv_clearance, kUgvContactDistance, slack),
                    BodyMonitor(setup.tether_clearance, setup.tether_contact_distance, slack)};
  if (world != nullptr) {
    v.clearance.measured = true;
    MeasureClearances(recording, setup, *world, &monitors);
  }
  v.clearance.uav = monitors.uav.clearance();
  v.clearance.ugv = monitors.ugv.clearance();
  v.clearance.tether = monitors.tether.clearance();
  v.contacts = {monitors.uav.episodes(), monitors.ugv.episodes(), monitors.tether.episodes()};
  v.tracking = MeasureTracking(recording, setup, reference, plan);
  MeasureTether(recording, setup, world, reference, &v);
  Judge(setup, paper, &v);
  return v;
}

void AddSimulationStatus(const std::string& status,
                         const std::string& message,
                         Validation* validation) {
  if (status.empty() || status == "completed") return;
  validation->reasons.insert(validation->reasons.begin(),
                             "simulation " + status + (message.empty() ? "" : ": " + message));
  validation->validated = false;
}

}  // namespace marsupial::eval
