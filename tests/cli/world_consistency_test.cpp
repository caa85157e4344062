// A scenario's explicit map.obstacles reach every command: the map file holds only the floor and
// the obstacles file a pillar; plan, verify and evaluate see the pillar and the simulator's UAV
// is held out of it; the same query on the bare floor without an obstacles file sees none.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "marsupial/maps/occupancy_map.hpp"

#include "run_marsupial.hpp"
#include "uav_mission.hpp"

namespace marsupial {
namespace {

constexpr double kVoxel = 0.1;

// A floor over [-5, 5]^2 (voxels under z = 0), and a pillar 0.6 m square at (1.5, 0) up to 3 m
// as the obstacles file.
void WriteMaps(const std::filesystem::path& dir) {
  std::vector<Eigen::Vector3d> floor;
  for (double x = -4.95; x < 5.0; x += kVoxel)
    for (double y = -4.95; y < 5.0; y += kVoxel) floor.emplace_back(x, y, -0.05);
  std::vector<Eigen::Vector3d> pillar;
  for (double x = 1.25; x < 1.8; x += kVoxel)
    for (double y = -0.25; y < 0.3; y += kVoxel)
      for (double z = 0.05; z < 3.0; z += kVoxel) pillar.emplace_back(x, y, z);
  maps::OccupancyMap::FromVoxels(kVoxel, floor).Save(dir / "floor.bt");
  maps::OccupancyMap::FromVoxels(kVoxel, pillar).Save(dir / "pillar.bt");
}

std::filesystem::path WriteScenario(const std::filesystem::path& dir,
                                    const std::string& name,
                                    bool with_pillar,
                                    const std::string& goal) {
  const std::filesystem::path path = dir / name;
  std::ofstream out(path);
  out << (with_pillar ? "map:\n  path: floor.bt\n  obstacles: pillar.bt\n"
                      : "map:\n  path: floor.bt\n");
  out << "workspace:\n  min: [-4, -4, 0]\n  max: [4, 4, 4]\n"
         "start:\n  ugv_position: [-2, 0]\n"
         "goal:\n  uav_position: "
      << goal
      << "\n"
         "planner:\n  stop_rule: iterations\n  iterations: 800\n  time_limit: 30\n";
  return path;
}

std::string Quote(const std::filesystem::path& p) { return "'" + p.string() + "'"; }

class WorldConsistency : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = testing::ScratchDir("world_consistency");
    WriteMaps(dir_);
    // The UAV flies from above the UGV straight through the pillar.
    testing::WriteUavMission(dir_ / "through.yaml",
                             {{Eigen::Vector3d(-2, 0, 2), 3.0},
                              {Eigen::Vector3d(0, 0, 2), 3.0},
                              {Eigen::Vector3d(3, 0, 2), 5.5}});
  }
  std::filesystem::path dir_;
};

TEST_F(WorldConsistency, PlanRefusesAGoalInsideThePillar) {
  const auto with = WriteScenario(dir_, "plan_with.yaml", true, "[1.5, 0, 2]");
  const auto without = WriteScenario(dir_, "plan_without.yaml", false, "[1.5, 0, 2]");
  const testing::ProcessResult refused =
      testing::RunMarsupial("plan " + Quote(with) + " -o " + Quote(dir_ / "plan_with"));
  EXPECT_EQ(refused.status, 1) << refused.out;
  EXPECT_NE(refused.out.find("goal_in_collision"), std::string::npos) << refused.out;
  const testing::ProcessResult solved =
      testing::RunMarsupial("plan " + Quote(without) + " -o " + Quote(dir_ / "plan_without"));
  EXPECT_EQ(solved.status, 0) << solved.out;
}

TEST_F(WorldConsistency, VerifySimulateAndEvaluateMeetThePillar) {
  const auto with = WriteScenario(dir_, "with.yaml", true, "[3, 0, 2]");
  const auto without = WriteScenario(dir_, "without.yaml", false, "[3, 0, 2]");
  const testing::ProcessResult hit = testing::RunMarsupial(
      "verify " + Quote(dir_ / "through.yaml") + " --scenario " + Quote(with));
  EXPECT_EQ(hit.status, 1) << hit.out;
  EXPECT_NE(hit.out.find("uav_clearance"), std::string::npos) << hit.out;
  const testing::ProcessResult clear = testing::RunMarsupial(
      "verify " + Quote(dir_ / "through.yaml") + " --scenario " + Quote(without));
  EXPECT_EQ(clear.status, 0) << clear.out;

  const std::filesystem::path run = dir_ / "sim_with";
  std::filesystem::remove_all(run);
  testing::RunMarsupial("simulate " + Quote(dir_ / "through.yaml") + " --config " + Quote(with) +
                        " -o " + Quote(run));
  std::ifstream events_file(run / "events.csv");
  std::stringstream events;
  events << events_file.rdbuf();
  EXPECT_NE(events.str().find("uav_contact_begin"), std::string::npos) << events.str();

  const testing::ProcessResult evaluated =
      testing::RunMarsupial("evaluate " + Quote(run) + " --format json");
  const nlohmann::json metrics = nlohmann::json::parse(evaluated.out);
  const double uav_clearance = metrics.at("min_dist").at("uav").at("value").get<double>();
  // Held out of the pillar at its radius (0.3 m), far below the nearest other voxel.
  EXPECT_LT(uav_clearance, 0.35) << metrics.at("min_dist").dump();
}

}  // namespace
}  // namespace marsupial
