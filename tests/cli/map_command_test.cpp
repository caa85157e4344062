// Tests of `marsupial map`: info and distance outputs, exit statuses and one-line input errors.
#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Core>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "marsupial/maps/occupancy_map.hpp"

#include "run_marsupial.hpp"

namespace {

using marsupial::testing::ProcessResult;
using marsupial::testing::RunMarsupial;

std::filesystem::path Scratch() { return marsupial::testing::ScratchDir("cli_map"); }

// Two occupied voxels of 0.1 m and one free one.
std::filesystem::path TinyMap() {
  const auto path = Scratch() / "tiny.bt";
  marsupial::maps::OccupancyMap::FromVoxels(
      0.1, {{0.05, 0.05, 0.05}, {1.05, 0.05, 0.05}}, {{0.55, 0.05, 0.05}})
      .Save(path);
  return path;
}

int LineCount(const std::string& text) {
  return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
}

TEST(MapCommand, InfoJsonCountsLeavesAndBounds) {
  const ProcessResult run = RunMarsupial("map info " + TinyMap().string() + " --format json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  EXPECT_DOUBLE_EQ(json.at("resolution").get<double>(), 0.1);
  EXPECT_EQ(json.at("occupied_leaves").get<int>(), 2);
  EXPECT_EQ(json.at("free_leaves").get<int>(), 1);
  EXPECT_NEAR(json.at("occupied_bounds").at("max").at(0).get<double>(), 1.1, 1e-9);
  EXPECT_NEAR(json.at("occupied_bounds").at("min").at(2).get<double>(), 0.0, 1e-9);
}

TEST(MapCommand, InfoTextNamesTheCounts) {
  const ProcessResult run = RunMarsupial("map info " + TinyMap().string());
  ASSERT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("occupied leaves: 2"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("resolution:      0.1 m"), std::string::npos) << run.out;
}

TEST(MapCommand, DistanceAtAPointIsTheDistanceToTheNearestVoxelFace) {
  const ProcessResult run =
      RunMarsupial("map distance " + TinyMap().string() + " --at 0.55,0.05,0.05 --format json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  ASSERT_EQ(json.at("points").size(), 1u);
  // Halfway between the two voxels: 0.45 m to either face.
  EXPECT_NEAR(json.at("points").at(0).at("distance").get<double>(), 0.45, 1e-6);
  EXPECT_EQ(json.at("points").at(0).at("cell"), "free");
}

// Distance [m] from p to the cube of edge `edge` centred at c: brute force, per axis.
double CubeDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& c, double edge) {
  return ((p - c).cwiseAbs().array() - 0.5 * edge).cwiseMax(0.0).matrix().norm();
}

TEST(MapCommand, DistanceIsTheTrueOneWhenTheNearestVoxelIsBeyondTheMargin) {
  // From p, voxel a lies 2.1 m away along x (outside p +- 2 m); voxel b at 3.06 m lies inside that
  // box's corner. The distance printed is a's, as the cubes give it.
  const Eigen::Vector3d a(2.15, 0.05, 0.05);
  const Eigen::Vector3d b(1.85, 1.85, 1.85);
  const auto path = Scratch() / "near_and_far.bt";
  marsupial::maps::OccupancyMap::FromVoxels(0.1, {a, b}).Save(path);
  const Eigen::Vector3d p(0.0, 0.05, 0.05);
  const double expected = std::min(CubeDistance(p, a, 0.1), CubeDistance(p, b, 0.1));
  ASSERT_NEAR(expected, 2.1, 1e-9);
  const ProcessResult run =
      RunMarsupial("map distance " + path.string() + " --at 0,0.05,0.05 --format json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  EXPECT_NEAR(json.at("points").at(0).at("distance").get<double>(), expected, 1e-6) << run.out;
  // Far above the tiny map, with a zero margin.
  const ProcessResult far = RunMarsupial("map distance " + TinyMap().string() +
                                         " --at 0.05,0.05,5.05 --margin 0 --format json");
  ASSERT_EQ(far.status, 0) << far.out;
  EXPECT_NEAR(nlohmann::json::parse(far.out).at("points").at(0).at("distance").get<double>(),
              CubeDistance({0.05, 0.05, 5.05}, {0.05, 0.05, 0.05}, 0.1),
              1e-6)
      << far.out;
}

TEST(MapCommand, DistanceReadsAPointsFile) {
  const auto csv = Scratch() / "points.csv";
  std::ofstream(csv) << "x,y,z\n0.55,0.05,0.05\n\n# comment\n0.05,0.05,0.55\n";
  const ProcessResult run = RunMarsupial("map distance " + TinyMap().string() + " --points " +
                                         csv.string() + " --format csv --workspace=-1,-1,-1,2,1,1");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_EQ(LineCount(run.out), 3) << run.out;  // header and two points
  EXPECT_NE(run.out.find("0.55000000000000004,0.050000000000000003,0.050000000000000003,0.4500000"),
            std::string::npos)
      << run.out;
}

TEST(MapCommand, BadPointLineNamesFileAndLine) {
  const auto csv = Scratch() / "bad.csv";
  std::ofstream(csv) << "0,0,0\n1,2\n";
  const ProcessResult run = RunMarsupial(
      "map distance " + TinyMap().string() + " --points " + csv.string(), /*with_stderr=*/true);
  EXPECT_EQ(run.status, 2);
  EXPECT_EQ(LineCount(run.out), 1) << run.out;
  EXPECT_NE(run.out.find(csv.string() + ":2: point = 1,2"), std::string::npos) << run.out;
}

TEST(MapCommand, BadMapsAndFlagsExitTwoWithOneLine) {
  const auto corrupt = Scratch() / "corrupt.bt";
  std::ofstream(corrupt, std::ios::binary)
      << "# Octomap OcTree binary file\nid OcTree\nsize 10\nres 0.05\ndata\n"
      << std::string(4000, '\xff');
  for (const std::string& args :
       {std::string("map info /nonexistent/map.bt"),
        "map info " + corrupt.string(),
        "map info " + TinyMap().string() + " --format csv",
        "map distance " + TinyMap().string(),
        "map distance " + TinyMap().string() + " --at 1,2",
        "map distance " + TinyMap().string() + " --at 0,0,0 --workspace 1,2,3",
        "map distance " + TinyMap().string() + " --at 0,0,0 --unknown maybe",
        std::string("map distance builtin:moon --at 0,0,0")}) {
    SCOPED_TRACE(args);
    const ProcessResult run = RunMarsupial(args, /*with_stderr=*/true);
    EXPECT_EQ(run.status, 2) << run.out;
    EXPECT_EQ(LineCount(run.out), 1) << run.out;
    EXPECT_EQ(run.out.rfind("marsupial: error: ", 0), 0u) << run.out;
  }
}

TEST(MapCommand, BuiltinWorldsAreMaps) {
  setenv("MARSUPIAL_WORLD_DIR", (Scratch() / "worlds").c_str(), 1);
  const ProcessResult run = RunMarsupial("map info builtin:room --format json");
  ASSERT_EQ(run.status, 0) << run.out;
  EXPECT_GT(nlohmann::json::parse(run.out).at("occupied_leaves").get<int>(), 0);
}

}  // namespace
