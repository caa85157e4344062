// Tests of reading and writing scenario files.
#include "marsupial/mission/scenario_io.hpp"

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <unistd.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

namespace fs = std::filesystem;

std::string ErrorOf(const std::string& text, const std::string& source = "scenario.yaml") {
  try {
    ParseScenario(text, source);
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

/// A fresh folder under the test's binary directory.
fs::path TempDir(const std::string& name) {
  const fs::path dir = fs::path(MARSUPIAL_BINARY_DIR) / "tests_tmp" / ("scenario_io_" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void WriteFile(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
}

Scenario EveryFieldChanged() {
  Scenario s;
  s.map = {.path = "/maps/stage_1.bt",
           .traversability_path = "/maps/stage_1_traversability.bt",
           .obstacles_path = "/maps/stage_1_obstacles.bt",
           .unknown_space = UnknownSpace::kOccupied};
  s.workspace = {.min = {-9, -5, 0}, .max = {5, 5, 10}};
  s.start = {.p_WG_xy = {0.1, -0.2}, .yaw_WG = 3.14, .p_WA = Eigen::Vector3d(0.2, 0, 1.2)};
  s.goal = {.p_WA = {-3.5, 0.0, 2.5}, .tolerance = 0.1 + 0.2};
  s.robot.ugv.body_size = {1.0, 0.7, 1.0};
  s.robot.ugv.mass = 55.5;
  s.robot.uav.clearance = 0.45;
  s.robot.winch.p_GO = {0.0, 0.0, 0.35};
  s.robot.winch.capacity = 30.0;
  s.tether.max_length = 25.0;
  s.tether.linear_density = 1.0 / 3.0;
  s.tether.initial_free_elements = 12;
  s.planner.planner = PlannerKind::kBitStar;
  s.planner.stop_rule = StopRule::kIterations;
  s.planner.iterations = 1234;
  s.optimizer.enabled = false;
  s.optimizer.shortcut = false;
  s.optimizer.weights.tether_length = 0.0;
  s.sim.backend = TetherBackend::kOde;
  s.sim.winch_mode = WinchMode::kPtr;
  s.sim.step_s = 1e-4;
  s.sim.realtime = true;
  s.sim.gains.uav.attitude = 55.0;
  s.seed = std::numeric_limits<std::uint64_t>::max();
  return s;
}

TEST(ParseScenario, EmptyDocumentGivesTheDefaults) {
  EXPECT_EQ(ParseScenario("", "empty.yaml"), Scenario{});
  EXPECT_EQ(ParseScenario("# nothing\n", "empty.yaml"), Scenario{});
}

TEST(FormatScenario, DefaultsRoundTrip) {
  EXPECT_EQ(ParseScenario(FormatScenario(Scenario{}), "config.yaml"), Scenario{});
}

TEST(FormatScenario, EveryKindOfFieldRoundTrips) {
  const Scenario scenario = EveryFieldChanged();
  const std::string text = FormatScenario(scenario);
  const Scenario back = ParseScenario(text, "/run/config.yaml");
  EXPECT_EQ(back, scenario) << text;
  EXPECT_EQ(FormatScenario(back), text);
}

TEST(FormatScenario, TextThatLooksLikeYamlRoundTrips) {
  for (const char* path : {"builtin:wall", "/a b/c: d.bt", "/x/#1.bt", "/x/true", "/x/'q\".bt"}) {
    Scenario scenario;
    scenario.map.path = path;
    EXPECT_EQ(ParseScenario(FormatScenario(scenario), "/c.yaml").map.path, path);
  }
}

TEST(FormatScenario, WritesEveryBlockWithItsDefaults) {
  const std::string text = FormatScenario(Scenario{});
  for (const char* expected : {"\nmap:\n",
                               "  unknown_space: free\n",
                               "\nworkspace:\n  min: [-10, -10, 0]\n",
                               "  uav_position: ~\n",
                               "\n    winch:\n",
                               "    outlet: [0, 0, 1.25]\n",
                               "  linear_density: 0.06666666666666667\n",
                               "  planner: rrtstar\n",
                               "  stop_rule: converged\n",
                               "\nsim:\n  backend: exact\n  step: 0.001\n",
                               "  realtime: false\n",
                               "\nseed: 0\n"}) {
    EXPECT_NE(text.find(expected), std::string::npos) << expected << " not in\n" << text;
  }
}

TEST(ParseScenario, GivenKeysOverrideTheDefaults) {
  const Scenario scenario = ParseScenario(
      "sim:\n  step: 0.002\n  winch_mode: ptr\nstart:\n  ugv_position: [1, 2]\n  uav_position: "
      "[1, 2, 3]\nseed: 42\n",
      "s.yaml");
  EXPECT_EQ(scenario.sim.step_s, 0.002);
  EXPECT_EQ(scenario.sim.winch_mode, WinchMode::kPtr);
  EXPECT_EQ(scenario.sim.ode_iterations, 50);
  EXPECT_EQ(scenario.start.p_WG_xy, Eigen::Vector2d(1, 2));
  EXPECT_EQ(scenario.start.p_WA, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(scenario.seed, 42u);
}

TEST(ParseScenario, InvalidValueNamesFileLineFieldValueAndRule) {
  const std::string text =
      "# line 1\nmap:\n  path: builtin:wall\nsim:\n  backend: ode\n  step: -1\n";
  EXPECT_EQ(ErrorOf(text), "scenario.yaml:6: sim.step = -1: must be > 0");
}

TEST(ParseScenario, UnknownKeysAreRejectedByName) {
  const std::string error = ErrorOf("sim:\n  step: 0.001\n  stepp: 2\n");
  EXPECT_EQ(error.rfind("scenario.yaml:3: sim.stepp: unknown key (expected one of ", 0), 0u)
      << error;
  EXPECT_NE(error.find("step"), std::string::npos);
  EXPECT_EQ(ErrorOf("robots:\n  ugv: {}\n").rfind("scenario.yaml:1: robots: unknown key", 0), 0u);
  EXPECT_EQ(ErrorOf("robot:\n  winch:\n    drum: 1\n")
                .rfind("scenario.yaml:3: robot.winch.drum: unknown key", 0),
            0u);
}

TEST(ParseScenario, RepeatedKeysAreRejected) {
  EXPECT_EQ(ErrorOf("sim:\n  step: 0.001\n  step: 0.002\n"),
            "scenario.yaml:3: sim.step: is given twice");
}

TEST(ParseScenario, WrongTypesAreRejected) {
  EXPECT_EQ(ErrorOf("sim:\n  ode_iterations: 1.5\n"),
            "scenario.yaml:2: sim.ode_iterations = 1.5: must be an integer");
  EXPECT_EQ(ErrorOf("sim:\n  backend: bullet\n"),
            "scenario.yaml:2: sim.backend = bullet: must be one of ode, exact");
  EXPECT_EQ(ErrorOf("workspace:\n  min: [1, 2]\n"),
            "scenario.yaml:2: workspace.min = [1, 2]: must be a sequence of 3 numbers");
  EXPECT_EQ(ErrorOf("workspace:\n  min: [1, x, 2]\n"),
            "scenario.yaml:2: workspace.min[1] = x: must be a number");
  EXPECT_EQ(ErrorOf("sim:\n  realtime: yes\n"),
            "scenario.yaml:2: sim.realtime = yes: must be true or false");
  EXPECT_EQ(ErrorOf("seed: -1\n"), "scenario.yaml:1: seed = -1: must be an integer >= 0");
  EXPECT_EQ(ErrorOf("sim:\n  step: .inf\n"),
            "scenario.yaml:2: sim.step = .inf: must be a finite number");
  EXPECT_EQ(ErrorOf("sim: 3\n"), "scenario.yaml:1: sim = 3: must be a map");
  EXPECT_EQ(ErrorOf("- 1\n- 2\n"), "scenario.yaml:1: (document) = [1, 2]: must be a map of blocks");
}

TEST(ParseScenario, RulesAcrossBlocksNameTheFieldsLine) {
  EXPECT_EQ(ErrorOf("tether:\n  max_length: 30\n"),
            "scenario.yaml:2: tether.max_length = 30: must be <= robot.winch.capacity = 18.95");
}

TEST(ParseScenario, SyntaxErrorsGiveTheLine) {
  const std::string error = ErrorOf("sim:\n  step: [1, 2\n");
  EXPECT_EQ(error.rfind("scenario.yaml:", 0), 0u) << error;
  EXPECT_NE(error.find("invalid YAML"), std::string::npos) << error;
}

TEST(ParseScenario, MapPathsResolveAgainstTheScenarioFolder) {
  const Scenario scenario = ParseScenario(
      "map:\n  path: ../maps/a.bt\n  obstacles: /abs/a_obstacles.bt\n", "/data/scenarios/s.yaml");
  EXPECT_EQ(scenario.map.path, "/data/maps/a.bt");
  EXPECT_EQ(scenario.map.obstacles_path, "/abs/a_obstacles.bt");
  EXPECT_EQ(scenario.map.traversability_path, "");
  EXPECT_EQ(ParseScenario("map: {path: 'builtin:wall'}\n", "/x/s.yaml").map.path, "builtin:wall");
}

TEST(ParseScenario, ReferenceFilesFillStartGoalAndWorkspace) {
  const fs::path dir = TempDir("references");
  fs::create_directories(dir / "queries");
  WriteFile(dir / "queries/starts.yaml",
            "test_1:\n  initial_pos_ugv_x: 1.5\n  initial_pos_ugv_y: -2\n  initial_pos_ugv_z: 0.1\n"
            "  initial_pos_ugv_yaw: 0.5\n  initial_pos_uav_x: 1.6\n  initial_pos_uav_y: -2\n"
            "  initial_pos_uav_z: 1.3\ntest_2:\n  initial_pos_ugv_x: 4\n  initial_pos_ugv_y: 5\n");
  WriteFile(dir / "queries/goals.yaml",
            "g_1:\n  pose: {x: -3.5, y: 0.0, z: 2.5}\n  orientation: {x: 0, y: 0, z: 0, w: 1}\n");
  WriteFile(dir / "queries/ws.yaml",
            "ws_x_max: 5\nws_y_max: 5\nws_z_max: 10\nws_x_min: -9\nws_y_min: -5\nws_z_min: 0\n");
  WriteFile(dir / "s.yaml",
            "start:\n  file: queries/starts.yaml\n  key: test_2\n  ugv_yaw: 1.25\n"
            "goal: {file: queries/goals.yaml, key: g_1, tolerance: 0.3}\n"
            "workspace: {file: queries/ws.yaml}\n");
  const Scenario scenario = LoadScenario(dir / "s.yaml");
  EXPECT_EQ(scenario.start.p_WG_xy, Eigen::Vector2d(4, 5));
  EXPECT_EQ(scenario.start.yaw_WG, 1.25);
  EXPECT_FALSE(scenario.start.p_WA.has_value());
  EXPECT_EQ(scenario.goal.p_WA, Eigen::Vector3d(-3.5, 0.0, 2.5));
  EXPECT_EQ(scenario.goal.tolerance, 0.3);
  EXPECT_EQ(scenario.workspace.min, Eigen::Vector3d(-9, -5, 0));
  EXPECT_EQ(scenario.workspace.max, Eigen::Vector3d(5, 5, 10));

  // The formatted scenario holds the values, not the references, and reads back anywhere.
  const std::string text = FormatScenario(scenario);
  EXPECT_EQ(text.find("file:"), std::string::npos);
  EXPECT_EQ(ParseScenario(text, "/elsewhere/config.yaml"), scenario);

  WriteFile(dir / "bad_key.yaml", "start:\n  file: queries/starts.yaml\n  key: test_9\n");
  const std::string missing = [&] {
    try {
      LoadScenario(dir / "bad_key.yaml");
    } catch (const InputError& error) {
      return std::string(error.what());
    }
    return std::string("(no error)");
  }();
  EXPECT_EQ(missing,
            (dir / "bad_key.yaml").string() + ":3: start.key = test_9: not in " +
                (dir / "queries/starts.yaml").string() + " (test_1, test_2)");

  WriteFile(dir / "no_key.yaml", "start:\n  file: queries/starts.yaml\n");
  EXPECT_THROW(LoadScenario(dir / "no_key.yaml"), InputError);
  WriteFile(dir / "ws_key.yaml", "workspace:\n  file: queries/ws.yaml\n  key: a\n");
  EXPECT_THROW(LoadScenario(dir / "ws_key.yaml"), InputError);
}

TEST(ParseScenario, SharedDataQueriesAreUsableAsTheyAre) {
  const fs::path scenarios = fs::path(MARSUPIAL_SHARED_DATA_DIR) / "scenarios";
  if (!fs::exists(scenarios / "stage_1_starts.yaml")) {
    GTEST_SKIP() << "shared data absent: " << scenarios;
  }
  const fs::path dir = TempDir("shared");
  WriteFile(dir / "s.yaml",
            "map: {path: " + (scenarios.parent_path() / "maps/stage_1.bt").string() +
                "}\nworkspace: {file: " + (scenarios / "stage_1_workspace.yaml").string() +
                "}\nstart: {file: " + (scenarios / "stage_1_starts.yaml").string() +
                ", key: test_1}\ngoal: {file: " + (scenarios / "stage_1_goals.yaml").string() +
                ", key: stage_1_pos_final_2}\n");
  const Scenario scenario = LoadScenario(dir / "s.yaml");
  EXPECT_EQ(scenario.start.p_WG_xy, Eigen::Vector2d(0.0, 0.0));
  EXPECT_EQ(scenario.start.yaw_WG, 3.14);
  EXPECT_EQ(scenario.start.p_WA, Eigen::Vector3d(0.2, 0.0, 1.2));
  EXPECT_EQ(scenario.goal.p_WA, Eigen::Vector3d(-3.5, 0.0, 3.5));
  EXPECT_EQ(scenario.workspace.min, Eigen::Vector3d(-9, -5, 0));
  EXPECT_EQ(scenario.workspace.max, Eigen::Vector3d(5, 5, 10));
}

TEST(ParseScenario, TheDocumentedExampleReads) {
  const fs::path scenarios = fs::path(MARSUPIAL_SHARED_DATA_DIR) / "scenarios";
  if (!fs::exists(scenarios / "teatro_wall_starts.yaml")) {
    GTEST_SKIP() << "shared data absent: " << scenarios;
  }
  std::ifstream doc(fs::path(MARSUPIAL_SOURCE_DIR) / "docs/scenario.md");
  ASSERT_TRUE(doc) << "docs/scenario.md not found";
  std::string line;
  std::string example;
  bool inside = false;
  while (std::getline(doc, line)) {
    if (!inside && line == "```yaml") {
      inside = true;
    } else if (inside && line == "```") {
      break;
    } else if (inside) {
      example += line + "\n";
    }
  }
  ASSERT_FALSE(example.empty());
  const Scenario scenario = ParseScenario(example, scenarios / "example.yaml");
  EXPECT_EQ(scenario.map.path, (scenarios.parent_path() / "maps/teatro.bt").lexically_normal());
  EXPECT_EQ(scenario.start.p_WG_xy, Eigen::Vector2d(-2.2, -7.0));
  EXPECT_EQ(scenario.start.p_WA, Eigen::Vector3d(-2.2, -7.0, 2.8));
  EXPECT_EQ(scenario.goal.p_WA, Eigen::Vector3d(-6.5, 5.1, 3.4));
  EXPECT_EQ(scenario.goal.tolerance, 0.2);
  EXPECT_EQ(scenario.workspace.min, Eigen::Vector3d(-9.0, -10.0, -0.5));
  EXPECT_EQ(scenario.workspace.max, Eigen::Vector3d(4.7, 10.0, 6.2));
  EXPECT_EQ(scenario.tether.max_length, 15.0);
  EXPECT_EQ(scenario.planner.stop_rule, StopRule::kIterations);
  EXPECT_EQ(scenario.sim.winch_mode, WinchMode::kPtr);
  EXPECT_EQ(scenario.seed, 7u);
}

TEST(SaveScenario, WritesAFileThatLoadsBack) {
  const fs::path dir = TempDir("save");
  const Scenario scenario = EveryFieldChanged();
  SaveScenario(dir / "config.yaml", scenario);
  EXPECT_EQ(LoadScenario(dir / "config.yaml"), scenario);
  EXPECT_FALSE(fs::exists(dir / ("config.yaml.tmp" + std::to_string(getpid()))));
}

TEST(LoadScenario, MissingFileNamesThePath) {
  try {
    LoadScenario("/nonexistent/scenario.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "/nonexistent/scenario.yaml: cannot open the file");
  }
}

}  // namespace
}  // namespace marsupial
