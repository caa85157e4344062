// Writes metrics.json: each figure as {value, unit}, statistics as {mean, median, min, max, unit}.
#include "marsupial/eval/metrics_json.hpp"

#include <cmath>

#include <nlohmann/json.hpp>

#include "marsupial/eval/build_info.hpp"

#include "json_fields.hpp"

namespace marsupial::eval {
namespace {

using nlohmann::ordered_json;

ordered_json Number(double value) {
  return std::isfinite(value) ? ordered_json(value) : ordered_json(nullptr);
}

ordered_json Figure(double value, const char* unit) {
  return ordered_json{{"value", Number(value)}, {"unit", unit}};
}

ordered_json Stats(const Statistics& s, const char* unit) {
  return ordered_json{{"mean", Number(s.mean)},
                      {"median", Number(s.median)},
                      {"min", Number(s.min)},
                      {"max", Number(s.max)},
                      {"count", s.count},
                      {"unit", unit}};
}

ordered_json RunJson(const RunOutcome& outcome) {
  return ordered_json{{"folder", outcome.folder},
                      {"sim_status", outcome.sim_status},
                      {"winch_mode", outcome.winch_mode},
                      {"backend", outcome.backend},
                      {"wall_time", Figure(outcome.wall_time, "s")},
                      {"real_time_factor", Figure(outcome.real_time_factor, "-")}};
}

ordered_json Head(const RunOutcome& outcome) {
  ordered_json j;
  j["schema"] = "marsupial-metrics/2";
  j["ok"] = outcome.ok && !outcome.failed;
  j["failed_stage"] =
      outcome.failed ? ordered_json(ToString(outcome.stage)) : ordered_json(nullptr);
  j["reason"] = outcome.reason;
  j["run"] = RunJson(outcome);
  j["build"] = internal::BuildJson(CurrentBuild());
  return j;
}

ordered_json Waypoints(const std::vector<WaypointComparison>& waypoints) {
  ordered_json rows = ordered_json::array();
  for (const WaypointComparison& w : waypoints) {
    rows.push_back(ordered_json::array({w.index,
                                        w.reached,
                                        Number(w.t_end),
                                        Number(w.uav_error),
                                        Number(w.ugv_error),
                                        Number(w.uav_leg_max),
                                        Number(w.ugv_leg_max),
                                        Number(w.planned_length),
                                        Number(w.actual_length),
                                        Number(w.catenary_mean),
                                        Number(w.catenary_max)}));
  }
  return ordered_json{{"columns",
                       {"index",
                        "reached",
                        "t_end",
                        "uav_error",
                        "ugv_error",
                        "uav_leg_max",
                        "ugv_leg_max",
                        "planned_length",
                        "actual_length",
                        "catenary_mean",
                        "catenary_max"}},
                      {"units", {"-", "-", "s", "m", "m", "m", "m", "m", "m", "m", "m"}},
                      {"rows", rows}};
}

ordered_json ClearanceJson(const ValidationClearances& c) {
  const auto body = [](const BodyClearance& b) {
    return ordered_json{
        {"min_m", Number(b.min_m)}, {"required_m", Number(b.required_m)}, {"t_s", Number(b.t_s)}};
  };
  if (!c.measured) {
    return ordered_json{{"measured", false}, {"reason", "no map: flat ground without obstacles"}};
  }
  return ordered_json{{"measured", true},
                      {"search_cap_m", kValidationSearchCap},
                      {"uav", body(c.uav)},
                      {"ugv", body(c.ugv)},
                      {"tether", body(c.tether)}};
}

ordered_json ContactsJson(const Contacts& c) {
  const auto episodes = [](const ContactEpisodes& e) {
    return ordered_json{{"episodes", e.count},
                        {"first_t_s", Number(e.first_t_s)},
                        {"duration_s", Number(e.duration_s)}};
  };
  return ordered_json{
      {"uav", episodes(c.uav)}, {"ugv", episodes(c.ugv)}, {"tether", episodes(c.tether)}};
}

ordered_json TrackingJson(const Tracking& t) {
  return ordered_json{
      {"against", t.timed ? "time_law" : "waypoint_ends"},
      {"judged", t.timed},
      {"uav", Stats(t.uav, "m")},
      {"ugv", Stats(t.ugv, "m")},
      {"length", Stats(t.length, "m")},
      {"max_t_s",
       {{"uav", Number(t.uav_max_t_s)},
        {"ugv", Number(t.ugv_max_t_s)},
        {"length", Number(t.length_max_t_s)}}},
      {"limits",
       {{"uav_m", t.uav_limit_m}, {"ugv_m", t.ugv_limit_m}, {"length_m", t.length_limit_m}}}};
}

ordered_json ValidationJson(const Validation& v) {
  const CatenaryDeviation& d = v.catenary_deviation;
  const TensionComparison& t = v.tension_uav;
  return ordered_json{
      {"validated", v.validated},
      {"reasons", v.reasons},
      {"law_start_s", Number(v.law_start_s)},
      {"clearance", ClearanceJson(v.clearance)},
      {"contacts", ContactsJson(v.contacts)},
      {"tracking", TrackingJson(v.tracking)},
      {"catenary_deviation",
       {{"frames", d.t.size()},
        {"planned", {{"mean", Stats(d.planned_mean, "m")}, {"max", Stats(d.planned_max, "m")}}},
        {"through_ends",
         {{"mean", Stats(d.through_ends_mean, "m")}, {"max", Stats(d.through_ends_max, "m")}}}}},
      {"tension_uav",
       {{"measured", t.measured},
        {"planned", t.planned},
        {"relative_error",
         {{"median", Number(t.relative_error.median)},
          {"max", Number(t.relative_error.max)},
          {"count", t.relative_error.count},
          {"unit", "-"}}},
        {"max_n", Number(t.max_n)},
        {"t_max_s", Number(t.t_max_s)},
        {"limit_n", t.limit_n ? Number(*t.limit_n) : ordered_json(nullptr)}}}};
}

}  // namespace

const char* ToString(RunStage stage) {
  switch (stage) {
    case RunStage::kPlan:
      return "plan";
    case RunStage::kSimulate:
      return "simulate";
    case RunStage::kEvaluate:
      return "evaluate";
    case RunStage::kReport:
      return "report";
  }
  return "";
}

std::string FormatMetricsJson(const Metrics& m, const RunOutcome& outcome) {
  ordered_json j = Head(outcome);
  j["validation"] = ValidationJson(m.validation);
  const PaperMetrics& p = m.paper;
  j["paper"] = ordered_json{
      {"sim_time", Figure(p.sim_time, "s")},
      {"targets", {{"reached", p.targets_reached}, {"total", p.targets_total}, {"unit", "-"}}},
      {"dist_ugv", Figure(p.dist_ugv, "m")},
      {"dist_uav", Figure(p.dist_uav, "m")},
      {"tether_released", Figure(p.tether_released, "m")},
      {"tether_collected", Figure(p.tether_collected, "m")}};
  const CatenaryErrorMetrics& c = m.cat_error;
  j["cat_error"] =
      ordered_json{{"frames", c.frames},
                   {"skipped", c.skipped},
                   {"perpendicular", Stats(c.perpendicular, "m")},
                   {"perpendicular_percent", Stats(c.perpendicular_percent, "%")},
                   {"paper_nearest_sample", Stats(c.nearest_sample, "m")},
                   {"paper_nearest_sample_percent", Stats(c.nearest_sample_percent, "%")}};
  const ClearanceMetrics& d = m.min_dist;
  if (d.measured) {
    const auto clearance = [](double value, double t) {
      return ordered_json{{"value", Number(value)}, {"unit", "m"}, {"t", Number(t)}};
    };
    j["min_dist"] = ordered_json{{"measured", true},
                                 {"uav", clearance(d.uav, d.t_uav)},
                                 {"ugv", clearance(d.ugv, d.t_ugv)},
                                 {"tether", clearance(d.tether, d.t_tether)}};
  } else {
    j["min_dist"] =
        ordered_json{{"measured", false}, {"reason", "no map: flat ground without obstacles"}};
  }
  const PlanComparison& plan = m.plan;
  j["plan_vs_sim"] = ordered_json{{"uav_cross_track", Stats(plan.uav_cross_track, "m")},
                                  {"ugv_cross_track", Stats(plan.ugv_cross_track, "m")},
                                  {"uav_waypoint_error", Stats(plan.uav_waypoint_error, "m")},
                                  {"ugv_waypoint_error", Stats(plan.ugv_waypoint_error, "m")},
                                  {"length_error", Stats(plan.length_error, "m")},
                                  {"length_tracking", Stats(plan.length_tracking, "m")},
                                  {"catenary_mean", Stats(plan.catenary_mean, "m")},
                                  {"catenary_max", Stats(plan.catenary_max, "m")},
                                  {"waypoints", Waypoints(plan.waypoints)}};
  j["tension"] = ordered_json{{"measured", m.tension.measured},
                              {"uav_min", Figure(m.tension.uav_min, "N")},
                              {"uav_max", Figure(m.tension.uav_max, "N")},
                              {"max", Figure(m.tension.max, "N")}};
  ordered_json events = ordered_json::object();
  for (const auto& [kind, count] : m.events) events[kind] = count;
  j["events"] = events;
  return j.dump(2) + "\n";
}

std::string FormatFailureJson(const RunOutcome& outcome) {
  ordered_json j = Head(outcome);
  j["validation"] = ordered_json{
      {"validated", false},
      {"reasons",
       {std::string("stage ") + ToString(outcome.stage) + " failed: " + outcome.reason}}};
  return j.dump(2) + "\n";
}

}  // namespace marsupial::eval
