// Example 04: fly a two-waypoint mission in the physics simulator on flat ground and print what
// happened: the events, the final state and the summary.
#include <cstdio>
#include <sstream>
#include <string>

#include "marsupial/eval/csv_recorder.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/recorder.hpp"
#include "marsupial/sim/simulation.hpp"

int main() {
  namespace sim = marsupial::sim;
  // The UGV stays near the origin; the UAV takes off from the platform, climbs to 2.5 m, then
  // moves 0.6 m sideways while the UGV drives 0.3 m. The winch keeps 1.05 x the distance out.
  marsupial::Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0.0, 0.0, 0.0}, .yaw_WG = 0.0, .p_WA = {0.3, 0.0, 2.5}, .tether_length = 1.5});
  mission.waypoints.push_back(
      {.p_WG = {0.3, 0.0, 0.0}, .yaw_WG = 0.0, .p_WA = {0.9, 0.0, 2.5}, .tether_length = 1.8});

  marsupial::SimConfig config;  // ode backend, 1 ms steps, QuickStep 50 iterations, rtta winch
  const sim::Model model =
      sim::MakeModel(marsupial::RobotConfig{}, marsupial::TetherConfig{}, config);

  std::ostringstream uav, ugv, events, tether;
  marsupial::eval::CsvRecorder recorder(uav, ugv, events, tether);
  const sim::SimSummary summary = sim::Simulate(model, mission, {}, &recorder);

  std::printf("events.csv:\n%s\n", events.str().c_str());
  std::printf("status %s, %d of %d targets, %.2f s simulated, %lld steps, real-time factor %.2f\n",
              std::string(sim::SimStatusName(summary.status)).c_str(),
              summary.targets_reached,
              summary.targets_total,
              summary.sim_time_s,
              summary.steps,
              summary.real_time_factor);
  return summary.status == sim::SimStatus::kCompleted ? 0 : 1;
}
