// Builds the report's data blob from a run folder, its metrics and its world (docs/report.md).
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/eval/evaluate.hpp"
#include "marsupial/eval/report.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/atomic_file.hpp"

namespace marsupial::eval {
namespace {

using nlohmann::json;

constexpr std::size_t kMaxGraphPoints = 4000;
constexpr std::size_t kMaxTetherFrames = 1500;
constexpr std::size_t kMaxVoxels = 150000;
constexpr double kVoxelRadius = 2.0;  // voxels shown within this distance of a path [m]

const char* const kUav = "#1f77b4";
const char* const kUgv = "#ff7f0e";
const char* const kTether = "#d62728";
const char* const kPlan = "#9467bd";
const char* const kX = "#1f77b4";
const char* const kY = "#2ca02c";
const char* const kZ = "#d62728";
const char* const kNorm = "#7f3fbf";

double Round(double v, double scale = 1000.0) {
  return std::isfinite(v) ? std::round(v * scale) / scale : NAN;
}

json Num(double v) { return std::isfinite(v) ? json(Round(v, 1e4)) : json(nullptr); }

void Append(json& flat, const Eigen::Vector3d& p) {
  flat.push_back(Round(p.x()));
  flat.push_back(Round(p.y()));
  flat.push_back(Round(p.z()));
}

std::size_t Stride(std::size_t n, std::size_t most) {
  return std::max<std::size_t>(1, (n + most - 1) / most);
}

json Series(const char* label,
            const char* color,
            const std::vector<double>& values,
            bool dash = false) {
  json values_json = json::array();
  for (const double v : values) values_json.push_back(Num(v));
  return json{{"label", label}, {"color", color}, {"dash", dash}, {"values", values_json}};
}

json Graph(const char* id,
           const char* title,
           const char* y_label,
           const std::vector<double>& t,
           json series,
           json hlines = json::array()) {
  json t_json = json::array();
  for (const double v : t) t_json.push_back(Round(v));
  return json{{"id", id},
              {"title", title},
              {"x_label", "t [s]"},
              {"y_label", y_label},
              {"t", t_json},
              {"series", std::move(series)},
              {"hlines", std::move(hlines)}};
}

// Occupied obstacle voxels within kVoxelRadius of the paths, nearest first up to kMaxVoxels.
json Voxels(const maps::World& world, const std::vector<Eigen::Vector3d>& path) {
  const double size = world.obstacles.resolution();
  json v{{"size", size}, {"origin", {0.0, 0.0, 0.0}}, {"ijk", json::array()}};
  if (path.empty()) return v;
  Box box{.min = path.front(), .max = path.front()};
  for (const Eigen::Vector3d& p : path) {
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
  }
  box.min.array() -= kVoxelRadius;
  box.max.array() += kVoxelRadius;
  // Path points hashed into cells of kVoxelRadius.
  const auto cell = [&](const Eigen::Vector3d& p) {
    return Eigen::Vector3i(static_cast<int>(std::floor((p.x() - box.min.x()) / kVoxelRadius)),
                           static_cast<int>(std::floor((p.y() - box.min.y()) / kVoxelRadius)),
                           static_cast<int>(std::floor((p.z() - box.min.z()) / kVoxelRadius)));
  };
  const auto key = [](const Eigen::Vector3i& c) {
    return (static_cast<long long>(c.x()) * 4096 + c.y()) * 4096 + c.z();
  };
  std::unordered_map<long long, std::vector<Eigen::Vector3d>> cells;
  Eigen::Vector3d last(INFINITY, INFINITY, INFINITY);
  for (const Eigen::Vector3d& p : path) {
    if ((p - last).norm() < 0.2) continue;
    cells[key(cell(p))].push_back(p);
    last = p;
  }
  std::vector<std::pair<double, Eigen::Vector3d>> near;
  world.obstacles.ForEachOccupiedVoxel(box, [&](const Eigen::Vector3d& centre, double) {
    const Eigen::Vector3i c = cell(centre);
    double best = INFINITY;
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto found = cells.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (found == cells.end()) continue;
          for (const Eigen::Vector3d& p : found->second)
            best = std::min(best, (p - centre).squaredNorm());
        }
      }
    }
    if (best <= kVoxelRadius * kVoxelRadius) near.emplace_back(best, centre);
  });
  const std::size_t total = near.size();
  if (near.size() > kMaxVoxels) {
    std::nth_element(
        near.begin(), near.begin() + kMaxVoxels, near.end(), [](const auto& a, const auto& b) {
          return a.first < b.first;
        });
    near.resize(kMaxVoxels);
  }
  const Eigen::Vector3d origin = box.min;
  v["origin"] = {Round(origin.x()), Round(origin.y()), Round(origin.z())};
  json& ijk = v["ijk"];
  for (const auto& [d2, centre] : near) {
    for (int a = 0; a < 3; ++a) {
      ijk.push_back(static_cast<long long>(std::floor((centre[a] - Round(origin[a])) / size)));
    }
  }
  v["shown"] = near.size();
  v["total"] = total;
  v["note"] =
      fmt::format("{} obstacle voxels within {:.1f} m of the paths{}; the ground is not drawn.",
                  near.size(),
                  kVoxelRadius,
                  total > near.size() ? fmt::format(" (nearest of {})", total) : "");
  return v;
}

json Scene(const RunFolder& run, const EvaluationSetup& setup, const maps::World* world) {
  const Recording& r = run.recording;
  json scene;
  json planned_uav = json::array();
  json planned_ugv = json::array();
  json waypoints = json::array();
  json curves = json::array();
  std::vector<Eigen::Vector3d> all;
  for (const Waypoint& w : setup.waypoints) {
    Append(planned_uav, w.p_WA);
    Append(planned_ugv, w.p_WG);
    Append(waypoints, w.p_WA);
    all.push_back(w.p_WA);
    all.push_back(w.p_WG);
    const Eigen::Vector3d p_WO = UgvPointInWorld(w.p_WG, w.yaw_WG, setup.p_GO);
    catenary::CatenaryProblem problem{.p_WO = p_WO,
                                      .p_WA = w.p_WA,
                                      .length = std::max(w.tether_length, 1e-6),
                                      .weight_per_length = setup.weight_per_length};
    if (setup.ground_z) problem.ground_z = setup.ground_z;
    json curve = json::array();
    for (const Eigen::Vector3d& p : catenary::SamplePoints(catenary::SolveCatenary(problem), 24)) {
      Append(curve, p);
    }
    curves.push_back(std::move(curve));
  }
  json uav_path = json::array();
  json uav_t = json::array();
  const std::size_t uav_stride = Stride(r.uav.size(), kMaxGraphPoints);
  for (std::size_t i = 0; i < r.uav.size(); i += uav_stride) {
    Append(uav_path, r.uav[i].p_WA);
    uav_t.push_back(Round(r.uav[i].t));
    all.push_back(r.uav[i].p_WA);
  }
  json ugv_path = json::array();
  json ugv_t = json::array();
  const std::size_t ugv_stride = Stride(r.ugv.size(), kMaxGraphPoints);
  for (std::size_t i = 0; i < r.ugv.size(); i += ugv_stride) {
    Append(ugv_path, r.ugv[i].p_WG);
    ugv_t.push_back(Round(r.ugv[i].t));
    all.push_back(r.ugv[i].p_WG);
  }
  json tether_t = json::array();
  json frames = json::array();
  const std::size_t tether_stride = Stride(r.tether.size(), kMaxTetherFrames);
  for (std::size_t i = 0; i < r.tether.size(); i += tether_stride) {
    tether_t.push_back(Round(r.tether[i].t));
    json frame = json::array();
    for (const Eigen::Vector3d& p : r.tether[i].Hanging()) {
      Append(frame, p);
      all.push_back(p);
    }
    frames.push_back(std::move(frame));
  }
  scene["paths"] = json::array({
      json{{"label", "UAV planned"}, {"color", kUav}, {"dashed", true}, {"points", planned_uav}},
      json{{"label", "UGV planned"}, {"color", kUgv}, {"dashed", true}, {"points", planned_ugv}},
      json{{"label", "UAV simulated"}, {"color", kUav}, {"dashed", false}, {"points", uav_path}},
      json{{"label", "UGV simulated"}, {"color", kUgv}, {"dashed", false}, {"points", ugv_path}},
  });
  scene["markers"] = json::array(
      {json{{"label", "UAV waypoints"}, {"color", kUav}, {"size", 0.12}, {"points", waypoints}}});
  scene["catenaries"] =
      json{{"label", "planned catenary at each waypoint"}, {"color", kPlan}, {"curves", curves}};
  scene["tether"] = json{{"color", kTether}, {"t", tether_t}, {"frames", frames}};
  scene["bodies"] = json::array({
      json{{"id", "uav"},
           {"color", kUav},
           {"shape", "sphere"},
           {"size", 0.4},
           {"t", uav_t},
           {"points", uav_path}},
      json{{"id", "ugv"},
           {"color", kUgv},
           {"shape", "box"},
           {"size", 0.6},
           {"t", ugv_t},
           {"points", ugv_path}},
  });
  scene["legend"] = json::array({
      json{{"label", "UAV (solid: simulated, dashed: planned)"}, {"color", kUav}},
      json{{"label", "UGV (solid: simulated, dashed: planned)"}, {"color", kUgv}},
      json{{"label", "tether at the slider's time"}, {"color", kTether}},
      json{{"label", "planned catenaries"}, {"color", kPlan}},
  });
  double ground = setup.ground_z.value_or(r.ugv.empty() ? 0.0 : r.ugv.front().p_WG.z());
  if (!r.ugv.empty()) {
    for (const UgvSample& s : r.ugv) ground = std::min(ground, s.p_WG.z());
  }
  scene["ground_z"] = Round(ground);
  if (world != nullptr) scene["voxels"] = Voxels(*world, all);
  return scene;
}

json Graphs(const RunFolder& run, const Metrics& m, const EvaluationSetup& setup) {
  const Recording& r = run.recording;
  json graphs = json::array();
  {
    std::vector<double> t, x, y, z, tx, ty, tz, vx, vy, vz, speed;
    const std::size_t stride = Stride(r.uav.size(), kMaxGraphPoints);
    for (std::size_t i = 0; i < r.uav.size(); i += stride) {
      const UavSample& s = r.uav[i];
      t.push_back(s.t);
      x.push_back(s.p_WA.x());
      y.push_back(s.p_WA.y());
      z.push_back(s.p_WA.z());
      tx.push_back(s.p_target.x());
      ty.push_back(s.p_target.y());
      tz.push_back(s.p_target.z());
      vx.push_back(s.v_WA.x());
      vy.push_back(s.v_WA.y());
      vz.push_back(s.v_WA.z());
      speed.push_back(s.v_WA.norm());
    }
    graphs.push_back(Graph("uav_pos",
                           "UAV position per axis (dashed: target)",
                           "m",
                           t,
                           json::array({Series("x", kX, x),
                                        Series("y", kY, y),
                                        Series("z", kZ, z),
                                        Series("target x", kX, tx, true),
                                        Series("target y", kY, ty, true),
                                        Series("target z", kZ, tz, true)})));
    graphs.push_back(Graph("uav_vel",
                           "UAV velocity",
                           "m/s",
                           t,
                           json::array({Series("vx", kX, vx),
                                        Series("vy", kY, vy),
                                        Series("vz", kZ, vz),
                                        Series("|v|", kNorm, speed)})));
  }
  {
    std::vector<double> t, x, y, tx, ty, vx, vy, speed, length, target, distance;
    const std::size_t stride = Stride(r.ugv.size(), kMaxGraphPoints);
    std::size_t u = 0;
    for (std::size_t i = 0; i < r.ugv.size(); i += stride) {
      const UgvSample& s = r.ugv[i];
      t.push_back(s.t);
      x.push_back(s.p_WG.x());
      y.push_back(s.p_WG.y());
      tx.push_back(s.p_target.x());
      ty.push_back(s.p_target.y());
      vx.push_back(s.v_WG.x());
      vy.push_back(s.v_WG.y());
      speed.push_back(s.v_WG.norm());
      length.push_back(s.tether_length);
      target.push_back(s.length_target);
      while (u + 1 < r.uav.size() && r.uav[u + 1].t <= s.t) ++u;
      distance.push_back(r.uav.empty()
                             ? NAN
                             : (r.uav[u].p_WA - UgvPointInWorld(s.p_WG, s.yaw, setup.p_GO)).norm());
    }
    graphs.push_back(Graph("ugv_pos",
                           "UGV position per axis (dashed: target)",
                           "m",
                           t,
                           json::array({Series("x", kX, x),
                                        Series("y", kY, y),
                                        Series("target x", kX, tx, true),
                                        Series("target y", kY, ty, true)})));
    graphs.push_back(Graph(
        "ugv_vel",
        "UGV velocity",
        "m/s",
        t,
        json::array({Series("vx", kX, vx), Series("vy", kY, vy), Series("|v|", kNorm, speed)})));
    graphs.push_back(Graph("tether_len",
                           "tether length: actual, winch target, outlet-to-UAV distance",
                           "m",
                           t,
                           json::array({Series("length", kTether, length),
                                        Series("target", kPlan, target, true),
                                        Series("outlet-to-UAV distance", kY, distance)})));
  }
  if (m.min_dist.measured) {
    graphs.push_back(Graph(
        "min_dist",
        "distance to the obstacles (not the ground); dotted: required clearances",
        "m",
        m.min_dist.t,
        json::array({Series("UAV", kUav, m.min_dist.uav_series),
                     Series("UGV body", kUgv, m.min_dist.ugv_series),
                     Series("tether", kTether, m.min_dist.tether_series)}),
        json::array(
            {json{{"label", "UAV clearance"}, {"value", setup.uav_clearance}, {"color", "#7a9cc6"}},
             json{{"label", "UGV clearance"}, {"value", setup.ugv_clearance}, {"color", "#d9a066"}},
             json{{"label", "tether clearance"},
                  {"value", setup.tether_clearance},
                  {"color", "#d98080"}}})));
  }
  if (m.cat_error.frames > 0) {
    graphs.push_back(
        Graph("cat_error",
              "mean exact distance of the hanging joints to the catenary through the ends",
              "m",
              m.cat_error.t,
              json::array({Series("cat_error", kTether, m.cat_error.perpendicular_series)})));
  }
  const CatenaryDeviation& dev = m.validation.catenary_deviation;
  if (!dev.t.empty()) {
    graphs.push_back(Graph(
        "cat_deviation",
        "largest distance of the hanging joints (not those on the ground) to "
        "the planned catenary and to the catenary through the simulated ends",
        "m",
        dev.t,
        json::array({Series("to the planned catenary", kPlan, dev.planned_series),
                     Series("through the simulated ends", kTether, dev.through_ends_series)})));
  }
  const TensionComparison& tension = m.validation.tension_uav;
  if (tension.measured) {
    json series = json::array({Series("simulated", kTether, tension.simulated_n)});
    if (tension.planned) series.push_back(Series("planned", kPlan, tension.planned_n, true));
    json hlines = json::array();
    if (tension.limit_n) {
      hlines.push_back(
          json{{"label", "tether.max_tension"}, {"value", *tension.limit_n}, {"color", "#d98080"}});
    }
    graphs.push_back(Graph("tension_uav",
                           "tether tension at the UAV, simulated and planned",
                           "N",
                           tension.t,
                           std::move(series),
                           std::move(hlines)));
  }
  return graphs;
}

std::string Fixed(double v, int digits) {
  return std::isfinite(v) ? fmt::format("{:.{}f}", v, digits) : std::string("-");
}

// The figures the verdict rests on.
json ValidationTable(const Validation& v) {
  json table = {{"title", "Validation"},
                {"columns", {"figure", "simulated", "required or limit", "unit", "when [s]"}},
                {"rows", json::array()}};
  json& rows = table["rows"];
  if (v.clearance.measured) {
    const auto clearance = [&](const char* name, const BodyClearance& c) {
      rows.push_back({name, Fixed(c.min_m, 3), Fixed(c.required_m, 3), "m", Fixed(c.t_s, 1)});
    };
    clearance("UAV clearance (exact)", v.clearance.uav);
    clearance("UGV body clearance (exact)", v.clearance.ugv);
    clearance("tether clearance (exact)", v.clearance.tether);
  }
  const auto contacts = [&](const char* name, const ContactEpisodes& e) {
    rows.push_back({name, std::to_string(e.count), "0", "episodes", Fixed(e.first_t_s, 1)});
  };
  contacts("UAV contacts", v.contacts.uav);
  contacts("UGV contacts", v.contacts.ugv);
  contacts("tether contacts", v.contacts.tether);
  const Tracking& t = v.tracking;
  const std::string judged = t.timed ? "" : " (not judged)";
  const auto limit = [&](double value) { return t.timed ? Fixed(value, 3) : std::string("-"); };
  rows.push_back({"UAV tracking max" + judged, Fixed(t.uav.max, 3), limit(t.uav_limit_m), "m", ""});
  rows.push_back({"UGV tracking max" + judged, Fixed(t.ugv.max, 3), limit(t.ugv_limit_m), "m", ""});
  rows.push_back(
      {"length tracking max" + judged, Fixed(t.length.max, 3), limit(t.length_limit_m), "m", ""});
  const CatenaryDeviation& d = v.catenary_deviation;
  rows.push_back({"tether to planned catenary, max", Fixed(d.planned_max.max, 3), "-", "m", ""});
  rows.push_back(
      {"tether to catenary through ends, max", Fixed(d.through_ends_max.max, 3), "-", "m", ""});
  const TensionComparison& tension = v.tension_uav;
  rows.push_back({"tension at the UAV, max",
                  Fixed(tension.max_n, 2),
                  tension.limit_n ? Fixed(*tension.limit_n, 2) : std::string("-"),
                  "N",
                  Fixed(tension.t_max_s, 1)});
  rows.push_back({"tension vs plan, median relative error",
                  Fixed(100.0 * tension.relative_error.median, 1),
                  "-",
                  "%",
                  ""});
  return table;
}

json Tables(const Metrics& m) {
  const PaperMetrics& p = m.paper;
  const json columns = {"metric", "value", "unit", "definition"};
  json paper = {{"title", "The paper's metrics (section 4)"}, {"columns", columns}};
  paper["rows"] = json::array({
      {"sim_time", Fixed(p.sim_time, 1), "s", "simulated duration"},
      {"targets",
       fmt::format("{}/{}", p.targets_reached, p.targets_total),
       "-",
       "waypoints reached / total"},
      {"dist_uav", Fixed(p.dist_uav, 2), "m", "sum of successive displacements"},
      {"dist_ugv", Fixed(p.dist_ugv, 2), "m", "sum of successive displacements"},
      {"tether_released", Fixed(p.tether_released, 2), "m", "sum of positive length increments"},
      {"tether_collected", Fixed(p.tether_collected, 2), "m", "sum of negative length increments"},
  });
  const CatenaryErrorMetrics& c = m.cat_error;
  json cat = {{"title", fmt::format("cat_error ({} tethers measured)", c.frames)},
              {"columns", columns}};
  cat["rows"] = json::array({
      {"exact, mean over time",
       Fixed(c.perpendicular.mean, 4),
       "m",
       "mean exact joint distance to the catenary through the ends"},
      {"exact, median over time", Fixed(c.perpendicular.median, 4), "m", ""},
      {"exact, mean over time",
       Fixed(c.perpendicular_percent.mean, 3),
       "%",
       "of the hanging length"},
      {"exact, median over time", Fixed(c.perpendicular_percent.median, 3), "%", ""},
      {"paper, median over time",
       Fixed(c.nearest_sample.median, 4),
       "m",
       "nearest of 100 samples, joints within 0.25 m of the outlet dropped"},
      {"paper, median over time", Fixed(c.nearest_sample_percent.median, 3), "%", ""},
  });
  json dist = {{"title", "min_dist (obstacles, not the drivable ground)"}, {"columns", columns}};
  if (m.min_dist.measured) {
    dist["rows"] = json::array({
        {"UAV",
         Fixed(m.min_dist.uav, 3),
         "m",
         fmt::format("at t = {} s", Fixed(m.min_dist.t_uav, 1))},
        {"UGV body",
         Fixed(m.min_dist.ugv, 3),
         "m",
         fmt::format("at t = {} s", Fixed(m.min_dist.t_ugv, 1))},
        {"tether",
         Fixed(m.min_dist.tether, 3),
         "m",
         fmt::format("at t = {} s", Fixed(m.min_dist.t_tether, 1))},
    });
  } else {
    dist["rows"] = json::array({{"-", "-", "-", "no map: flat ground without obstacles"}});
  }
  const PlanComparison& plan = m.plan;
  const auto pair = [](const Statistics& s) { return Fixed(s.mean, 3) + " / " + Fixed(s.max, 3); };
  json vs = {{"title", "Plan against simulation (mean / max)"}, {"columns", columns}};
  vs["rows"] = json::array({
      {"UAV cross-track",
       pair(plan.uav_cross_track),
       "m",
       "distance from the leg to the current waypoint"},
      {"UGV cross-track", pair(plan.ugv_cross_track), "m", "horizontal"},
      {"UAV at waypoints", pair(plan.uav_waypoint_error), "m", "when reached or missed"},
      {"UGV at waypoints", pair(plan.ugv_waypoint_error), "m", "horizontal"},
      {"|length - planned|", pair(plan.length_error), "m", "at the waypoints"},
      {"|length - winch target|", pair(plan.length_tracking), "m", "over time"},
      {"tether vs planned catenary",
       Fixed(plan.catenary_mean.mean, 3) + " / " + Fixed(plan.catenary_max.max, 3),
       "m",
       "joints against the waypoint's planned catenary when reached"},
      {"tension at the UAV",
       Fixed(m.tension.uav_min, 2) + " .. " + Fixed(m.tension.uav_max, 2),
       "N",
       "range"},
      {"tension, max", Fixed(m.tension.max, 2), "N", "anywhere on the hanging tether"},
  });
  json events = {{"title", "Events"}, {"columns", {"event", "count"}}, {"rows", json::array()}};
  for (const auto& [kind, count] : m.events)
    events["rows"].push_back({kind, std::to_string(count)});
  json waypoints = {{"title", "Per waypoint"},
                    {"columns",
                     {"#",
                      "reached",
                      "t [s]",
                      "UAV err [m]",
                      "UGV err [m]",
                      "UAV leg max [m]",
                      "UGV leg max [m]",
                      "planned L [m]",
                      "actual L [m]",
                      "catenary mean [m]"}},
                    {"rows", json::array()}};
  for (const WaypointComparison& w : plan.waypoints) {
    waypoints["rows"].push_back({std::to_string(w.index),
                                 w.reached ? "yes" : "no",
                                 Fixed(w.t_end, 1),
                                 Fixed(w.uav_error, 3),
                                 Fixed(w.ugv_error, 3),
                                 Fixed(w.uav_leg_max, 3),
                                 Fixed(w.ugv_leg_max, 3),
                                 Fixed(w.planned_length, 2),
                                 Fixed(w.actual_length, 2),
                                 Fixed(w.catenary_mean, 3)});
  }
  return json::array({ValidationTable(m.validation), paper, cat, dist, vs, events, waypoints});
}

json Head(const RunOutcome& outcome) {
  json data;
  data["schema"] = "marsupial-report/1";
  data["title"] = "marsupial run";
  data["subtitle"] =
      fmt::format("{}: winch {}, backend {}{}",
                  outcome.folder,
                  outcome.winch_mode.empty() ? "-" : outcome.winch_mode,
                  outcome.backend.empty() ? "-" : outcome.backend,
                  std::isfinite(outcome.real_time_factor) && outcome.real_time_factor > 0
                      ? fmt::format(", real-time factor {:.1f}", outcome.real_time_factor)
                      : "");
  std::string text;
  if (outcome.failed) {
    text = fmt::format("failed at stage {}: {}", ToString(outcome.stage), outcome.reason);
  } else if (!outcome.ok) {
    text = "not ok: " + outcome.reason;
  } else {
    text = "ok: " + (outcome.sim_status.empty() ? std::string("evaluated") : outcome.sim_status);
  }
  data["status"] = {{"ok", outcome.ok && !outcome.failed}, {"text", text}};
  data["notes"] = json::array();
  return data;
}

}  // namespace

std::string BuildReportData(const RunFolder& run,
                            const Metrics& metrics,
                            const RunOutcome& outcome,
                            const maps::World* world) {
  const EvaluationSetup setup = MakeEvaluationSetup(run.config, run.mission);
  json data = Head(outcome);
  const Validation& v = metrics.validation;
  data["verdict"] = {{"validated", v.validated},
                     {"text",
                      v.validated ? std::string("validated: the run kept to what its plan was "
                                                "checked for")
                                  : fmt::format("not validated ({} reason(s))", v.reasons.size())},
                     {"reasons", v.reasons}};
  data["scene"] = Scene(run, setup, world);
  data["graphs"] = Graphs(run, metrics, setup);
  data["tables"] = Tables(metrics);
  if (!metrics.min_dist.measured)
    data["notes"].push_back("min_dist: no map, so no obstacles to measure against.");
  return data.dump();
}

void WriteFailureReport(const std::filesystem::path& dir, const RunOutcome& outcome) {
  json data = Head(outcome);
  data["verdict"] = {{"validated", false},
                     {"text", "not validated: the run stopped before it could be judged"},
                     {"reasons", json::array({outcome.reason})}};
  data["tables"] =
      json::array({json{{"title", "Run"},
                        {"columns", {"stage", "reason"}},
                        {"rows", json::array({{ToString(outcome.stage), outcome.reason}})}}});
  WriteFileAtomically(dir / "report.html", RenderReportHtml("marsupial run: failed", data.dump()));
}

}  // namespace marsupial::eval
