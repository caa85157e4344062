// The watchdogs that end a run as diverged: each on a run that needs it, and the same run with
// that watchdog off, which then goes on.
#include "watchdogs.hpp"

#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/maps/world.hpp"
#include "marsupial/sim/simulation.hpp"

namespace marsupial::sim {
namespace {

TEST(StallWatch, FiresOnceTheDistanceHasGrownForItsTime) {
  StallWatch watch(5.0);
  const Eigen::Vector3d target(1, 2, 3);
  double fired_at = -1.0;
  for (double t = 0.0; t < 20.0 && fired_at < 0.0; t += 0.01) {
    if (watch.Update(t, target, 0.5 + 0.1 * t)) fired_at = t;
  }
  EXPECT_NEAR(fired_at, 5.0, 1.01);
  EXPECT_NEAR(watch.start_distance(), 0.5, 0.11);
}

TEST(StallWatch, AMovedTargetOrADistanceThatStopsGrowingStartsAgain) {
  StallWatch moved(5.0);
  StallWatch steady(5.0);
  for (double t = 0.0; t < 30.0; t += 0.01) {
    // The target steps every 4 s; the other robot's distance grows for 4 s, then holds 1 s.
    const Eigen::Vector3d target(std::floor(t / 4.0), 0, 0);
    EXPECT_FALSE(moved.Update(t, target, t)) << t;
    EXPECT_FALSE(steady.Update(t, Eigen::Vector3d::Zero(), std::min(std::fmod(t, 5.0), 4.0))) << t;
  }
}

WatchdogState Hovering(double t, double z) {
  WatchdogState state;
  state.t = t;
  state.p_WA = {0, 0, z};
  state.uav_target = state.p_WA;
  return state;
}

TEST(Watchdogs, BelowTheGroundOnlyWhenItLastsItsHold) {
  SimConfig sim;
  Watchdogs dogs(sim, Box{{-5, -5, 0}, {5, 5, 5}}, [](const Eigen::Vector3d& p) { return -p.z(); });
  // 0.4 s at 10 cm below, then back above: nothing.
  for (double t = 0.0; t < 0.4; t += 0.01) EXPECT_EQ(dogs.Check(Hovering(t, -0.1)), "");
  EXPECT_EQ(dogs.Check(Hovering(0.4, 0.5)), "");
  // 3 cm below is within the depth: nothing, however long.
  for (double t = 0.41; t < 2.0; t += 0.01) EXPECT_EQ(dogs.Check(Hovering(t, -0.03)), "");
  std::string why;
  double t = 2.0;
  for (; why.empty() && t < 4.0; t += 0.01) why = dogs.Check(Hovering(t, -0.1));
  EXPECT_NEAR(t, 2.5, 0.02);
  EXPECT_NE(why.find("the UAV is 0.1 m below the ground"), std::string::npos) << why;
}

TEST(Watchdogs, TetherJointsAreWatchedToo) {
  SimConfig sim;
  Watchdogs dogs(sim, Box{{-5, -5, 0}, {5, 5, 5}}, [](const Eigen::Vector3d& p) { return -p.z(); });
  const std::vector<Eigen::Vector3d> joints = {{0, 0, 1}, {0, 0, 0.5}, {0, 0, -0.2}};
  std::string why;
  for (double t = 0.0; why.empty() && t < 1.0; t += 0.01) {
    WatchdogState state = Hovering(t, 1.0);
    state.p_W_joints = &joints;
    why = dogs.Check(state);
  }
  EXPECT_NE(why.find("tether joint 2 is 0.2 m below"), std::string::npos) << why;
}

// A floor at z = 0 over x, y in [-3, 3], and where `ceiling` a slab 0.1 m thick at z = 1.6
// over the UGV's platform.
maps::World FloorWorld(bool ceiling) {
  std::vector<Eigen::Vector3d> floor;
  std::vector<Eigen::Vector3d> slab;
  for (double x = -2.95; x < 3.0; x += 0.1) {
    for (double y = -2.95; y < 3.0; y += 0.1) {
      floor.emplace_back(x, y, -0.05);
      if (ceiling && std::abs(x) < 1.0 && std::abs(y) < 1.0) slab.emplace_back(x, y, 1.65);
    }
  }
  std::vector<Eigen::Vector3d> all = floor;
  all.insert(all.end(), slab.begin(), slab.end());
  const Box workspace{Eigen::Vector3d(-3, -3, 0), Eigen::Vector3d(3, 3, 3)};
  return maps::MakeWorld(maps::OccupancyMap::FromVoxels(0.1, all),
                         maps::OccupancyMap::FromVoxels(0.1, slab),
                         maps::OccupancyMap::FromVoxels(0.1, floor),
                         workspace);
}

Mission Hover(const Eigen::Vector3d& p_WA) {
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {0.3, 0.0, 2.2}, .tether_length = 1.5});
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = p_WA, .tether_length = 3.0});
  return mission;
}

SimSummary Fly(const Model& model, const Mission& mission, SimulationOptions options = {}) {
  Simulation run(model, mission, std::move(options));
  while (run.Step() == SimStatus::kRunning) {
  }
  return run.summary();
}

bool Says(const SimSummary& s, const std::string& text) {
  return s.message.find(text) != std::string::npos;
}

TEST(Watchdogs, TakeoffUnderACeilingDivergesAfterItsTimeout) {
  const maps::World world = FloorWorld(true);
  SimConfig sim;
  sim.takeoff_timeout_s = 3.0;
  sim.max_sim_time_s = 6.0;
  const SimSummary on =
      Fly(MakeModel(RobotConfig{}, TetherConfig{}, sim, &world), Hover({0.3, 0, 2.2}));
  EXPECT_EQ(on.status, SimStatus::kDiverged) << on.message;
  EXPECT_TRUE(Says(on, "the UAV is not airborne 3 s after take-off began")) << on.message;
  EXPECT_NEAR(on.sim_time_s, 3.0, 0.05);
  sim.watchdogs.takeoff = false;
  const SimSummary off =
      Fly(MakeModel(RobotConfig{}, TetherConfig{}, sim, &world), Hover({0.3, 0, 2.2}));
  EXPECT_EQ(off.status, SimStatus::kTimedOut) << off.message;
}

// A plan from a start on the platform leaves it sideways, under a ceiling too low for the 0.5 m
// climb of a take-off off the mission: it is flown as planned.
TEST(Watchdogs, AMissionStartingOnThePlatformLeavesItAsPlannedUnderACeiling) {
  const maps::World world = FloorWorld(true);
  SimConfig sim;
  sim.takeoff_timeout_s = 3.0;
  sim.max_sim_time_s = 30.0;
  const Eigen::Vector3d p_W_platform = RobotConfig{}.winch.p_GP;
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = p_W_platform, .tether_length = 0.5});
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {2.2, 0.0, 1.2}, .tether_length = 2.5});
  const SimSummary s = Fly(MakeModel(RobotConfig{}, TetherConfig{}, sim, &world), mission);
  EXPECT_EQ(s.status, SimStatus::kCompleted) << s.message;
  EXPECT_EQ(s.targets_reached, 2);
}

TEST(Watchdogs, MissionUnderTheFloorDiverges) {
  // A mission whose UGV waypoints lie 1 m under the map's floor (another frame's heights): the
  // UGV finds no ground under them and drives at that depth.
  const maps::World world = FloorWorld(false);
  SimConfig sim;
  sim.max_sim_time_s = 30.0;
  Mission mission = Hover({0.3, 0.0, 1.5});
  for (Waypoint& w : mission.waypoints) w.p_WG.z() = -1.0;
  const SimSummary on = Fly(MakeModel(RobotConfig{}, TetherConfig{}, sim, &world), mission);
  EXPECT_EQ(on.status, SimStatus::kDiverged) << on.message;
  EXPECT_TRUE(Says(on, "the UGV is 0.8 m below the ground after 0.5 s deeper than 0.05 m"))
      << on.message;
  EXPECT_NEAR(on.sim_time_s, 0.5, 0.02);
  sim.watchdogs.below_ground = false;
  const SimSummary off = Fly(MakeModel(RobotConfig{}, TetherConfig{}, sim, &world), mission);
  EXPECT_NE(off.status, SimStatus::kDiverged) << off.message;
}

TEST(Watchdogs, UavLeavingTheGrownWorkspaceDiverges) {
  const maps::World world = FloorWorld(false);
  SimConfig sim;
  sim.watchdogs.workspace_margin_m = 0.5;
  const Mission mission = Hover({0.3, 0.0, 3.8});
  const SimSummary on = Fly(MakeModel(RobotConfig{}, TetherConfig{}, sim, &world), mission);
  EXPECT_EQ(on.status, SimStatus::kDiverged) << on.message;
  EXPECT_TRUE(Says(on, "is outside the workspace grown by 0.5 m")) << on.message;
  sim.watchdogs.workspace = false;
  const SimSummary off = Fly(MakeModel(RobotConfig{}, TetherConfig{}, sim, &world), mission);
  EXPECT_EQ(off.status, SimStatus::kCompleted) << off.message;
}

// A UGV controller with its sign wrong: it drives away from its target at 0.2 m/s.
class Backwards final : public UgvController {
 public:
  UgvMotion Update(const UgvState& state, const UgvCommand& command, double) override {
    Eigen::Vector2d away = state.p_WG.head<2>() - command.p_WG;
    if (away.norm() < 1e-3) away = Eigen::Vector2d::UnitX();
    return {.v_WG = 0.2 * away.normalized(), .yaw_rate = 0.0};
  }
};

TEST(Watchdogs, RobotDrivingAwayFromItsTargetDiverges) {
  SimConfig sim;
  sim.watchdogs.stall_time_s = 5.0;
  sim.max_sim_time_s = 12.0;
  const Model model = MakeModel(RobotConfig{}, TetherConfig{}, sim);
  SimulationOptions options;
  options.ugv_controller = std::make_unique<Backwards>();
  const SimSummary on = Fly(model, Hover({0.3, 0, 2.2}), std::move(options));
  EXPECT_EQ(on.status, SimStatus::kDiverged) << on.message;
  EXPECT_TRUE(Says(on, "the UGV's distance to its target grew for 5 s")) << on.message;
  EXPECT_LT(on.sim_time_s, 7.0);
  sim.watchdogs.stall = false;
  SimulationOptions again;
  again.ugv_controller = std::make_unique<Backwards>();
  const SimSummary off =
      Fly(MakeModel(RobotConfig{}, TetherConfig{}, sim), Hover({0.3, 0, 2.2}), std::move(again));
  EXPECT_EQ(off.status, SimStatus::kTimedOut) << off.message;
}

}  // namespace
}  // namespace marsupial::sim
