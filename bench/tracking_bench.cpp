// Trajectory against waypoint tracking: CPU time per simulated second of one timed mission.
//
// The mission (flat ground, exact backend, default robots): the UGV drives 6 m along x while the
// UAV flies 12 m at 2.5 m height, the tether 1.1 x the outlet-to-UAV distance, a waypoint every
// 2 s over 120 s. Each iteration flies it with sim.tracking = waypoints (rtta winch) and with
// trajectory, recording at the default rates into a recorder that keeps nothing. Counters:
// waypoints_cpu_per_s and trajectory_cpu_per_s (CPU seconds per simulated second) and ratio =
// trajectory / waypoints.
#include <ctime>

#include <benchmark/benchmark.h>

#include "marsupial/sim/model.hpp"
#include "marsupial/sim/recorder.hpp"
#include "marsupial/sim/simulation.hpp"

namespace {

using Eigen::Vector3d;

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

class NullRecorder final : public marsupial::sim::Recorder {
 public:
  void Uav(const marsupial::sim::UavRow&) override {}
  void Ugv(const marsupial::sim::UgvRow&) override {}
  void Event(const marsupial::sim::EventRow&) override {}
  void Tether(double, const std::vector<marsupial::sim::TetherJointRow>&) override {}
  void Flush() override {}
};

marsupial::Mission TimedMission() {
  const Vector3d outlet_G = marsupial::RobotConfig{}.winch.p_GO;
  marsupial::Mission mission;
  for (int k = 0; k <= 60; ++k) {
    const double t = 2.0 * k;
    const Vector3d p_WG(0.05 * t, 0.0, 0.0);
    const Vector3d p_WA(0.6 + 0.1 * t, 0.0, 2.5);
    mission.waypoints.push_back({.p_WG = p_WG,
                                 .yaw_WG = 0.0,
                                 .p_WA = p_WA,
                                 .tether_length = 1.1 * (p_WA - p_WG - outlet_G).norm(),
                                 .time_s = t});
  }
  return mission;
}

// CPU seconds per simulated second.
double CpuPerSimSecond(marsupial::TrackingMode tracking) {
  marsupial::SimConfig sim;
  sim.tracking = tracking;
  const marsupial::sim::Model model =
      marsupial::sim::MakeModel(marsupial::RobotConfig{}, marsupial::TetherConfig{}, sim);
  NullRecorder recorder;
  const double start = CpuSeconds();
  const marsupial::sim::SimSummary summary =
      marsupial::sim::Simulate(model, TimedMission(), {}, &recorder);
  return (CpuSeconds() - start) / summary.sim_time_s;
}

void WaypointsAndTrajectory(benchmark::State& state) {
  double waypoints = 0.0;
  double trajectory = 0.0;
  for (auto _ : state) {
    waypoints = CpuPerSimSecond(marsupial::TrackingMode::kWaypoints);
    trajectory = CpuPerSimSecond(marsupial::TrackingMode::kTrajectory);
  }
  state.counters["waypoints_cpu_per_s"] = waypoints;
  state.counters["trajectory_cpu_per_s"] = trajectory;
  state.counters["ratio"] = trajectory / waypoints;
}

BENCHMARK(WaypointsAndTrajectory)->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
