// Tests of reading and writing mission files.
#include "marsupial/mission/mission_io.hpp"

#include <algorithm>
#include <filesystem>
#include <numbers>
#include <random>

#include <gtest/gtest.h>
#include <unistd.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

namespace fs = std::filesystem;

const fs::path kMissions = fs::path(MARSUPIAL_SHARED_DATA_DIR) / "missions";

std::string ErrorOf(const std::string& text) {
  try {
    ParseMission(text, "m.yaml");
  } catch (const InputError& error) {
    return error.what();
  }
  return "(no error)";
}

/// One-waypoint mission text in the reference layout; `extra` is appended to the document.
std::string OneWaypoint(const std::string& length = "6.0", const std::string& extra = "") {
  return "size: 1\n"                                                                        // 1
         "marsupial_ugv:\n"                                                                 // 2
         "  poses0:\n"                                                                      // 3
         "    header: ugv0\n"                                                               // 4
         "    seq: 0\n"                                                                     // 5
         "    frame_id: ugv\n"                                                              // 6
         "    pose:\n"                                                                      // 7
         "      position: {x: 1.0, y: 0.0, z: 0.0}\n"                                       // 8
         "      orientation: {x: 0, y: 0, z: 0.7071067811865476, w: 0.7071067811865476}\n"  // 9
         "  size: 1\n"                                                                      // 10
         "marsupial_uav:\n"                                                                 // 11
         "  poses0:\n"                                                                      // 12
         "    pose:\n"                                                                      // 13
         "      position: {x: 0.0, y: 0.0, z: 3.0}\n"                                       // 14
         "      orientation: {x: 0, y: 0, z: 1, w: 0}\n"                                    // 15
         "  size: 1\n"                                                                      // 16
         "tether:\n"                                                                        // 17
         "  length0:\n"                                                                     // 18
         "    header: tether0\n"                                                            // 19
         "    length: " +
         length +
         "\n"             // 20
         "  size: 1\n" +  // 21
         extra;
}

struct Expected {
  const char* file;
  std::size_t waypoints;
  double min_length;
  double max_length;
};

// The table of the shared data's README.
constexpr Expected kExpected[] = {
    {"test0.yaml", 2, 3.0, 6.0},
    {"test1.yaml", 20, 1.0, 5.0},
    {"test2.yaml", 20, 3.0, 6.0},
    {"test3.yaml", 20, 3.0, 8.5},
    {"teatro_mission.yaml", 245, 1.72, 5.89},
    {"teatro_mission_full.yaml", 647, 1.18, 8.90},
    {"optimized_path_teatro_wall.yaml", 96, 2.56, 8.07},
};

TEST(LoadMission, EveryReferenceMissionLoadsWithTheReadmeCounts) {
  if (!fs::exists(kMissions)) GTEST_SKIP() << "shared data absent: " << kMissions;
  for (const Expected& expected : kExpected) {
    SCOPED_TRACE(expected.file);
    const Mission mission = LoadMission(kMissions / expected.file);
    ASSERT_EQ(mission.waypoints.size(), expected.waypoints);
    EXPECT_FALSE(mission.HasTimes());
    const auto [shortest, longest] = std::minmax_element(
        mission.waypoints.begin(), mission.waypoints.end(), [](const auto& a, const auto& b) {
          return a.tether_length < b.tether_length;
        });
    // The README rounds to 0.01 m.
    EXPECT_NEAR(shortest->tether_length, expected.min_length, 0.005);
    EXPECT_NEAR(longest->tether_length, expected.max_length, 0.005);
  }
}

TEST(LoadMission, Test0ValuesAndYawFromTheQuaternion) {
  if (!fs::exists(kMissions)) GTEST_SKIP() << "shared data absent: " << kMissions;
  const Mission mission = LoadMission(kMissions / "test0.yaml");
  const Waypoint& first = mission.waypoints[0];
  EXPECT_EQ(first.p_WG, Eigen::Vector3d(1.0, 0.0, 0.0));
  EXPECT_EQ(first.p_WA, Eigen::Vector3d(0.0, 0.0, 3.0));
  EXPECT_EQ(first.tether_length, 6.0);
  EXPECT_EQ(mission.waypoints[1].tether_length, 3.0);
  // z = 0.70683, w = 0.70739: a quarter turn, less 0.0008 rad.
  EXPECT_NEAR(first.yaw_WG, 2.0 * std::atan2(0.7068251967430115, 0.7073882818222046), 1e-15);
  EXPECT_NEAR(first.yaw_WG, std::numbers::pi / 2.0, 1e-3);
}

TEST(FormatMission, ReferenceMissionsRoundTrip) {
  if (!fs::exists(kMissions)) GTEST_SKIP() << "shared data absent: " << kMissions;
  for (const Expected& expected : kExpected) {
    SCOPED_TRACE(expected.file);
    const Mission mission = LoadMission(kMissions / expected.file);
    const std::string text = FormatMission(mission);
    const Mission back = ParseMission(text, "formatted.yaml");
    ASSERT_EQ(back.waypoints.size(), mission.waypoints.size());
    for (std::size_t k = 0; k < mission.waypoints.size(); ++k) {
      EXPECT_EQ(back.waypoints[k].p_WG, mission.waypoints[k].p_WG);
      EXPECT_EQ(back.waypoints[k].p_WA, mission.waypoints[k].p_WA);
      EXPECT_EQ(back.waypoints[k].tether_length, mission.waypoints[k].tether_length);
      EXPECT_NEAR(back.waypoints[k].yaw_WG, mission.waypoints[k].yaw_WG, 1e-15);
    }
  }
}

TEST(FormatMission, SeededRandomMissionsWithTimesRoundTrip) {
  std::mt19937_64 random(20261213);
  std::uniform_real_distribution<double> coordinate(-50.0, 50.0);
  std::uniform_real_distribution<double> yaw(-std::numbers::pi, std::numbers::pi);
  std::uniform_real_distribution<double> positive(1e-3, 30.0);
  for (int trial = 0; trial < 50; ++trial) {
    Mission mission;
    double t = 0.0;
    const int n = 1 + trial % 12;
    for (int k = 0; k < n; ++k) {
      t += positive(random);
      mission.waypoints.push_back(
          {.p_WG = {coordinate(random), coordinate(random), 0.1},
           .yaw_WG = yaw(random),
           .p_WA = {coordinate(random), coordinate(random), positive(random)},
           .tether_length = positive(random),
           .time_s = trial % 2 == 0 ? std::optional<double>(t) : std::nullopt});
    }
    const Mission back = ParseMission(FormatMission(mission), "random.yaml");
    ASSERT_EQ(back.waypoints.size(), mission.waypoints.size());
    for (std::size_t k = 0; k < mission.waypoints.size(); ++k) {
      Waypoint expected = mission.waypoints[k];
      EXPECT_NEAR(back.waypoints[k].yaw_WG, expected.yaw_WG, 4e-16 * std::numbers::pi);
      expected.yaw_WG = back.waypoints[k].yaw_WG;
      EXPECT_EQ(back.waypoints[k], expected);
    }
  }
}

TEST(FormatMission, WritesTheReferenceLayout) {
  Mission mission;
  mission.waypoints.push_back({.p_WG = {1, 0, 0},
                               .yaw_WG = std::numbers::pi / 2.0,
                               .p_WA = {0, 0, 3},
                               .tether_length = 6,
                               .time_s = 2.5});
  const std::string text = FormatMission(mission);
  EXPECT_EQ(text.rfind("size: 1\nmarsupial_ugv:\n  poses0:\n    header: ugv0\n    seq: 0\n"
                       "    frame_id: ugv\n    pose:\n      position:\n        x: 1\n        y: 0\n"
                       "        z: 0\n      orientation:\n        x: 0\n        y: 0\n"
                       "        z: 0.7071067811865475\n        w: 0.7071067811865476\n  size: 1\n"
                       "marsupial_uav:\n",
                       0),
            0u)
      << text;
  EXPECT_NE(text.find("tether:\n  length0:\n    header: tether0\n    seq: 0\n"
                      "    frame_id: tether_length\n    length: 6\n  size: 1\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("time:\n  time0:\n    time: 2.5\n  size: 1\n"), std::string::npos) << text;
  EXPECT_EQ(FormatMission({.waypoints = {Waypoint{}}}).find("time:"), std::string::npos);
}

TEST(ParseMission, AcceptsTheMinimalLayout) {
  const Mission mission = ParseMission(OneWaypoint(), "m.yaml");
  ASSERT_EQ(mission.waypoints.size(), 1u);
  EXPECT_NEAR(mission.waypoints[0].yaw_WG, std::numbers::pi / 2.0, 1e-15);
  const Mission timed =
      ParseMission(OneWaypoint("6.0", "time:\n  time0: {time: 1.5}\n  size: 1\n"), "m.yaml");
  EXPECT_EQ(timed.waypoints[0].time_s, 1.5);
}

TEST(ParseMission, BadInputsNameLineFieldValueAndRule) {
  EXPECT_EQ(ErrorOf(OneWaypoint("-1")), "m.yaml:20: tether.length0.length = -1: must be > 0");
  EXPECT_EQ(ErrorOf(OneWaypoint("0")), "m.yaml:20: tether.length0.length = 0: must be > 0");
  EXPECT_EQ(ErrorOf(OneWaypoint(".nan")),
            "m.yaml:20: tether.length0.length = .nan: must be a finite number");
  EXPECT_EQ(ErrorOf(OneWaypoint("long")),
            "m.yaml:20: tether.length0.length = long: must be a number");
  EXPECT_EQ(ErrorOf(OneWaypoint("6", "extra: 1\n")),
            "m.yaml:22: extra: unknown key (expected marsupial_ugv, marsupial_uav, tether, time, "
            "size)");
  EXPECT_EQ(ErrorOf(OneWaypoint("6", "time:\n  time0: {time: 1}\n  time1: {time: 2}\n")),
            "m.yaml:23: time = 2 entries: must match the 1 entries of marsupial_ugv");
}

TEST(ParseMission, CountsMustAgree) {
  std::string text = OneWaypoint();
  text.replace(text.find("tether:\n  length0:"), 18, "tether:\n  length1:");
  EXPECT_EQ(ErrorOf(text),
            "m.yaml:18: tether.length0: is missing: the 1 entries must be numbered from 0");
  text = OneWaypoint();
  text.replace(text.find("  size: 1\nmarsupial_uav"), 9, "  size: 2");
  EXPECT_EQ(ErrorOf(text),
            "m.yaml:10: marsupial_ugv.size = 2: must equal the number of posesK entries (1)");
  EXPECT_EQ(ErrorOf("marsupial_ugv: {size: 0}\nmarsupial_uav: {size: 0}\ntether: {size: 0}\n"),
            "m.yaml:1: marsupial_ugv: must hold at least one pose");
  EXPECT_EQ(ErrorOf("marsupial_ugv: {size: 0}\n"), "m.yaml: marsupial_uav: is required");
}

TEST(ParseMission, StructureErrors) {
  std::string text = OneWaypoint("6.0\n    length: 7.0");
  EXPECT_EQ(ErrorOf(text), "m.yaml:21: tether.length0.length: is given twice");
  text = OneWaypoint();
  text.replace(text.find("{x: 1.0, y: 0.0, z: 0.0}"), 24, "{x: 1.0, y: 0.0}");
  EXPECT_EQ(ErrorOf(text), "m.yaml:8: marsupial_ugv.poses0.pose.position.z: is required");
  text = OneWaypoint();
  text.replace(text.find("z: 0.7071067811865476, w: 0.7071067811865476"), 44, "z: 0, w: 0");
  EXPECT_EQ(ErrorOf(text),
            "m.yaml:9: marsupial_ugv.poses0.pose.orientation = {x: 0, y: 0, z: 0, w: 0}: must not "
            "be the zero quaternion");
  text = OneWaypoint();
  text.replace(text.find("    seq: 0\n"), 11, "    sequence: 0\n");
  EXPECT_EQ(ErrorOf(text),
            "m.yaml:5: marsupial_ugv.poses0.sequence: unknown key (expected pose, header, seq, "
            "frame_id, stamp)");
  text = OneWaypoint();
  text.replace(text.find("  poses0:\n    pose:"), 10, "  pose_0:\n");
  EXPECT_EQ(ErrorOf(text).rfind("m.yaml:12: marsupial_uav.pose_0: unknown key", 0), 0u)
      << ErrorOf(text);
  EXPECT_EQ(ErrorOf("[1, 2]\n"),
            "m.yaml:1: (document) = [1, 2]: must be a map with marsupial_ugv, marsupial_uav and "
            "tether");
}

TEST(SaveMission, WritesAFileThatLoadsBack) {
  const fs::path dir = fs::path(MARSUPIAL_BINARY_DIR) / "tests_tmp" / "mission_io";
  fs::create_directories(dir);
  const Mission mission = ParseMission(OneWaypoint(), "m.yaml");
  SaveMission(dir / "mission.yaml", mission);
  const Mission back = LoadMission(dir / "mission.yaml");
  ASSERT_EQ(back.waypoints.size(), 1u);
  EXPECT_EQ(back.waypoints[0].p_WG, mission.waypoints[0].p_WG);
  EXPECT_EQ(back.waypoints[0].tether_length, mission.waypoints[0].tether_length);
  EXPECT_NEAR(back.waypoints[0].yaw_WG, mission.waypoints[0].yaw_WG, 1e-15);
  EXPECT_FALSE(fs::exists(dir / ("mission.yaml.tmp" + std::to_string(getpid()))));
}

}  // namespace
}  // namespace marsupial
