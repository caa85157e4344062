// The exact backend's chain stepping ahead of the 1 ms world against the same in lock-step,
// and against the static catenary (an independent solver).
#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "marsupial/catenary/solver.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/simulation.hpp"

namespace marsupial::sim {
namespace {

// A UAV airborne at kStart on a 10 m tether: it holds there, or flies kRun along -x.
const Eigen::Vector3d kStart(6.0, 0.0, 7.25);
const Eigen::Vector3d kRun(-2.0, 0.0, 0.0);
constexpr double kLength = 10.0;

struct Sample {
  Eigen::Vector3d p_WA;
  double tension = 0.0;
};

// The first steps of a start in lock-step kick (the chain's first solve meets the UAV's first
// thrust); compared from then on.
constexpr std::size_t kSettleSteps = 100;

struct Flight {
  std::vector<Sample> samples;  // Every world step.
  SimSummary summary;
};

Flight Fly(const Eigen::Vector3d& target, double tether_max_step_s) {
  SimConfig sim;
  sim.backend = TetherBackend::kExact;
  sim.uav_tolerance = 1e-9;
  sim.waypoint_timeout_s = 1e9;
  sim.max_sim_time_s = 4.0;
  sim.tether_max_step_s = tether_max_step_s;
  sim.winch_mode = WinchMode::kPtr;  // The length stays the mission's.
  RobotConfig robot;
  robot.uav.cruise_speed = robot.uav.max_speed;  // Accelerates at max_accel for a second.
  const Model model = MakeModel(robot, TetherConfig{}, sim);
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = target, .tether_length = kLength});
  SimulationOptions options;
  options.uav_start = kStart;
  options.deployed_length = kLength;
  const auto run = std::make_unique<Simulation>(model, mission, std::move(options));
  Flight flight;
  while (run->Step() == SimStatus::kRunning) {
    flight.samples.push_back({run->uav().p_WA, run->uav_row().tension});
  }
  flight.summary = run->summary();
  return flight;
}

TEST(ExactMultiRate, ChainRunsAheadAndTheUavFliesAsInLockStep) {
  // The UAV accelerates at its limit towards a point 2 m away and stops there: its path and the
  // tether's pull on it match those of the chain stepped with the world at 1 ms.
  const Flight ahead = Fly(kStart + kRun, SimConfig{}.tether_max_step_s);
  const Flight lock = Fly(kStart + kRun, 0.001);
  EXPECT_EQ(ahead.summary.status, SimStatus::kTimedOut) << ahead.summary.message;
  EXPECT_GE(ahead.summary.tether_step_max_s, 0.005);
  EXPECT_DOUBLE_EQ(lock.summary.tether_step_max_s, 0.001);
  ASSERT_EQ(ahead.samples.size(), lock.samples.size());
  double path = 0.0;
  double tension = 0.0;
  double pull = 0.0;
  for (std::size_t k = kSettleSteps; k < ahead.samples.size(); ++k) {
    path = std::max(path, (ahead.samples[k].p_WA - lock.samples[k].p_WA).norm());
    tension = std::max(tension, std::abs(ahead.samples[k].tension - lock.samples[k].tension));
    pull = std::max(pull, lock.samples[k].tension);
  }
  const Eigen::Vector3d end = ahead.samples.back().p_WA;
  std::printf("UAV path apart by %.2e m, tension by %.2e N (of %.2f N), moved %.3f m\n",
              path,
              tension,
              pull,
              (end - kStart).norm());
  EXPECT_GT((end - kStart).norm(), 1.5);
  EXPECT_LT(path, 1e-3);
  // The mean force over a chain step against the one over a world step.
  EXPECT_LT(tension, 0.05 * pull);
}

TEST(ExactMultiRate, HoldingUavFeelsTheStaticCatenarysPull) {
  const Flight hold = Fly(kStart, SimConfig{}.tether_max_step_s);
  catenary::CatenaryProblem problem;
  problem.p_WO = RobotConfig{}.winch.p_GO;
  problem.p_WA = kStart;
  problem.length = kLength;
  problem.weight_per_length = TetherConfig{}.WeightPerLength();
  const double expected = catenary::SolveCatenary(problem).tension_A;
  double error = 0.0;
  double drift = 0.0;
  for (std::size_t k = 1000; k < hold.samples.size(); ++k) {
    error = std::max(error, std::abs(hold.samples[k].tension - expected) / expected);
    drift = std::max(drift, (hold.samples[k].p_WA - kStart).norm());
  }
  std::printf("pull %.4f N against the catenary's %.4f N: largest error %.2e, UAV within %.2e m\n",
              hold.samples.back().tension,
              expected,
              error,
              drift);
  EXPECT_LT(error, 1e-3);
  EXPECT_LT(drift, 1e-4);
}

}  // namespace
}  // namespace marsupial::sim
