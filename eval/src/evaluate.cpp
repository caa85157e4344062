// Evaluates a run folder: setup from its configuration, metrics, metrics.json and report.html.
#include "marsupial/eval/evaluate.hpp"

#include <cmath>
#include <sstream>

#include <fmt/format.h>

#include "marsupial/eval/report.hpp"
#include "marsupial/mission/atomic_file.hpp"

namespace marsupial::eval {
namespace {

std::string Value(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : std::string("-");
}

}  // namespace

EvaluationSetup MakeEvaluationSetup(const Scenario& scenario, const Mission& mission) {
  EvaluationSetup setup;
  for (const Waypoint& w : mission.waypoints) {
    setup.waypoints.push_back({.p_WG = w.p_WG,
                               .yaw_WG = w.yaw_WG,
                               .p_WA = w.p_WA,
                               .tether_length = w.tether_length,
                               .time_s = w.time_s});
  }
  setup.p_GO = scenario.robot.winch.p_GO;
  setup.ugv_body = maps::UgvBody::Of(scenario.robot.ugv);
  setup.weight_per_length = scenario.tether.WeightPerLength();
  if (scenario.map.path.empty()) setup.ground_z = 0.0;
  setup.uav_clearance = scenario.robot.uav.clearance;
  setup.ugv_clearance = scenario.robot.ugv.clearance;
  setup.tether_clearance = scenario.tether.clearance;
  setup.uav_radius = scenario.robot.uav.radius;
  setup.tether_contact_distance = scenario.tether.joint_radius;
  setup.max_tension = scenario.tether.max_tension;
  setup.eval = scenario.eval;
  return setup;
}

RunOutcome MakeRunOutcome(const RunFolder& run, const Metrics& metrics) {
  RunOutcome outcome;
  outcome.folder = run.dir.string();
  outcome.winch_mode = std::string(EnumName(run.config.sim.winch_mode));
  outcome.backend = std::string(EnumName(run.config.sim.backend));
  outcome.wall_time = NAN;
  outcome.real_time_factor = NAN;
  if (run.summary) {
    const sim::SimSummary& s = run.summary->summary;
    outcome.sim_status = std::string(EnumName(s.status));
    outcome.wall_time = s.wall_time_s;
    outcome.real_time_factor = s.real_time_factor;
    outcome.backend = std::string(EnumName(s.backend));
    outcome.winch_mode = std::string(EnumName(run.summary->winch_mode));
  }
  const PaperMetrics& p = metrics.paper;
  if (run.summary && run.summary->summary.status != sim::SimStatus::kCompleted) {
    const sim::SimSummary& s = run.summary->summary;
    outcome.ok = false;
    outcome.reason = "simulation " + std::string(EnumName(s.status)) +
                     (s.message.empty() ? "" : ": " + s.message);
  } else if (p.targets_reached < p.targets_total) {
    outcome.ok = false;
    outcome.reason = fmt::format("{} of {} targets reached", p.targets_reached, p.targets_total);
  }
  return outcome;
}

std::string FormatVerdict(const Validation& v) {
  if (v.validated) return "validated: the run kept to what its plan was checked for\n";
  std::string out = fmt::format("not validated ({} reason(s)):\n", v.reasons.size());
  for (const std::string& reason : v.reasons) out += "  " + reason + "\n";
  return out;
}

std::string FormatMetricsTable(const Metrics& m, const RunOutcome& outcome) {
  std::ostringstream out;
  const auto row = [&](const std::string& name, const std::string& value, const char* unit) {
    out << fmt::format("  {:<42} {:>15} {}\n", name, value, unit);
  };
  const PaperMetrics& p = m.paper;
  out << "paper metrics (section 4)\n";
  row("sim_time", Value(p.sim_time, 1), "s");
  row("targets", fmt::format("{}/{}", p.targets_reached, p.targets_total), "");
  row("dist_uav", Value(p.dist_uav, 2), "m");
  row("dist_ugv", Value(p.dist_ugv, 2), "m");
  row("tether_released", Value(p.tether_released, 2), "m");
  row("tether_collected", Value(p.tether_collected, 2), "m");
  const CatenaryErrorMetrics& c = m.cat_error;
  out << fmt::format("cat_error ({} tethers measured, {} skipped)\n", c.frames, c.skipped);
  row("exact, mean over time", Value(c.perpendicular.mean, 4), "m");
  row("exact, median over time", Value(c.perpendicular.median, 4), "m");
  row("exact, mean over time", Value(c.perpendicular_percent.mean, 3), "% of length");
  row("exact, median over time", Value(c.perpendicular_percent.median, 3), "% of length");
  row("paper (nearest of 100), median", Value(c.nearest_sample.median, 4), "m");
  row("paper (nearest of 100), median", Value(c.nearest_sample_percent.median, 3), "% of length");
  out << "min_dist (to obstacles, not the ground)\n";
  if (m.min_dist.measured) {
    row("uav", Value(m.min_dist.uav, 3), "m");
    row("ugv body", Value(m.min_dist.ugv, 3), "m");
    row("tether", Value(m.min_dist.tether, 3), "m");
  } else {
    out << "  not measured: flat ground without obstacles\n";
  }
  const PlanComparison& plan = m.plan;
  out << "plan against simulation\n";
  row("uav cross-track, mean / max",
      Value(plan.uav_cross_track.mean, 3) + " / " + Value(plan.uav_cross_track.max, 3),
      "m");
  row("ugv cross-track, mean / max",
      Value(plan.ugv_cross_track.mean, 3) + " / " + Value(plan.ugv_cross_track.max, 3),
      "m");
  row("uav at waypoints, mean / max",
      Value(plan.uav_waypoint_error.mean, 3) + " / " + Value(plan.uav_waypoint_error.max, 3),
      "m");
  row("ugv at waypoints, mean / max",
      Value(plan.ugv_waypoint_error.mean, 3) + " / " + Value(plan.ugv_waypoint_error.max, 3),
      "m");
  row("|length - planned| at waypoints",
      Value(plan.length_error.mean, 3) + " / " + Value(plan.length_error.max, 3),
      "m");
  row("|length - winch target|, mean",
      Value(plan.length_tracking.mean, 3) + " / " + Value(plan.length_tracking.max, 3),
      "m");
  row("tether vs planned catenary",
      Value(plan.catenary_mean.mean, 3) + " / " + Value(plan.catenary_max.max, 3),
      "m");
  if (m.tension.measured) {
    row("tension at the UAV, min / max",
        Value(m.tension.uav_min, 2) + " / " + Value(m.tension.uav_max, 2),
        "N");
    row("tension, max", Value(m.tension.max, 2), "N");
  }
  out << "events:";
  for (const auto& [kind, count] : m.events) out << " " << kind << "=" << count;
  out << "\n";
  const Validation& v = m.validation;
  out << "validation\n";
  if (v.clearance.measured) {
    const auto clearance = [&](const char* name, const BodyClearance& c) {
      row(name, Value(c.min_m, 3) + " / " + Value(c.required_m, 3), "m, exact / required");
    };
    clearance("uav clearance", v.clearance.uav);
    clearance("ugv body clearance", v.clearance.ugv);
    clearance("tether clearance", v.clearance.tether);
  }
  row("contact episodes uav / ugv / tether",
      fmt::format(
          "{} / {} / {}", v.contacts.uav.count, v.contacts.ugv.count, v.contacts.tether.count),
      "");
  const char* against = v.tracking.timed ? "time law" : "waypoint ends";
  row(fmt::format("uav tracking max ({})", against), Value(v.tracking.uav.max, 3), "m");
  row(fmt::format("ugv tracking max ({})", against), Value(v.tracking.ugv.max, 3), "m");
  row(fmt::format("length tracking max ({})", against), Value(v.tracking.length.max, 3), "m");
  row("tether vs planned catenary, max", Value(v.catenary_deviation.planned_max.max, 3), "m");
  row("tether vs catenary through ends, max",
      Value(v.catenary_deviation.through_ends_max.max, 3),
      "m");
  if (v.tension_uav.planned) {
    row("tension at the UAV vs plan, median / max",
        Value(100.0 * v.tension_uav.relative_error.median, 1) + " / " +
            Value(100.0 * v.tension_uav.relative_error.max, 1),
        "%");
  }
  if (!outcome.ok || outcome.failed) out << "not ok: " << outcome.reason << "\n";
  out << FormatVerdict(v);
  return out.str();
}

Evaluation EvaluateRunFolder(const std::filesystem::path& dir, const maps::World* world) {
  return EvaluateRun(LoadRunFolder(dir), world);
}

Evaluation EvaluateRun(const RunFolder& run, const maps::World* world) {
  const std::filesystem::path& dir = run.dir;
  Evaluation e;
  e.notes = run.notes;
  const double sim_time = run.summary ? run.summary->summary.sim_time_s : NAN;
  e.metrics =
      ComputeMetrics(run.recording, MakeEvaluationSetup(run.config, run.mission), world, sim_time);
  if (run.summary) {
    AddSimulationStatus(std::string(EnumName(run.summary->summary.status)),
                        run.summary->summary.message,
                        &e.metrics.validation);
  }
  e.outcome = MakeRunOutcome(run, e.metrics);
  WriteFileAtomically(dir / "metrics.json", FormatMetricsJson(e.metrics, e.outcome));
  const std::string data = BuildReportData(run, e.metrics, e.outcome, world);
  WriteFileAtomically(dir / "report.html",
                      RenderReportHtml("marsupial run: " + dir.filename().string(), data));
  return e;
}

}  // namespace marsupial::eval
