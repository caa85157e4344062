// Real-time factor of the whole simulator on scene "hanging": N tether elements of 0.15 m, no
// ground, the UAV holding at 45 degrees elevation from the outlet with the tether 20 % longer
// than the straight distance, recording at the default rates. One benchmark per backend and N.
#include <cmath>
#include <ctime>
#include <sstream>

#include <benchmark/benchmark.h>

#include "marsupial/mission/input_error.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/recorder.hpp"
#include "marsupial/sim/simulation.hpp"

namespace {

using marsupial::TetherBackend;

void Hanging(benchmark::State& state, TetherBackend backend) {
  const int n = static_cast<int>(state.range(0));
  const double element = 0.15;
  const double length = n * element;
  const double distance = length / 1.2;

  marsupial::RobotConfig robot;
  marsupial::TetherConfig tether;
  tether.initial_free_elements = n;
  tether.initial_free_element_length = element;
  tether.element_length = element;
  tether.coiled_elements = 0;
  tether.max_length = length;
  robot.winch.capacity = length;
  marsupial::SimConfig sim;
  sim.backend = backend;
  sim.winch_mode = marsupial::WinchMode::kPtr;
  sim.uav_tolerance = 1e-9;  // Never "reached": the UAV holds its point for the whole run.
  sim.waypoint_timeout_s = 1e9;
  sim.max_sim_time_s = n <= 100 ? 5.0 : 2.0;
  marsupial::sim::Model model = marsupial::sim::MakeModel(robot, tether, sim);
  model.ground_plane = false;

  const Eigen::Vector3d outlet = robot.winch.p_GO;
  const Eigen::Vector3d p_WA =
      outlet + distance * Eigen::Vector3d(std::sqrt(0.5), 0.0, std::sqrt(0.5));
  marsupial::Mission mission;
  mission.waypoints.push_back(
      {.p_WG = Eigen::Vector3d::Zero(), .yaw_WG = 0.0, .p_WA = p_WA, .tether_length = length});

  double sim_time = 0.0;
  double wall_time = 0.0;
  double cpu_time = 0.0;
  for (auto _ : state) {
    std::ostringstream uav, ugv, events, rows;
    marsupial::sim::CsvRecorder recorder(uav, ugv, events, rows);
    marsupial::sim::SimulationOptions options;
    options.uav_start = p_WA;
    options.deployed_length = length;
    const std::clock_t cpu_start = std::clock();
    try {
      const auto summary = marsupial::sim::Simulate(model, mission, std::move(options), &recorder);
      if (summary.status == marsupial::sim::SimStatus::kDiverged) {
        state.SkipWithError(summary.message.c_str());
        return;
      }
      sim_time += summary.sim_time_s;
      wall_time += summary.wall_time_s;
      cpu_time += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
      state.SetIterationTime(summary.wall_time_s);
    } catch (const marsupial::InputError& e) {
      state.SkipWithError(e.what());
      return;
    }
  }
  state.counters["real_time_factor"] = sim_time / wall_time;
  // On a shared machine the process's CPU time is the steadier measure.
  state.counters["cpu_real_time_factor"] = sim_time / cpu_time;
  state.counters["cpu_step_ms"] = 1e3 * cpu_time / (sim_time / sim.step_s);
}

void HangingOde(benchmark::State& state) { Hanging(state, TetherBackend::kOde); }
void HangingExact(benchmark::State& state) { Hanging(state, TetherBackend::kExact); }

BENCHMARK(HangingOde)
    ->Arg(100)
    ->Arg(300)
    ->Arg(700)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);
BENCHMARK(HangingExact)
    ->Arg(100)
    ->Arg(300)
    ->Arg(700)
    ->Iterations(1)
    ->UseManualTime()
    ->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
