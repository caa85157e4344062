// Tests of the validation verdict: a run folder that follows its timed plan beside a wall, and
// copies of it edited to break one rule each; clearances against verify's on the same states;
// the tension at the UAV against the exact backend's settled tether.
#include "marsupial/eval/validation.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/eval/evaluate.hpp"
#include "marsupial/eval/plan_reference.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/planner/plan.hpp"
#include "marsupial/planner/verify.hpp"
#include "marsupial/sim/exact_chain.hpp"

namespace marsupial::eval {
namespace {

namespace fs = std::filesystem;
using Eigen::Vector3d;

// Flat floor under z = 0 and a wall whose face is the plane x = 2, 3 m high.
maps::World WallWorld() {
  std::vector<Vector3d> floor, obstacles, all;
  for (double x = -3.95; x < 4.0; x += 0.1) {
    for (double y = -2.95; y < 3.0; y += 0.1) {
      floor.emplace_back(x, y, -0.05);
      if (x > 2.0 && x < 2.3) {
        for (double z = 0.05; z < 3.0; z += 0.1) obstacles.emplace_back(x, y, z);
      }
    }
  }
  all = floor;
  all.insert(all.end(), obstacles.begin(), obstacles.end());
  return maps::MakeWorld(maps::OccupancyMap::FromVoxels(0.1, all),
                         maps::OccupancyMap::FromVoxels(0.1, obstacles),
                         maps::OccupancyMap::FromVoxels(0.1, floor),
                         Box{Vector3d(-4, -3, 0), Vector3d(4, 3, 4)});
}

const maps::World& World() {
  static const maps::World world = WallWorld();
  return world;
}

Scenario WallScenario() {
  Scenario s;
  s.workspace = {Vector3d(-4, -3, 0), Vector3d(4, 3, 4)};
  return s;
}

// The UAV flies towards the wall and back up while the UGV waits 2 m from it.
Mission TimedMission() {
  Mission m;
  const Scenario s = WallScenario();
  const std::vector<Vector3d> uav = {{0.3, 0.0, 2.0}, {0.8, 0.0, 2.2}, {1.3, 0.0, 2.0}};
  for (std::size_t k = 0; k < uav.size(); ++k) {
    const Vector3d p_WO = UgvPointInWorld(Vector3d::Zero(), 0.0, s.robot.winch.p_GO);
    m.waypoints.push_back({.p_WG = Vector3d::Zero(),
                           .yaw_WG = 0.0,
                           .p_WA = uav[k],
                           .tether_length = 1.05 * (uav[k] - p_WO).norm(),
                           .time_s = 5.0 * static_cast<double>(k)});
  }
  return m;
}

constexpr double kAirborne = 2.0;  // when the law starts [s]
constexpr double kEnd = 14.0;      // end of the run [s]

std::string Csv(double v) { return fmt::format("{:.6f}", v); }

// A run folder whose recording follows the time law exactly, the tether on its planned
// catenary. `edit` changes the recording's rows before they are written.
struct Rows {
  std::vector<std::vector<double>> uav, ugv;
  std::vector<std::vector<std::vector<double>>> tether;  // per frame: t, x, y, z, tension
  std::vector<std::string> events;
};

Rows FollowingRows() {
  const Scenario s = WallScenario();
  const Mission mission = TimedMission();
  const EvaluationSetup setup = MakeEvaluationSetup(s, mission);
  const PlanReference law(setup.waypoints, LawClock{.start_s = kAirborne});
  Rows rows;
  for (int i = 0; i <= static_cast<int>(kEnd * 10); ++i) {
    const double t = 0.1 * i;
    const Waypoint w = law.At(t);
    const int wp = std::min(2, static_cast<int>(std::max(0.0, t - kAirborne) / 5.0) + 1);
    rows.uav.push_back({t, w.p_WA.x(), w.p_WA.y(), w.p_WA.z(), static_cast<double>(wp)});
    rows.ugv.push_back({t, w.p_WG.x(), w.p_WG.y(), w.p_WG.z(), w.tether_length});
    if (i % 5 != 0) continue;
    const catenary::Catenary c = PlannedCatenary(w, setup);
    std::vector<Vector3d> points = catenary::SamplePoints(c, 12);
    std::vector<std::vector<double>> frame;
    for (int j = 11; j >= 0; --j) {  // from the UAV to the outlet
      const double arclength = c.length * j / 11.0;
      frame.push_back({t,
                       points[static_cast<std::size_t>(j)].x(),
                       points[static_cast<std::size_t>(j)].y(),
                       points[static_cast<std::size_t>(j)].z(),
                       catenary::TensionAtArclength(c, arclength)});
    }
    rows.tether.push_back(frame);
  }
  rows.events = {"0.000,start,0,1.0,uav on the platform",
                 "0.000,takeoff,0,0.0,",
                 Csv(kAirborne) + ",airborne,0,2.0,"};
  for (int k = 0; k < 3; ++k) {
    rows.events.push_back(Csv(kAirborne + 5.0 * k) + ",waypoint_reached," + std::to_string(k) +
                          ",0.0,");
  }
  return rows;
}

void Write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

fs::path WriteFolder(const std::string& name, const Rows& rows) {
  const fs::path dir = fs::path(::testing::TempDir()) / ("validation_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  SaveScenario(dir / "config.yaml", WallScenario());
  SaveMission(dir / "mission.yaml", TimedMission());
  std::string uav =
      "t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,target_x,target_y,target_z,waypoint,thrust,"
      "tension,airborne\n";
  for (const auto& r : rows.uav) {
    uav += fmt::format("{},{},{},{},0,0,0,0,0,0,1,0,0,0,{},{},{},{},15,0.5,1\n",
                       Csv(r[0]),
                       Csv(r[1]),
                       Csv(r[2]),
                       Csv(r[3]),
                       Csv(r[1]),
                       Csv(r[2]),
                       Csv(r[3]),
                       static_cast<int>(r[4]));
  }
  std::string ugv =
      "t,x,y,z,yaw,vx,vy,yaw_rate,target_x,target_y,target_yaw,waypoint,tether_length,"
      "tether_rate,drum_angle,target_length,tension_uav,tension_drum,tether_contacts\n";
  for (const auto& r : rows.ugv) {
    ugv += fmt::format("{},{},{},{},0,0,0,0,0,0,0,0,{},0,0,{},0,0,0\n",
                       Csv(r[0]),
                       Csv(r[1]),
                       Csv(r[2]),
                       Csv(r[3]),
                       Csv(r[4]),
                       Csv(r[4]));
  }
  std::string tether = "t,joint,x,y,z,tension,on_drum\n";
  for (const auto& frame : rows.tether) {
    for (std::size_t j = 0; j < frame.size(); ++j) {
      const auto& r = frame[j];
      tether += fmt::format(
          "{},{},{},{},{},{},0\n", Csv(r[0]), j, Csv(r[1]), Csv(r[2]), Csv(r[3]), Csv(r[4]));
    }
  }
  std::string events = "t,event,waypoint,value,detail\n";
  for (const std::string& e : rows.events) events += e + "\n";
  Write(dir / "uav.csv", uav);
  Write(dir / "ugv.csv", ugv);
  Write(dir / "tether.csv", tether);
  Write(dir / "events.csv", events);
  Write(dir / "summary.json",
        R"({"schema": "marsupial-summary/1", "status": "completed", "message": "",
            "sim_time": 14.0, "wall_time": 1.0, "real_time_factor": 14.0, "targets_reached": 3,
            "targets_missed": 0, "targets_total": 3, "backend": "exact", "step": 0.001,
            "steps": 14000, "tether_step_min": 0.001, "winch_mode": "rtta",
            "tracking": "trajectory"})");
  return dir;
}

Validation Evaluate(const std::string& name, const Rows& rows) {
  return EvaluateRunFolder(WriteFolder(name, rows), &World()).metrics.validation;
}

std::string Joined(const std::vector<std::string>& reasons) {
  std::string out;
  for (const std::string& r : reasons) out += r + "\n";
  return out;
}

bool HasReason(const Validation& v, const std::string& start) {
  for (const std::string& r : v.reasons) {
    if (r.rfind(start, 0) == 0) return true;
  }
  return false;
}

TEST(ValidateRun, ARunThatFollowsItsPlanIsValidated) {
  const Validation v = Evaluate("unedited", FollowingRows());
  EXPECT_TRUE(v.validated) << Joined(v.reasons);
  EXPECT_TRUE(v.tracking.timed);
  EXPECT_DOUBLE_EQ(v.law_start_s, kAirborne);
  EXPECT_LT(v.tracking.uav.max, 1e-5);
  EXPECT_LT(v.tracking.length.max, 1e-5);
  // The UAV's nearest approach is the last waypoint, 0.7 m from the wall face.
  EXPECT_NEAR(v.clearance.uav.min_m, 0.7, 1e-6);
  EXPECT_NEAR(v.catenary_deviation.planned_max.max, 0.0, 1e-4);
  EXPECT_NEAR(v.catenary_deviation.through_ends_max.max, 0.0, 1e-2);
  EXPECT_LT(v.tension_uav.relative_error.max, 1e-5);
}

TEST(ValidateRun, ATetherCloserThanRequiredIsNotValidated) {
  Rows rows = FollowingRows();
  // One joint of one frame 0.1 m from the wall: 0.1 m closer than the required 0.2 m.
  rows.tether[14][5][1] = 1.9;
  const Validation v = Evaluate("tether_close", rows);
  EXPECT_FALSE(v.validated);
  ASSERT_EQ(v.reasons.size(), 1u) << Joined(v.reasons);
  EXPECT_TRUE(HasReason(v, "tether clearance 0.100 m at t = 7.00 s")) << Joined(v.reasons);
  EXPECT_NEAR(v.clearance.tether.min_m, 0.1, 1e-6);
  EXPECT_EQ(v.contacts.tether.count, 0);
}

TEST(ValidateRun, AUavContactIsNotValidated) {
  Rows rows = FollowingRows();
  for (auto& r : rows.uav) {
    if (r[0] > 6.0 && r[0] < 6.45) r[1] = 1.85;  // 0.15 m from the wall: inside the 0.3 m sphere
  }
  const Validation v = Evaluate("uav_contact", rows);
  EXPECT_FALSE(v.validated);
  EXPECT_TRUE(HasReason(v, "UAV contact: 1 episode(s) with obstacles, the first at t = 6.10 s"))
      << Joined(v.reasons);
  EXPECT_EQ(v.contacts.uav.count, 1);
  EXPECT_NEAR(v.clearance.uav.min_m, 0.15, 1e-6);
}

TEST(ValidateRun, AMissedWaypointIsNotValidated) {
  Rows rows = FollowingRows();
  rows.events.back() = Csv(kAirborne + 10.0) + ",waypoint_missed,2,0.0,";
  const Validation v = Evaluate("missed", rows);
  EXPECT_FALSE(v.validated);
  ASSERT_EQ(v.reasons.size(), 1u) << Joined(v.reasons);
  EXPECT_EQ(v.reasons[0], "2 of 3 targets reached");
}

TEST(ValidateRun, TrackingBeyondItsLimitIsNotValidated) {
  Rows rows = FollowingRows();
  for (auto& r : rows.uav) {
    if (r[0] > 5.0 && r[0] < 7.0) r[2] += 0.15;     // 0.15 m sideways, the limit is 0.1 m
    if (std::abs(r[0] - 6.0) < 1e-9) r[2] += 0.03;  // the largest, 0.18 m at 6 s
  }
  const Validation v = Evaluate("tracking", rows);
  EXPECT_FALSE(v.validated);
  ASSERT_EQ(v.reasons.size(), 1u) << Joined(v.reasons);
  EXPECT_TRUE(HasReason(
      v, "UAV tracking error up to 0.180 m at t = 6.00 s against the time law (limit 0.100"))
      << Joined(v.reasons);
}

TEST(ValidateRun, AMissionWithoutTimesReportsTrackingWithoutJudgingIt) {
  Rows rows = FollowingRows();
  for (auto& r : rows.uav) r[2] += 0.15;
  const fs::path dir = WriteFolder("untimed", rows);
  Mission untimed = TimedMission();
  for (Waypoint& w : untimed.waypoints) w.time_s.reset();
  SaveMission(dir / "mission.yaml", untimed);
  const Validation v = EvaluateRunFolder(dir, &World()).metrics.validation;
  EXPECT_FALSE(v.tracking.timed);
  EXPECT_NEAR(v.tracking.uav.max, 0.15, 1e-5);
  EXPECT_TRUE(v.validated) << Joined(v.reasons);
}

// Recording of one state: the UAV, the UGV and the tether on the catenary verify checks.
Recording OneState(const Waypoint& s, const EvaluationSetup& setup) {
  Recording r;
  r.uav.push_back({.t = 0.0, .p_WA = s.p_WA});
  r.ugv.push_back({.t = 0.0, .p_WG = s.p_WG, .yaw = s.yaw_WG, .tether_length = s.tether_length});
  const Vector3d p_WO = UgvPointInWorld(s.p_WG, s.yaw_WG, setup.p_GO);
  const catenary::Catenary c =
      catenary::SolveCatenary({.p_WO = p_WO,
                               .p_WA = s.p_WA,
                               .length = s.tether_length,
                               .weight_per_length = setup.weight_per_length,
                               .ground_z = s.p_WG.z()});
  const int count = std::max(2, static_cast<int>(std::ceil(c.length / 0.1)) + 1);
  std::vector<Vector3d> points = catenary::SamplePoints(c, count);
  TetherFrame frame;
  frame.p_WJ.assign(points.rbegin(), points.rend());
  frame.on_drum.assign(points.size(), false);
  frame.p_WO = points.front();
  r.tether.push_back(frame);
  return r;
}

TEST(ValidateRun, ClearancesAgreeWithVerifyOnTheSameStates) {
  const Scenario scenario = WallScenario();
  const EvaluationSetup setup = MakeEvaluationSetup(scenario, TimedMission());
  // The verdict measures the flown states themselves: verify's nominal rule.
  planner::VerifyOptions options = planner::MakeVerifyOptions(scenario);
  options.robust.reset();
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> ugv_x(0.2, 1.6), uav_x(0.6, 2.0), y(-1.0, 1.0),
      z(1.0, 2.8), yaw(-M_PI, M_PI), slack(1.01, 1.3);
  int near = 0;
  for (int i = 0; i < 40; ++i) {
    Waypoint s;
    s.p_WG = Vector3d(ugv_x(rng), y(rng), 0.0);
    s.yaw_WG = yaw(rng);
    s.p_WA = Vector3d(uav_x(rng), y(rng), z(rng));
    s.tether_length = slack(rng) * (s.p_WA - UgvPointInWorld(s.p_WG, s.yaw_WG, setup.p_GO)).norm();
    const planner::VerifyReport report = planner::VerifyPath({s}, World().obstacles, options);
    const Validation v = ValidateRun(OneState(s, setup), setup, &World(), PaperMetrics{}, {});
    EXPECT_NEAR(v.clearance.uav.min_m, report.minimum.uav, 1e-9) << i;
    EXPECT_NEAR(v.clearance.ugv.min_m, report.minimum.ugv, 1e-9) << i;
    EXPECT_NEAR(v.clearance.tether.min_m, report.minimum.tether, 1e-9) << i;
    if (report.minimum.ugv < 0.8 && report.minimum.tether < 0.8) ++near;
  }
  EXPECT_GE(near, 10);  // the sweep reaches the wall, not only the cap
}

// A settled exact-backend tether between a held outlet and UAV, recorded as one frame.
Recording SettledSpan(double span,
                      double elevation_deg,
                      double slack,
                      const EvaluationSetup& setup) {
  const Vector3d p_WO = setup.p_GO;  // the UGV at the origin, heading 0
  const double e = elevation_deg * M_PI / 180.0;
  const Vector3d p_WA = p_WO + span * Vector3d(std::cos(e), 0.0, std::sin(e));
  const double length = slack * span;
  const catenary::Catenary c = catenary::SolveCatenary(
      {.p_WO = p_WO, .p_WA = p_WA, .length = length, .weight_per_length = setup.weight_per_length});
  sim::ExactChainParams params = sim::ExactChainParamsFrom(TetherConfig{});
  params.drag = 0.15;
  const int n = static_cast<int>(std::lround(length / params.element_length));
  std::vector<Vector3d> start = catenary::SamplePoints(c, n + 1);
  std::reverse(start.begin(), start.end());  // end A at the UAV
  sim::ExactChain chain(params, start);
  sim::ChainEnd a, b;
  a.p_W = p_WA;
  b.p_W = p_WO;
  for (int i = 0; i < 1500; ++i) {
    EXPECT_EQ(chain.Step(0.01, a, b).status, sim::ChainStepStatus::kOk);
  }
  Recording r;
  r.uav.push_back({.t = 0.0, .p_WA = p_WA});
  r.ugv.push_back({.t = 0.0, .p_WG = Vector3d::Zero(), .tether_length = chain.length()});
  TetherFrame frame;
  for (int j = 0; j <= chain.size(); ++j) {
    frame.p_WJ.push_back(chain.JointPosition(j));
    frame.tension.push_back(chain.Tension(j));
    frame.on_drum.push_back(false);
  }
  frame.p_WO = p_WO;
  r.tether.push_back(frame);
  return r;
}

TEST(ValidateRun, TensionAtTheUavMatchesTheExactBackendsSettledTether) {
  const Scenario scenario = WallScenario();
  struct Span {
    double span, elevation_deg, slack;
  };
  for (const Span& sp : {Span{5.0, 0.0, 1.02}, Span{8.0, 20.0, 1.05}, Span{4.0, 45.0, 1.1}}) {
    EvaluationSetup setup = MakeEvaluationSetup(scenario, Mission{});
    const Recording r = SettledSpan(sp.span, sp.elevation_deg, sp.slack, setup);
    const double e = sp.elevation_deg * M_PI / 180.0;
    setup.waypoints = {{.p_WG = Vector3d::Zero(),
                        .yaw_WG = 0.0,
                        .p_WA = setup.p_GO + sp.span * Vector3d(std::cos(e), 0.0, std::sin(e)),
                        .tether_length = r.ugv.front().tether_length,
                        .time_s = 0.0}};
    const Validation v = ValidateRun(r, setup, nullptr, PaperMetrics{}, {});
    ASSERT_TRUE(v.tension_uav.planned);
    std::printf(
        "span %.0f m, elevation %.0f deg, slack %.2f: tension at the UAV %.3f N, "
        "relative error %.3f %%\n",
        sp.span,
        sp.elevation_deg,
        sp.slack,
        v.tension_uav.max_n,
        100.0 * v.tension_uav.relative_error.max);
    EXPECT_LT(v.tension_uav.relative_error.max, 0.01) << sp.span;
  }
}

}  // namespace
}  // namespace marsupial::eval
