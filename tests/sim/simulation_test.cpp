// Short runs of the whole simulator on flat ground: tracking, winch targets, events, live
// commands, stopping and determinism.
#include "marsupial/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "marsupial/eval/csv_recorder.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/time_law.hpp"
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
  eval::CsvRecorder recorder(uav, ugv, events, tether);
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
  const double longest = 0.01;
  SimConfig sim = HoldingSim(TetherBackend::kExact, 2.0 * longest);
  sim.tether_max_step_s = longest;
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, sim);
  const auto run = HoldingRun(model);
  while (run->Step() == SimStatus::kRunning) {
  }
  const SimSummary summary = run->summary();
  EXPECT_EQ(summary.status, SimStatus::kTimedOut) << summary.message;
  EXPECT_DOUBLE_EQ(summary.step_s, 2.0 * longest);
  EXPECT_LE(summary.tether_step_min_s, longest);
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

// Trajectory tracking ------------------------------------------------------------------------

// The UGV drives 1.5 m along x in 30 s while the UAV flies 3 m along x at 2.5 m, the tether
// 1.1 x the outlet-to-UAV distance, a waypoint every 2 s.
Mission TimedMission() {
  const Eigen::Vector3d outlet_G = RobotConfig{}.winch.p_GO;
  Mission mission;
  for (int k = 0; k <= 15; ++k) {
    const double t = 2.0 * k;
    const Eigen::Vector3d p_WG(0.05 * t, 0.0, 0.0);
    const Eigen::Vector3d p_WA(0.6 + 0.1 * t, 0.0, 2.5);
    mission.waypoints.push_back({.p_WG = p_WG,
                                 .yaw_WG = 0.0,
                                 .p_WA = p_WA,
                                 .tether_length = 1.1 * (p_WA - p_WG - outlet_G).norm(),
                                 .time_s = t});
  }
  return mission;
}

Model TimedModel() {
  SimConfig sim;
  sim.tracking = TrackingMode::kTrajectory;
  sim.max_sim_time_s = 200.0;
  return MakeModel(RobotConfig{}, TetherConfig{}, sim);
}

TEST(Simulation, TrajectoryTrackingFollowsTheTimeLawAtCruise) {
  const Mission mission = TimedMission();
  const TimeLaw law(mission);
  const Model model = TimedModel();
  Simulation sim(model, mission);
  EXPECT_EQ(sim.tracking(), TrackingMode::kTrajectory);
  double uav_error = 0.0;
  double length_error = 0.0;
  double law_end = 0.0;
  while (sim.Step() == SimStatus::kRunning) {
    const std::optional<double> t = sim.law_time();
    if (!t) continue;
    law_end = *t;
    // At cruise: past the law's first and before its last 5 s.
    if (*t < 5.0 || *t > 25.0) continue;
    const MissionState ref = law.At(*t);
    uav_error = std::max(uav_error, (sim.uav().p_WA - ref.p_WA).norm());
    length_error = std::max(length_error, std::abs(sim.winch().length - ref.tether_length));
  }
  const SimSummary s = sim.summary();
  EXPECT_EQ(s.status, SimStatus::kCompleted) << s.message;
  EXPECT_EQ(s.targets_reached, 16);
  EXPECT_NEAR(law_end, 30.0 + model.sim.settle_time_s, 0.01);
  EXPECT_LE(uav_error, 0.05);
  EXPECT_LE(length_error, 0.02);
  EXPECT_GT(uav_error, 0.0);
}

TEST(Simulation, AutoTrackingFollowsTheLawOnlyWhenTheMissionHasTimes) {
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, SimConfig{});
  EXPECT_EQ(Simulation(model, TimedMission()).tracking(), TrackingMode::kTrajectory);
  EXPECT_EQ(Simulation(model, ShortMission()).tracking(), TrackingMode::kWaypoints);
  try {
    const Model timed = TimedModel();
    Simulation refused(timed, ShortMission());
    ADD_FAILURE() << "an untimed mission was tracked as a trajectory";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(),
                 "sim.tracking = trajectory: needs a mission with a time at every waypoint");
  }
}

// Sends one UAV point once the law has run `after_s`.
class CommandOnTheLaw final : public CommandSource {
 public:
  explicit CommandOnTheLaw(double after_s) : after_s_(after_s) {}
  CommandPoll Poll() override {
    CommandPoll poll;
    const std::optional<double> t = sim_ ? sim_->law_time() : std::nullopt;
    if (!sent_ && t && *t >= after_s_) {
      poll.commands.push_back(ParseLiveCommand(R"({"uav": [1.5, 0.8, 2.5]})", "test", 1));
      sent_ = true;
    }
    return poll;
  }
  const Simulation* sim_ = nullptr;

 private:
  double after_s_;
  bool sent_ = false;
};

double EventValue(const std::vector<EventRow>& events, SimEvent kind) {
  for (const EventRow& e : events) {
    if (e.event == kind) return e.value;
  }
  return std::nan("");
}

TEST(Simulation, LiveCommandPausesTheLawWhichResumesWhereItPaused) {
  CommandOnTheLaw commands(10.0);
  SimulationOptions options;
  options.commands = &commands;
  const Model model = TimedModel();
  Simulation sim(model, TimedMission(), std::move(options));
  commands.sim_ = &sim;
  std::vector<EventRow> events;
  double frozen = NAN;
  bool law_moved_while_paused = false;
  while (sim.Step() == SimStatus::kRunning) {
    for (EventRow& e : sim.TakeEvents()) {
      if (e.event == SimEvent::kLawPaused) frozen = e.value;
      if (e.event == SimEvent::kLawResumed) frozen = NAN;
      events.push_back(std::move(e));
    }
    if (!std::isnan(frozen) && *sim.law_time() != frozen) law_moved_while_paused = true;
  }
  for (EventRow& e : sim.TakeEvents()) events.push_back(std::move(e));
  const double paused = EventValue(events, SimEvent::kLawPaused);
  const double resumed = EventValue(events, SimEvent::kLawResumed);
  const double reached_at = [&] {
    for (const EventRow& e : events) {
      if (e.event == SimEvent::kLiveTargetReached) return e.t;
    }
    return std::nan("");
  }();
  EXPECT_NEAR(paused, 10.0, 0.06);
  EXPECT_EQ(resumed, paused);
  EXPECT_FALSE(law_moved_while_paused);
  EXPECT_FALSE(std::isnan(reached_at));
  EXPECT_EQ(sim.status(), SimStatus::kCompleted) << sim.summary().message;
  EXPECT_EQ(sim.summary().targets_reached, 16);
}

// Bodies collide ------------------------------------------------------------------------------

// A floor at z = 0 and a wall 0.3 m thick whose face is the plane x = 2, 6 m wide, 4 m high.
maps::World WallWorld() {
  std::vector<Eigen::Vector3d> occupied;
  for (double x = -1.95; x < 5.0; x += 0.1) {
    for (double y = -3.95; y < 4.0; y += 0.1) {
      occupied.emplace_back(x, y, -0.05);
      if (x > 2.0 && x < 2.3 && std::abs(y) < 3.0) {
        for (double z = 0.05; z < 4.0; z += 0.1) occupied.emplace_back(x, y, z);
      }
    }
  }
  const Box workspace{Eigen::Vector3d(-2, -4, 0), Eigen::Vector3d(5, 4, 5)};
  return maps::MakeWorld(
      maps::OccupancyMap::FromVoxels(0.1, occupied), std::nullopt, std::nullopt, workspace);
}

struct WallRun {
  double max_x = -1e9;  ///< Largest x of the UAV's centre [m].
  Eigen::Vector3d end = Eigen::Vector3d::Zero();
  std::string events;
};

// The UAV sent from the platform at the origin to a point beyond the wall.
WallRun FlyAtTheWall(bool body_contact, const Eigen::Vector3d& target) {
  const maps::World world = WallWorld();
  SimConfig sim;
  sim.body_contact = body_contact;
  sim.waypoint_timeout_s = 40.0;
  sim.max_sim_time_s = 60.0;
  RobotConfig robot;
  robot.uav.cruise_speed = 0.5;
  const Model model = MakeModel(robot, TetherConfig{}, sim, &world);
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {1.0, 0.0, 2.0}, .tether_length = 2.0});
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = target, .tether_length = 4.0});
  Simulation run(model, mission);
  WallRun out;
  while (run.Step() == SimStatus::kRunning) out.max_x = std::max(out.max_x, run.uav().p_WA.x());
  out.end = run.uav().p_WA;
  for (const EventRow& e : run.TakeEvents()) out.events += std::string(EnumName(e.event)) + "\n";
  return out;
}

TEST(Simulation, UavSentThroughAWallStopsAtIt) {
  const double radius = RobotConfig{}.uav.radius;
  const WallRun run = FlyAtTheWall(true, {3.0, 0.0, 2.0});
  EXPECT_LE(run.max_x, 2.0 - radius + 0.01);
  EXPECT_GT(run.max_x, 2.0 - radius - 0.05);
  EXPECT_NE(run.events.find("uav_contact_begin"), std::string::npos) << run.events;
  // Without the collision geometry the same UAV flies into the wall (until its tether, which
  // does collide, holds it).
  EXPECT_GT(FlyAtTheWall(false, {3.0, 0.0, 2.0}).max_x, 2.0 - radius + 0.1);
}

TEST(Simulation, UavPushedAtAWallSlidesAlongIt) {
  const double radius = RobotConfig{}.uav.radius;
  const WallRun run = FlyAtTheWall(true, {3.0, 1.5, 2.0});
  EXPECT_LE(run.max_x, 2.0 - radius + 0.01);
  EXPECT_NEAR(run.end.x(), 2.0 - radius, 0.02);
  // Pressed at the wall (its disturbance observer pushing against it), it slides most of the
  // 1.5 m towards the point nearest its target.
  EXPECT_GT(run.end.y(), 1.2);
  EXPECT_LT(run.end.y(), 1.5 + 0.01);
}

// A floor at z = 0 and a box x in [2, 2.5], y in [-1, 1], 1 m high, given as the obstacles.
maps::World BoxWorld() {
  std::vector<Eigen::Vector3d> floor;
  std::vector<Eigen::Vector3d> box;
  for (double x = -1.95; x < 5.0; x += 0.1) {
    for (double y = -2.95; y < 3.0; y += 0.1) {
      floor.emplace_back(x, y, -0.05);
      if (x > 2.0 && x < 2.5 && std::abs(y) < 1.0) {
        for (double z = 0.05; z < 1.0; z += 0.1) box.emplace_back(x, y, z);
      }
    }
  }
  std::vector<Eigen::Vector3d> all = floor;
  all.insert(all.end(), box.begin(), box.end());
  const Box workspace{Eigen::Vector3d(-2, -3, 0), Eigen::Vector3d(5, 3, 4)};
  return maps::MakeWorld(maps::OccupancyMap::FromVoxels(0.1, all),
                         maps::OccupancyMap::FromVoxels(0.1, box),
                         maps::OccupancyMap::FromVoxels(0.1, floor),
                         workspace);
}

// The UGV sent from the origin through the box (heading along x), the UAV hovering over the
// start; the largest x its pose point reaches.
double DriveAtTheBox(bool body_contact) {
  const maps::World world = BoxWorld();
  SimConfig sim;
  sim.body_contact = body_contact;
  sim.waypoint_timeout_s = 20.0;
  RobotConfig robot;
  robot.ugv.cruise_speed = 0.3;
  const Model model = MakeModel(robot, TetherConfig{}, sim, &world);
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {0.3, 0.0, 2.5}, .tether_length = 1.5});
  mission.waypoints.push_back(
      {.p_WG = {4, 0, 0}, .yaw_WG = 0.0, .p_WA = {0.3, 0.0, 2.5}, .tether_length = 5.0});
  Simulation run(model, mission);
  double max_x = -1e9;
  while (run.Step() == SimStatus::kRunning) max_x = std::max(max_x, run.ugv().p_WG.x());
  return max_x;
}

TEST(Simulation, UgvDrivenAtABoxStopsAtIt) {
  // The body's front is half its length ahead of the pose point.
  const double front = 0.5 * RobotConfig{}.ugv.body_size.x();
  const double max_x = DriveAtTheBox(true);
  EXPECT_LE(max_x, 2.0 - front);
  EXPECT_GT(max_x, 2.0 - front - 0.03);
  // Without the collision geometry it drives into the box.
  EXPECT_GT(DriveAtTheBox(false), 2.0 - front + 0.1);
}

}  // namespace
}  // namespace marsupial::sim
