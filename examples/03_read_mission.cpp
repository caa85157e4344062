// Example 3: read a mission file, summarise it, and write it back in the same format.
//
//   03_read_mission [MISSION.yaml [OUT.yaml]]
//
// Without arguments it reads the paper's Scenario 1 (test1.yaml) from the shared data, or a
// two-waypoint mission built in code when that folder is absent.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/robot_config.hpp"

namespace {

constexpr const char* kInlineMission = R"(marsupial_ugv:
  poses0: {pose: {position: {x: 1, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0.7071, w: 0.7071}}}
  poses1: {pose: {position: {x: 1, y: 0, z: 0}, orientation: {x: 0, y: 0, z: 0.7071, w: 0.7071}}}
  size: 2
marsupial_uav:
  poses0: {pose: {position: {x: 0, y: 0, z: 3}}}
  poses1: {pose: {position: {x: 0, y: 2, z: 5}}}
  size: 2
tether:
  length0: {length: 3.5}
  length1: {length: 5.5}
  size: 2
)";

}  // namespace

int main(int argc, char** argv) {
  try {
    marsupial::Mission mission;
    std::string source;
    const std::filesystem::path shared_test1 =
        std::filesystem::path(MARSUPIAL_SHARED_DATA_DIR) / "missions" / "test1.yaml";
    if (argc > 1) {
      source = argv[1];
      mission = marsupial::LoadMission(source);
    } else if (std::filesystem::exists(shared_test1)) {
      source = shared_test1.string();
      mission = marsupial::LoadMission(shared_test1);
    } else {
      source = "(built-in example)";
      mission = marsupial::ParseMission(kInlineMission, source);
    }

    // Compare each planned length with the straight distance from the winch outlet to the UAV.
    const marsupial::WinchConfig winch;
    double shortest = mission.waypoints.front().tether_length;
    double longest = shortest;
    double min_ratio = 1e300;
    int shorter_than_straight = 0;
    for (const marsupial::Waypoint& waypoint : mission.waypoints) {
      shortest = std::min(shortest, waypoint.tether_length);
      longest = std::max(longest, waypoint.tether_length);
      const Eigen::Vector3d p_WO =
          marsupial::UgvPointInWorld(waypoint.p_WG, waypoint.yaw_WG, winch.p_GO);
      const double straight = (waypoint.p_WA - p_WO).norm();
      min_ratio = std::min(min_ratio, waypoint.tether_length / straight);
      if (waypoint.tether_length < straight) ++shorter_than_straight;
    }
    std::cout << source << ": " << mission.waypoints.size() << " waypoints, tether " << shortest
              << " to " << longest << " m, "
              << (mission.HasTimes() ? "with times" : "without times") << "\n"
              << "outlet at (" << winch.p_GO.transpose() << ") m in the UGV frame: smallest "
              << "length / straight distance " << min_ratio << ", " << shorter_than_straight
              << " waypoints shorter than straight\n";

    if (argc > 2) {
      marsupial::SaveMission(argv[2], mission);
      std::cout << "wrote " << argv[2] << "\n";
    }
    return 0;
  } catch (const marsupial::InputError& error) {
    std::cerr << "03_read_mission: error: " << error.what() << "\n";
    return 2;
  }
}
