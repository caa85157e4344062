// Whole missions on the ode backend: the paper's scenarios 1-3 on flat ground and the theatre
// mission on its map, in both winch modes, judged from the recorded CSV rows.
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/eval/csv_recorder.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/recorder.hpp"
#include "marsupial/sim/simulation.hpp"

namespace marsupial::sim {
namespace {

const std::filesystem::path kData = MARSUPIAL_SHARED_DATA_DIR;

// The ode backend runs about 3x faster than real time here, so by default (the `long` test in
// CI) it flies the first `ode_waypoints` of a mission; MARSUPIAL_FULL_MISSIONS=1 (the
// `acceptance` test) flies them all. Other backends fly whole missions.
int WaypointsToFly(TetherBackend backend, int total, int ode_waypoints) {
  if (backend != TetherBackend::kOde || std::getenv("MARSUPIAL_FULL_MISSIONS") != nullptr) {
    return total;
  }
  return std::min(total, ode_waypoints);
}

// Skips (returns true) when this build has no such backend.
bool BackendMissing(TetherBackend backend) {
  try {
    SimConfig sim;
    sim.backend = backend;
    const Model model = MakeModel(RobotConfig{}, TetherConfig{}, sim);
    Mission mission;
    mission.waypoints.push_back({});
    Simulation probe(model, mission);
    return false;
  } catch (const InputError&) {
    return true;
  }
}

struct RunResult {
  SimSummary summary;
  std::vector<Eigen::Vector3d> uav;
  std::vector<Eigen::Vector3d> ugv;
  std::string events;
};

// The x, y, z columns (1-3) of a CSV text with a header.
std::vector<Eigen::Vector3d> Positions(const std::string& csv) {
  std::vector<Eigen::Vector3d> points;
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::string cell;
    Eigen::Vector3d p;
    std::getline(fields, cell, ',');
    for (int i = 0; i < 3; ++i) {
      std::getline(fields, cell, ',');
      p[i] = std::stod(cell);
    }
    points.push_back(p);
  }
  return points;
}

double PathLength(const std::vector<Eigen::Vector3d>& points, int dims) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length += (points[i] - points[i - 1]).head(dims).norm();
  }
  return length;
}

RunResult Simulate(const Mission& mission,
                   WinchMode mode,
                   TetherBackend backend,
                   const maps::World* world) {
  SimConfig sim;
  sim.winch_mode = mode;
  sim.backend = backend;
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, sim, world);
  std::ostringstream uav, ugv, events, tether;
  eval::CsvRecorder recorder(uav, ugv, events, tether);
  RunResult run;
  run.summary = marsupial::sim::Simulate(model, mission, {}, &recorder);
  run.uav = Positions(uav.str());
  run.ugv = Positions(ugv.str());
  run.events = events.str();
  return run;
}

class ScenarioTest
    : public ::testing::TestWithParam<std::tuple<const char*, WinchMode, TetherBackend>> {};

TEST_P(ScenarioTest, ReachesEveryTargetAlongTheWaypointPolyline) {
  const auto [file, mode, backend] = GetParam();
  const std::filesystem::path path = kData / "missions" / file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "no shared data at " << path;
  if (BackendMissing(backend)) GTEST_SKIP() << "no " << EnumName(backend) << " backend";
  Mission mission = LoadMission(path);
  const int total = static_cast<int>(mission.waypoints.size());
  mission.waypoints.resize(WaypointsToFly(backend, total, 3));
  const RunResult run = Simulate(mission, mode, backend, nullptr);
  ASSERT_EQ(run.summary.status, SimStatus::kCompleted) << run.summary.message;
  EXPECT_EQ(run.summary.targets_reached, static_cast<int>(mission.waypoints.size()));
  EXPECT_EQ(run.summary.targets_missed, 0);

  // Path lengths against the polyline from the start through the waypoints.
  const double tolerance = 0.15;
  const int n = static_cast<int>(mission.waypoints.size());
  std::vector<Eigen::Vector3d> uav_poly{run.uav.front()};
  std::vector<Eigen::Vector3d> ugv_poly{mission.waypoints.front().p_WG};
  for (const Waypoint& w : mission.waypoints) {
    uav_poly.push_back(w.p_WA);
    ugv_poly.push_back(w.p_WG);
  }
  const double uav_poly_length = PathLength(uav_poly, 3);
  const double ugv_poly_length = PathLength(ugv_poly, 2);
  const double uav_length = PathLength(run.uav, 3);
  const double ugv_length = PathLength(run.ugv, 2);
  EXPECT_GE(uav_length, uav_poly_length - 2.0 * tolerance * n);
  EXPECT_LE(uav_length, 1.05 * uav_poly_length + 0.5);
  EXPECT_GE(ugv_length, ugv_poly_length - 2.0 * tolerance * n);
  EXPECT_LE(ugv_length, 1.05 * ugv_poly_length + 0.5);
  RecordProperty("uav_path", std::to_string(uav_length));
  RecordProperty("ugv_path", std::to_string(ugv_length));
  RecordProperty("sim_time", std::to_string(run.summary.sim_time_s));
}

INSTANTIATE_TEST_SUITE_P(
    PaperScenarios,
    ScenarioTest,
    ::testing::Combine(::testing::Values("test1.yaml", "test2.yaml", "test3.yaml"),
                       ::testing::Values(WinchMode::kRtta, WinchMode::kPtr),
                       ::testing::Values(TetherBackend::kOde, TetherBackend::kExact)),
    [](const auto& info) {
      std::string file = std::get<0>(info.param);
      return file.substr(0, file.find('.')) + "_" + std::string(EnumName(std::get<1>(info.param))) +
             "_" + std::string(EnumName(std::get<2>(info.param)));
    });

class TheatreTest : public ::testing::TestWithParam<std::tuple<WinchMode, TetherBackend>> {};

TEST_P(TheatreTest, FirstWaypointsOfTheTheatreMissionRunToTheEnd) {
  const std::filesystem::path mission_path = kData / "missions" / "teatro_mission.yaml";
  const std::filesystem::path map_path = kData / "maps" / "teatro.bt";
  if (!std::filesystem::exists(mission_path) || !std::filesystem::exists(map_path)) {
    GTEST_SKIP() << "no shared data at " << kData;
  }
  const auto [mode, backend] = GetParam();
  if (BackendMissing(backend)) GTEST_SKIP() << "no " << EnumName(backend) << " backend";
  Mission mission = LoadMission(mission_path);
  mission.waypoints.resize(WaypointsToFly(backend, 100, 6));
  const int n = static_cast<int>(mission.waypoints.size());
  Box box = Box::Empty();
  for (const Waypoint& w : mission.waypoints) box = box.Including(w.p_WG).Including(w.p_WA);
  const maps::World world = maps::LoadWorld(map_path, box.Inflated(2.0));
  const RunResult run = Simulate(mission, mode, backend, &world);
  ASSERT_EQ(run.summary.status, SimStatus::kCompleted) << run.summary.message;
  EXPECT_EQ(run.summary.targets_reached, n) << run.events;
}

INSTANTIATE_TEST_SUITE_P(Theatre,
                         TheatreTest,
                         ::testing::Combine(::testing::Values(WinchMode::kRtta, WinchMode::kPtr),
                                            ::testing::Values(TetherBackend::kOde,
                                                              TetherBackend::kExact)),
                         [](const auto& info) {
                           return std::string(EnumName(std::get<0>(info.param))) + "_" +
                                  std::string(EnumName(std::get<1>(info.param)));
                         });

}  // namespace
}  // namespace marsupial::sim
