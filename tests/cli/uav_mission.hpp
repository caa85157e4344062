// WriteUavMission: a mission file on flat ground with the UGV still at the origin.
#pragma once

#include <filesystem>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "marsupial/mission/mission_io.hpp"

namespace marsupial::testing {

// One waypoint per UAV position and tether length [m].
inline std::filesystem::path WriteUavMission(
    const std::filesystem::path& path,
    const std::vector<std::pair<Eigen::Vector3d, double>>& uav_and_length) {
  Mission mission;
  for (const auto& [p_WA, length] : uav_and_length) {
    Waypoint w;
    w.p_WA = p_WA;
    w.tether_length = length;
    mission.waypoints.push_back(w);
  }
  SaveMission(path, mission);
  return path;
}

}  // namespace marsupial::testing
