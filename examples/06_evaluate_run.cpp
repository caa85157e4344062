// Example 06: evaluate a recorded run against its mission with the reference paper's metrics.
//
// A two-waypoint mission and a recording made up in code (a UAV that climbs and flies sideways
// with a wobble, a UGV that drives, a tether that hangs on its catenary and then sags 5 cm too
// low) are evaluated the way `marsupial evaluate` does with the files of a run folder.
#include <algorithm>
#include <cmath>
#include <iostream>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/eval/evaluate.hpp"
#include "marsupial/eval/metrics.hpp"

int main() {
  using marsupial::eval::Recording;
  marsupial::eval::EvaluationSetup setup;
  setup.waypoints = {{.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {0, 0, 3}, .tether_length = 2.2},
                     {.p_WG = {2, 0, 0}, .yaw_WG = 0.0, .p_WA = {2, 3, 3}, .tether_length = 3.8}};
  setup.ground_z = 0.0;

  Recording recording;
  for (int i = 0; i <= 400; ++i) {
    const double t = 0.1 * i;
    const double s = std::clamp((t - 20.0) / 20.0, 0.0, 1.0);
    marsupial::eval::UavSample uav;
    marsupial::eval::UgvSample ugv;
    uav.t = ugv.t = t;
    uav.p_WA = t < 20.0 ? Eigen::Vector3d(0, 0, 1.2 + 1.8 * t / 20.0)
                        : Eigen::Vector3d(2 * s + 0.05 * std::sin(6 * M_PI * s), 3 * s, 3);
    ugv.p_WG = {2 * s, 0, 0};
    const Eigen::Vector3d p_WO = ugv.p_WG + Eigen::Vector3d(0, 0, 1.25);
    ugv.tether_length = 1.05 * (uav.p_WA - p_WO).norm() + 0.1;
    ugv.length_target = ugv.tether_length;
    recording.uav.push_back(uav);
    recording.ugv.push_back(ugv);
    if (i % 4 == 0) {
      marsupial::eval::TetherFrame frame;
      frame.t = t;
      frame.p_WJ = marsupial::catenary::SamplePoints(
          marsupial::catenary::SolveCatenary(
              {.p_WO = p_WO, .p_WA = uav.p_WA, .length = ugv.tether_length}),
          30);
      std::reverse(frame.p_WJ.begin(), frame.p_WJ.end());
      if (t > 30.0) {
        for (std::size_t j = 1; j + 1 < frame.p_WJ.size(); ++j) frame.p_WJ[j].z() -= 0.05;
      }
      frame.on_drum.assign(frame.p_WJ.size(), false);
      frame.tension.assign(frame.p_WJ.size(), 2.0);
      frame.p_WO = p_WO;
      recording.tether.push_back(frame);
    }
  }
  recording.events = {
      {.t = 20.0, .kind = marsupial::sim::SimEvent::kWaypointReached, .waypoint = 0, .detail = ""},
      {.t = 40.0, .kind = marsupial::sim::SimEvent::kWaypointReached, .waypoint = 1, .detail = ""}};

  const marsupial::eval::Metrics metrics =
      marsupial::eval::ComputeMetrics(recording, setup, /*world=*/nullptr, /*sim_time=*/NAN);
  marsupial::eval::RunOutcome outcome;
  outcome.folder = "(in memory)";
  std::cout << marsupial::eval::FormatMetricsTable(metrics, outcome);
  return metrics.paper.targets_reached == 2 ? 0 : 1;
}
