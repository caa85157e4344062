// Tests of Mission validation.
#include "marsupial/mission/mission.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

Mission TwoWaypoints() {
  Mission mission;
  mission.waypoints.push_back(
      {.p_WG = {0, 0, 0}, .yaw_WG = 0, .p_WA = {0, 0, 3}, .tether_length = 3});
  mission.waypoints.push_back(
      {.p_WG = {1, 0, 0}, .yaw_WG = 1, .p_WA = {1, 0, 4}, .tether_length = 4});
  return mission;
}

std::string ErrorOf(const Mission& mission) {
  try {
    mission.Validate();
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

TEST(Mission, DefaultWaypointPassesValidate) {
  EXPECT_NO_THROW(Mission{.waypoints = {Waypoint{}}}.Validate());
  EXPECT_NO_THROW(TwoWaypoints().Validate());
}

TEST(Mission, EmptyMissionIsRejected) {
  EXPECT_EQ(ErrorOf(Mission{}), "marsupial_ugv: must hold at least one waypoint");
}

TEST(Mission, ErrorsUseTheFileFieldNames) {
  Mission mission = TwoWaypoints();
  mission.waypoints[1].tether_length = -1;
  EXPECT_EQ(ErrorOf(mission), "tether.length1.length = -1: must be > 0");
  mission = TwoWaypoints();
  mission.waypoints[1].p_WA.y() = std::nan("");
  EXPECT_EQ(ErrorOf(mission), "marsupial_uav.poses1.pose.position.y = nan: must be finite");
}

TEST(Mission, TimesMustBeCompleteAndInOrder) {
  Mission mission = TwoWaypoints();
  EXPECT_FALSE(mission.HasTimes());
  mission.waypoints[0].time_s = 0.0;
  EXPECT_EQ(ErrorOf(mission), "time.time1.time: is missing: give every waypoint a time or none");
  mission.waypoints[1].time_s = 5.0;
  EXPECT_TRUE(mission.HasTimes());
  EXPECT_NO_THROW(mission.Validate());
  mission.waypoints[1].time_s = -0.5;
  EXPECT_EQ(ErrorOf(mission), "time.time1.time = -0.5: must be >= 0");
  mission.waypoints[0].time_s = 1.0;
  mission.waypoints[1].time_s = 0.5;
  EXPECT_EQ(ErrorOf(mission), "time.time1.time = 0.5: must be >= the previous time 1");
}

}  // namespace
}  // namespace marsupial
