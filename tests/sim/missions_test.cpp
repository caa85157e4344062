// Whole missions on the ode backend: the paper's scenarios 1-3 on flat ground and the theatre
// mission on its map, in both winch modes, judged from the recorded CSV rows.
#include <algorithm>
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
// `acceptance` test) flies them all. Other backends fly whole missions, except under
// MARSUPIAL_SHORT_MISSIONS=1 (the sanitizer build's `sanitize` test), where every backend flies
// the shortened ones.
int WaypointsToFly(TetherBackend backend, int total, int ode_waypoints) {
  const bool shorten =
      std::getenv("MARSUPIAL_SHORT_MISSIONS") != nullptr ||
      (backend == TetherBackend::kOde && std::getenv("MARSUPIAL_FULL_MISSIONS") == nullptr);
  return shorten ? std::min(total, ode_waypoints) : total;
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
  double stretch = 0.0;  // Largest |joint distance - rest length| of tether.csv [m].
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

// Over every frame of a tether.csv text, the largest difference between the distance of two
// consecutive hanging joints and the rest length the first one records [m].
double LargestStretch(const std::string& csv) {
  struct Row {
    int joint = 0;
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    bool on_drum = false;
    double rest = 0.0;
  };
  std::istringstream in(csv);
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "t,joint,x,y,z,tension,on_drum,rest_length");
  double largest = 0.0;
  Row previous;
  bool have_previous = false;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    std::vector<std::string> cells;
    for (std::string cell; std::getline(fields, cell, ',');) cells.push_back(cell);
    Row row{std::stoi(cells[1]),
            Eigen::Vector3d(std::stod(cells[2]), std::stod(cells[3]), std::stod(cells[4])),
            cells[6] == "1",
            std::stod(cells[7])};
    if (have_previous && row.joint == previous.joint + 1 && !row.on_drum && !previous.on_drum) {
      largest = std::max(largest, std::abs((row.p - previous.p).norm() - previous.rest));
    }
    previous = row;
    have_previous = true;
  }
  return largest;
}

double PathLength(const std::vector<Eigen::Vector3d>& points, int dims) {
  double length = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    length += (points[i] - points[i - 1]).head(dims).norm();
  }
  return length;
}

// Longest step between consecutive recorded points [m].
double LongestStep(const std::vector<Eigen::Vector3d>& points, int dims) {
  double longest = 0.0;
  for (std::size_t i = 1; i < points.size(); ++i) {
    longest = std::max(longest, (points[i] - points[i - 1]).head(dims).norm());
  }
  return longest;
}

// Bounds [m] on the length of any path that passes within `tolerance` [m] of each vertex of
// `polyline` in turn. Lower: the polyline's length less tolerance × sum_j |u_(j-1) - u_j| over
// its segments' unit directions u (zero before the first and after the last), since by the
// convexity of the norm |w + d| >= |w| + u.d for the segment w, its direction u and any change d
// of its ends. Upper: 4 % and 0.4 m over the polyline, for tracking, settling and drift while
// holding (measured up to 0.52 m over 800 s, test2's UAV on the ode backend).
struct LengthBounds {
  double low = 0.0;
  double high = 0.0;
};
LengthBounds PolylineBounds(const std::vector<Eigen::Vector3d>& polyline,
                            int dims,
                            double tolerance) {
  const double length = PathLength(polyline, dims);
  double turning = 0.0;
  Eigen::VectorXd previous = Eigen::VectorXd::Zero(dims);
  for (std::size_t i = 0; i < polyline.size(); ++i) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(dims);
    if (i + 1 < polyline.size()) {
      const Eigen::VectorXd w = (polyline[i + 1] - polyline[i]).head(dims);
      if (w.norm() > 1e-12) u = w.normalized();
    }
    turning += (u - previous).norm();
    previous = u;
  }
  return {std::max(0.0, length - tolerance * turning), 1.04 * length + 0.4};
}

// The recorded path's length within the bounds of its waypoint polyline; the tolerance grows by
// the longest recorded step, as the samples straddle the point of closest approach.
::testing::AssertionResult LengthWithinBounds(const std::vector<Eigen::Vector3d>& path,
                                              const std::vector<Eigen::Vector3d>& polyline,
                                              int dims,
                                              double tolerance) {
  const LengthBounds bounds = PolylineBounds(polyline, dims, tolerance + LongestStep(path, dims));
  const double length = PathLength(path, dims);
  if (length >= bounds.low && length <= bounds.high) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure()
         << "path " << length << " m outside [" << bounds.low << ", " << bounds.high
         << "] m of the polyline " << PathLength(polyline, dims) << " m";
}

// The path scaled about its first point by `factor`: its length times factor.
std::vector<Eigen::Vector3d> Scaled(const std::vector<Eigen::Vector3d>& path, double factor) {
  std::vector<Eigen::Vector3d> scaled;
  for (const Eigen::Vector3d& p : path)
    scaled.push_back(path.front() + factor * (p - path.front()));
  return scaled;
}

// The path within its bounds, and, for a whole mission (`whole`) with a polyline of 3 m or more,
// the same path 10 % shorter or 10 % longer outside them: the bounds are tight enough to fail. A
// mission cut to its first waypoints has too short a path for the upper bound's 0.4 m.
void ExpectPathWithinTightBounds(const std::vector<Eigen::Vector3d>& path,
                                 const std::vector<Eigen::Vector3d>& polyline,
                                 int dims,
                                 double tolerance,
                                 bool whole,
                                 const std::string& name) {
  SCOPED_TRACE(name);
  EXPECT_TRUE(LengthWithinBounds(path, polyline, dims, tolerance));
  if (!whole || PathLength(polyline, dims) < 3.0) return;
  const bool short_passes = LengthWithinBounds(Scaled(path, 0.9), polyline, dims, tolerance);
  const bool long_passes = LengthWithinBounds(Scaled(path, 1.1), polyline, dims, tolerance);
  EXPECT_FALSE(short_passes && long_passes) << "a path 10 % short and one 10 % long both pass";
  ::testing::Test::RecordProperty(name + "_path", std::to_string(PathLength(path, dims)));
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
  run.stretch = LargestStretch(tether.str());
  return run;
}

// The UAV's polyline: from where it started through its waypoints.
std::vector<Eigen::Vector3d> UavPolyline(const Eigen::Vector3d& start, const Mission& mission) {
  std::vector<Eigen::Vector3d> polyline{start};
  for (const Waypoint& w : mission.waypoints) polyline.push_back(w.p_WA);
  return polyline;
}

// The UGV's polyline: its waypoints (it starts at the first).
std::vector<Eigen::Vector3d> UgvPolyline(const Mission& mission) {
  std::vector<Eigen::Vector3d> polyline;
  for (const Waypoint& w : mission.waypoints) polyline.push_back(w.p_WG);
  return polyline;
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
  const bool whole = static_cast<int>(mission.waypoints.size()) == total;
  const RunResult run = Simulate(mission, mode, backend, nullptr);
  ASSERT_EQ(run.summary.status, SimStatus::kCompleted) << run.summary.message;
  EXPECT_EQ(run.summary.targets_reached, static_cast<int>(mission.waypoints.size()));
  EXPECT_EQ(run.summary.targets_missed, 0);

  // Path lengths against the polyline from the start through the waypoints.
  const SimConfig defaults;
  ExpectPathWithinTightBounds(
      run.uav, UavPolyline(run.uav.front(), mission), 3, defaults.uav_tolerance, whole, "uav");
  ExpectPathWithinTightBounds(
      run.ugv, UgvPolyline(mission), 2, defaults.ugv_tolerance, whole, "ugv");
  RecordProperty("sim_time", std::to_string(run.summary.sim_time_s));
  // The exact backend's elements are rigid: in every frame, consecutive hanging joints lie their
  // element's rest length apart, to the file's micrometre digits.
  RecordProperty("stretch", std::to_string(run.stretch));
  if (backend == TetherBackend::kExact) {
    EXPECT_LT(run.stretch, 1e-5);
  }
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
  const bool whole = mission.waypoints.size() == 100;  // the first 100 of the theatre mission
  const int n = static_cast<int>(mission.waypoints.size());
  Box box = Box::Empty();
  for (const Waypoint& w : mission.waypoints) box = box.Including(w.p_WG).Including(w.p_WA);
  const maps::World world = maps::LoadWorld(map_path, box.Inflated(2.0));
  const RunResult run = Simulate(mission, mode, backend, &world);
  ASSERT_EQ(run.summary.status, SimStatus::kCompleted) << run.summary.message;
  EXPECT_EQ(run.summary.targets_reached, n) << run.events;
  const SimConfig defaults;
  ExpectPathWithinTightBounds(
      run.uav, UavPolyline(run.uav.front(), mission), 3, defaults.uav_tolerance, whole, "uav");
  ExpectPathWithinTightBounds(
      run.ugv, UgvPolyline(mission), 2, defaults.ugv_tolerance, whole, "ugv");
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
