// Short runs of the whole simulator on flat ground: tracking, winch targets, events, live
// commands, stopping and determinism.
#include "marsupial/sim/simulation.hpp"

#include <algorithm>
#include <memory>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"
#include "marsupial/sim/exact_chain.hpp"
#include "marsupial/sim/live_command.hpp"
#include "marsupial/sim/recorder.hpp"

namespace marsupial::sim {
namespace {

// UGV still at the origin, the UAV climbs 1 m over the platform and moves 0.5 m sideways.
Mission ShortMission(double second_length = 2.0) {
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {0.3, 0.0, 2.2}, .tether_length = 1.5});
  mission.waypoints.push_back({.p_WG = {0.2, 0, 0},
                               .yaw_WG = 0.0,
                               .p_WA = {0.8, 0.0, 2.2},
                               .tether_length = second_length});
  return mission;
}

Model ShortModel(WinchMode mode) {
  SimConfig sim;
  sim.winch_mode = mode;
  sim.waypoint_timeout_s = 60.0;
  return MakeModel(RobotConfig{}, TetherConfig{}, sim);
}

struct Texts {
  SimSummary summary;
  std::string uav, ugv, events, tether;
};

Texts RunRecorded(const Model& model, const Mission& mission, SimulationOptions options = {}) {
  std::ostringstream uav, ugv, events, tether;
  CsvRecorder recorder(uav, ugv, events, tether);
  Texts t;
  t.summary = Simulate(model, mission, std::move(options), &recorder);
  t.uav = uav.str();
  t.ugv = ugv.str();
  t.events = events.str();
  t.tether = tether.str();
  return t;
}

int Lines(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(Simulation, TakesOffAndReachesBothWaypoints) {
  const Model model = ShortModel(WinchMode::kRtta);
  Simulation sim(model, ShortMission());
  while (sim.Step() == SimStatus::kRunning) {
  }
  const SimSummary s = sim.summary();
  EXPECT_EQ(s.status, SimStatus::kCompleted) << s.message;
  EXPECT_EQ(s.targets_reached, 2);
  EXPECT_LE((sim.uav().p_WA - Eigen::Vector3d(0.8, 0.0, 2.2)).norm(), model.sim.uav_tolerance);
  EXPECT_LE((sim.ugv().p_WG.head<2>() - Eigen::Vector2d(0.2, 0.0)).norm(), model.sim.ugv_tolerance);
  // rtta: the deployed length follows k x the outlet-to-UAV distance.
  const Eigen::Vector3d outlet = sim.ugv().p_WG + model.robot.winch.p_GO;
  const double wanted = model.sim.rtta_k * (sim.uav().p_WA - outlet).norm();
  EXPECT_NEAR(sim.winch().length, wanted, model.sim.tether_tolerance);
  EXPECT_NEAR(
      sim.winch().drum_angle, (sim.winch().length - 0.5) / model.robot.winch.drum_radius, 1e-9);
}

TEST(Simulation, RecordsAtTheConfiguredRatesWithEveryJoint) {
  const Model model = ShortModel(WinchMode::kPtr);
  const Texts t = RunRecorded(model, ShortMission());
  ASSERT_EQ(t.summary.status, SimStatus::kCompleted) << t.summary.message;
  const double seconds = t.summary.sim_time_s;
  // One row per 50 ms plus the header and the closing row.
  EXPECT_NEAR(Lines(t.uav), seconds * 20.0 + 2, 2);
  EXPECT_EQ(Lines(t.uav), Lines(t.ugv));
  const int joints = static_cast<int>(model.layout.joint_arc.size());
  EXPECT_NEAR(Lines(t.tether) - 1, (seconds * 5.0 + 2) * joints, 2 * joints);
  EXPECT_NE(t.events.find("waypoint_reached,1"), std::string::npos);
  EXPECT_NE(t.events.find("completed"), std::string::npos);
}

TEST(Simulation, SameInputsGiveByteIdenticalRecordings) {
  const Model model = ShortModel(WinchMode::kRtta);
  const Texts a = RunRecorded(model, ShortMission());
  const Texts b = RunRecorded(model, ShortMission());
  EXPECT_GT(a.uav.size(), 10000u);
  EXPECT_TRUE(a.uav == b.uav);
  EXPECT_TRUE(a.ugv == b.ugv);
  EXPECT_TRUE(a.tether == b.tether);
  EXPECT_TRUE(a.events == b.events) << a.events << b.events;
}

TEST(Simulation, PlannedLengthShorterThanTheDistanceIsRaisedWithAnEvent) {
  const Model model = ShortModel(WinchMode::kPtr);
  const Texts t = RunRecorded(model, ShortMission(0.6));
  ASSERT_EQ(t.summary.status, SimStatus::kCompleted) << t.summary.message;
  EXPECT_NE(t.events.find("length_raised,1"), std::string::npos) << t.events;
}

int Occurrences(const std::string& text, const std::string& word) {
  int n = 0;
  for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1)) {
    ++n;
  }
  return n;
}

TEST(Simulation, ARaisedLengthOverTwoWaypointsIsOneEpisodeAndOneEvent) {
  // Both planned lengths are shorter than the straight distances (about 1 m and 1.1 m).
  const Model model = ShortModel(WinchMode::kPtr);
  Mission mission = ShortMission(0.6);
  mission.waypoints[0].tether_length = 0.6;
  const Texts t = RunRecorded(model, mission);
  ASSERT_EQ(t.summary.status, SimStatus::kCompleted) << t.summary.message;
  EXPECT_EQ(Occurrences(t.events, "length_raised"), 1) << t.events;
  // The shortest length while the UAV rests on the platform is no clamp.
  EXPECT_EQ(Occurrences(t.events, "length_clamped"), 0) << t.events;
}

TEST(Simulation, WaypointOutOfReachTimesOutAsMissedAndTheRunGoesOn) {
  SimConfig sim;
  sim.waypoint_timeout_s = 5.0;
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, sim);
  Mission mission = ShortMission();
  mission.waypoints[0].p_WA = {0.3, 0.0, 40.0};  // 40 m up, not reachable in 5 s.
  const Texts t = RunRecorded(model, mission);
  EXPECT_EQ(t.summary.status, SimStatus::kCompleted);
  EXPECT_EQ(t.summary.targets_missed, 1);
  EXPECT_NE(t.events.find("waypoint_missed,0"), std::string::npos);
}

TEST(Simulation, StopRequestEndsTheRunAsInterrupted) {
  const Model model = ShortModel(WinchMode::kRtta);
  SimulationOptions options;
  int polls = 0;
  options.should_stop = [&polls] { return ++polls > 20; };
  const Texts t = RunRecorded(model, ShortMission(), std::move(options));
  EXPECT_EQ(t.summary.status, SimStatus::kInterrupted);
  EXPECT_NEAR(t.summary.sim_time_s, 2.0, 0.2);
  EXPECT_NE(t.events.find("interrupted"), std::string::npos);
}

class OneCommand final : public CommandSource {
 public:
  CommandPoll Poll() override {
    CommandPoll poll;
    if (!sent_) poll.commands.push_back(ParseLiveCommand(R"({"uav": [0.3, 0.6, 2.0]})", "test", 1));
    sent_ = true;
    return poll;
  }

 private:
  bool sent_ = false;
};

// GCC 12 with sanitizers reports moving the empty optional uav_start as maybe-uninitialized.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
TEST(Simulation, LiveCommandSendsTheUavToItsPointBeforeTheMissionGoesOn) {
  const Model model = ShortModel(WinchMode::kRtta);
  OneCommand commands;
  SimulationOptions options;
  options.commands = &commands;
  const Texts t = RunRecorded(model, ShortMission(), std::move(options));
  EXPECT_EQ(t.summary.status, SimStatus::kCompleted);
  EXPECT_NE(t.events.find("command_received"), std::string::npos);
  EXPECT_NE(t.events.find("live_target_reached"), std::string::npos) << t.events;
}
#pragma GCC diagnostic pop

// A UAV airborne at kHoldPoint on a 10 m tether, holding that point for 3 s (never "reached").
const Eigen::Vector3d kHoldPoint(6.0, 0.0, 7.25);

SimConfig HoldingSim(TetherBackend backend, double step_s) {
  SimConfig sim;
  sim.backend = backend;
  sim.step_s = step_s;
  sim.uav_tolerance = 1e-9;
  sim.waypoint_timeout_s = 1e9;
  sim.max_sim_time_s = 3.0;
  return sim;
}

std::unique_ptr<Simulation> HoldingRun(const Model& model) {
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = kHoldPoint, .tether_length = 10.0});
  SimulationOptions options;
  options.uav_start = kHoldPoint;
  options.deployed_length = 10.0;
  return std::make_unique<Simulation>(model, mission, std::move(options));
}

// An airborne start: the tether hangs at rest in its catenary and the UAV starts holding its
// pull (tilted, its controller knowing the pull), so the UAV stays where it starts; a start shape
// of the wrong size is refused.
class AirborneStart : public ::testing::TestWithParam<TetherBackend> {};

TEST_P(AirborneStart, UavHoldsItsPointFromTheFirstStep) {
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, HoldingSim(GetParam(), 0.001));
  const auto run = HoldingRun(model);
  double drift = 0.0;
  while (run->Step() == SimStatus::kRunning) {
    drift = std::max(drift, (run->uav().p_WA - kHoldPoint).norm());
  }
  EXPECT_EQ(run->status(), SimStatus::kTimedOut) << run->summary().message;
  // Measured 0.9 mm (6.8 mm for a level UAV whose controller learns the pull).
  EXPECT_LT(drift, 0.002);
}

TEST_P(AirborneStart, StartShapeOfTheWrongSizeIsRefused) {
  SimConfig sim;
  sim.backend = GetParam();
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, sim);
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {3, 0, 4}, .tether_length = 5.0});
  SimulationOptions options;
  options.uav_start = Eigen::Vector3d(3, 0, 4);
  options.deployed_length = 5.0;
  options.initial_joints = std::vector<Eigen::Vector3d>{{3, 0, 4}, {0, 0, 1.25}};
  EXPECT_THROW(Simulation(model, mission, std::move(options)), InputError);
}

TEST(Simulation, ExactBackendSubStepsAStepLongerThanItsLimit) {
  // Twice the chain's longest step: the world (UAV and chain together) moves in sub-steps within
  // the chain's limit; the summary's shortest tether step is the world's sub-step.
  const Model model =
      MakeModel(RobotConfig{}, TetherConfig{}, HoldingSim(TetherBackend::kExact, 0.02));
  const auto run = HoldingRun(model);
  while (run->Step() == SimStatus::kRunning) {
  }
  const SimSummary summary = run->summary();
  EXPECT_EQ(summary.status, SimStatus::kTimedOut) << summary.message;
  EXPECT_DOUBLE_EQ(summary.step_s, 0.02);
  EXPECT_LE(summary.tether_step_min_s, ExactChainParams{}.max_step_s);
  EXPECT_LT((run->uav().p_WA - kHoldPoint).norm(), 0.01);
}

INSTANTIATE_TEST_SUITE_P(Backends,
                         AirborneStart,
                         ::testing::Values(TetherBackend::kOde, TetherBackend::kExact),
                         [](const auto& info) { return std::string(EnumName(info.param)); });

TEST(ParseLiveCommand, ReadsAnySubsetAndRejectsBadValues) {
  const LiveCommand c = ParseLiveCommand(R"({"ugv":[1,2],"tether":3.5})", "stdin", 4);
  EXPECT_FALSE(c.p_WA);
  ASSERT_TRUE(c.p_WG);
  EXPECT_EQ(*c.p_WG, Eigen::Vector2d(1, 2));
  EXPECT_EQ(*c.tether_length, 3.5);
  EXPECT_THROW(ParseLiveCommand(R"({"uav":[1,2]})", "stdin", 1), InputError);
  EXPECT_THROW(ParseLiveCommand(R"({"tether":-1})", "stdin", 1), InputError);
  EXPECT_THROW(ParseLiveCommand(R"({"speed":1})", "stdin", 1), InputError);
  EXPECT_THROW(ParseLiveCommand("not json", "stdin", 1), InputError);
  try {
    ParseLiveCommand(R"({"tether":0})", "stdin", 7);
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "stdin:7: tether = 0: must be a number > 0");
  }
}

TEST(TetherLayout, VShapeJointsAreOneElementApart) {
  const TetherLayout layout = MakeTetherLayout(TetherConfig{});
  ASSERT_EQ(layout.element_lengths.size(), 133u);
  EXPECT_NEAR(layout.total_length(), 18.95, 1e-12);
  const Eigen::Vector3d a(2.0, 1.0, 3.0);
  const Eigen::Vector3d o(0.0, 0.0, 1.25);
  const double length = 1.3 * (a - o).norm();
  const auto joints = VShapeJoints(layout, a, o, length);
  const int last = layout.LastJointWithin(length - 1e-12);
  ASSERT_EQ(static_cast<int>(joints.size()), last + 2);
  for (int k = 0; k < last; ++k) {
    EXPECT_NEAR((joints[k + 1] - joints[k]).norm(), layout.element_lengths[k], 1e-9) << k;
  }
  EXPECT_NEAR((joints.back() - joints[last]).norm(), length - layout.joint_arc[last], 1e-9);
  EXPECT_EQ(joints.front(), a);
}

}  // namespace
}  // namespace marsupial::sim
