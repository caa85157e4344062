// Recording: what a simulated run left in its CSV files, as plain data.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "marsupial/sim/sim_event.hpp"

namespace marsupial::eval {

/// One row of uav.csv.
struct UavSample {
  double t = 0.0;                                      ///< Simulated time [s].
  Eigen::Vector3d p_WA = Eigen::Vector3d::Zero();      ///< UAV position [m].
  Eigen::Vector3d v_WA = Eigen::Vector3d::Zero();      ///< UAV velocity [m/s].
  Eigen::Vector3d p_target = Eigen::Vector3d::Zero();  ///< Position the UAV is sent to [m].
  int waypoint = -1;  ///< Index of the waypoint being tracked; -1 before the first.
};

/// One row of ugv.csv, with the winch it carries.
struct UgvSample {
  double t = 0.0;                                      ///< Simulated time [s].
  Eigen::Vector3d p_WG = Eigen::Vector3d::Zero();      ///< UGV pose point [m].
  double yaw = 0.0;                                    ///< [rad].
  Eigen::Vector3d v_WG = Eigen::Vector3d::Zero();      ///< UGV velocity [m/s].
  Eigen::Vector3d p_target = Eigen::Vector3d::Zero();  ///< Position the UGV is sent to [m].
  int waypoint = -1;                                   ///< As in UavSample.
  double tether_length = 0.0;  ///< Deployed tether length, outlet to UAV [m].
  double length_target = 0.0;  ///< The winch's target length [m].
  double length_rate = 0.0;    ///< Payout rate [m/s].
  double drum_angle = 0.0;     ///< [rad].
};

/// The tether at one recorded time: joint 0 at the UAV, counting towards the drum.
struct TetherFrame {
  double t = 0.0;                       ///< Simulated time [s].
  std::vector<Eigen::Vector3d> p_WJ{};  ///< Joint positions [m].
  std::vector<double> tension{};        ///< Tension at each joint [N].
  std::vector<bool> on_drum{};          ///< Whether each joint is wound on the drum.
  /// The winch outlet where the hanging part leaves the UGV [m], when known.
  std::optional<Eigen::Vector3d> p_WO{};

  /// The hanging joints, from the UAV to the last joint off the drum, then the outlet when known
  /// (and apart from that joint).
  std::vector<Eigen::Vector3d> Hanging() const;
};

/// One row of events.csv.
struct Event {
  double t = 0.0;  ///< Simulated time [s].
  sim::SimEvent kind = sim::SimEvent::kStart;
  int waypoint = -1;     ///< The waypoint concerned, -1 when none.
  std::string detail{};  ///< Free text.
};

/// Everything recorded during one simulated run.
struct Recording {
  std::vector<UavSample> uav{};
  std::vector<UgvSample> ugv{};
  std::vector<TetherFrame> tether{};
  std::vector<Event> events{};
};

}  // namespace marsupial::eval
