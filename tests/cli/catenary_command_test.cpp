// Tests of `marsupial catenary`: output formats, exit statuses and one-line input errors.
#include <array>
#include <cstdio>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"

#include "run_marsupial.hpp"

namespace {

using marsupial::testing::ProcessResult;
using marsupial::testing::RunMarsupial;

TEST(CatenaryCommand, JsonCarriesTheSolvedTether) {
  const ProcessResult run =
      RunMarsupial("catenary --from 1,2,3 --to 9,2,5 --length 10 --points 7 --format json");
  ASSERT_EQ(run.status, 0) << run.out;
  const nlohmann::json json = nlohmann::json::parse(run.out);
  const marsupial::catenary::Catenary c =
      marsupial::catenary::SolveCatenary({.p_WO = Eigen::Vector3d(1.0, 2.0, 3.0),
                                          .p_WA = Eigen::Vector3d(9.0, 2.0, 5.0),
                                          .length = 10.0});
  EXPECT_EQ(json.at("status"), "slack");
  EXPECT_DOUBLE_EQ(json.at("a").get<double>(), c.a);
  EXPECT_DOUBLE_EQ(json.at("sag").get<double>(), c.sag);
  EXPECT_DOUBLE_EQ(json.at("horizontal_tension").get<double>(), c.horizontal_tension);
  EXPECT_DOUBLE_EQ(json.at("tension_from").get<double>(), c.tension_O);
  EXPECT_DOUBLE_EQ(json.at("tension_to").get<double>(), c.tension_A);
  EXPECT_DOUBLE_EQ(json.at("lowest_point").at(2).get<double>(), c.lowest_point.z());
  const auto& points = json.at("points");
  ASSERT_EQ(points.size(), 7u);
  const std::vector<Eigen::Vector3d> expected = marsupial::catenary::SamplePoints(c, 7);
  for (std::size_t i = 0; i < 7; ++i) {
    for (std::size_t k = 0; k < 3; ++k) {
      EXPECT_DOUBLE_EQ(points.at(i).at(k).get<double>(), expected[i][static_cast<int>(k)]);
    }
  }
}

TEST(CatenaryCommand, JsonNamesEveryRegime) {
  const ProcessResult taut =
      RunMarsupial("catenary --from 0,0,0 --to 3,4,0 --length 5 --format json");
  ASSERT_EQ(taut.status, 0);
  const nlohmann::json taut_json = nlohmann::json::parse(taut.out);
  EXPECT_EQ(taut_json.at("status"), "taut");
  EXPECT_TRUE(taut_json.at("tension_from").is_null());  // undetermined: +inf
  const ProcessResult vertical =
      RunMarsupial("catenary --from 0,0,0 --to 0,0,2 --length 4 --format json");
  ASSERT_EQ(vertical.status, 0);
  EXPECT_EQ(nlohmann::json::parse(vertical.out).at("status"), "vertical");
  const ProcessResult ground =
      RunMarsupial("catenary --from 0,0,1 --to 6,0,1 --length 8 --ground 0 --format json");
  ASSERT_EQ(ground.status, 0);
  const nlohmann::json ground_json = nlohmann::json::parse(ground.out);
  EXPECT_EQ(ground_json.at("status"), "touches_ground");
  EXPECT_DOUBLE_EQ(ground_json.at("lowest_point").at(2).get<double>(), 0.0);
}

TEST(CatenaryCommand, CsvListsThePoints) {
  const ProcessResult run =
      RunMarsupial("catenary --from 0,0,0 --to 4,0,0 --length 5 --points 5 --format csv");
  ASSERT_EQ(run.status, 0);
  std::istringstream lines(run.out);
  std::string line;
  std::getline(lines, line);
  EXPECT_EQ(line, "x,y,z");
  int count = 0;
  while (std::getline(lines, line)) ++count;
  EXPECT_EQ(count, 5);
  EXPECT_NE(run.out.find("\n4,0,0\n"), std::string::npos);
}

TEST(CatenaryCommand, TextSummarisesTheTether) {
  const ProcessResult run = RunMarsupial("catenary --from 0,0,0 --to 10,0,0 --length 10.05");
  ASSERT_EQ(run.status, 0);
  EXPECT_NE(run.out.find("status:             slack"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("sag:                0.43377 m"), std::string::npos) << run.out;
}

TEST(CatenaryCommand, BadInputPrintsOneLineAndExitsWithTwo) {
  const struct {
    const char* arguments;
    const char* message;
  } cases[] = {
      {"--from 0,0 --to 1,1,1 --length 2", "marsupial: error: --from = 0,0: "},
      {"--from 0,0,0 --to 1,x,1 --length 2", "marsupial: error: --to = 1,x,1: "},
      {"--from 0,0,0 --to 1,1,nan --length 2", "marsupial: error: --to = 1,1,nan: "},
      {"--from 0,0,0 --to 1,1,1 --length 0", "marsupial: error: --length = 0: must be > 0"},
      {"--from 0,0,0 --to 1,1,1 --length -3", "marsupial: error: --length = -3: must be > 0"},
      {"--from 0,0,0 --to 1,1,1 --length inf", "marsupial: error: --length = inf: "},
      {"--from 0,0,0 --to 1,1,1 --length 2 --points 1", "marsupial: error: --points = 1: "},
      {"--from 0,0,0 --to 1,1,1 --length 2 --weight 0", "marsupial: error: --weight = 0: "},
      {"--from 0,0,0 --to 1,1,1 --length 2 --ground 0.5", "marsupial: error: --ground = 0.5: "},
      {"--from 0,0,0 --to 1,1,1 --length 2 --format xml", "marsupial: error: --format = xml: "},
  };
  for (const auto& c : cases) {
    const ProcessResult run = RunMarsupial(std::string("catenary ") + c.arguments, true);
    EXPECT_EQ(run.status, 2) << c.arguments;
    EXPECT_EQ(run.out.rfind(c.message, 0), 0u) << c.arguments << ": " << run.out;
    EXPECT_EQ(run.out.find('\n'), run.out.size() - 1) << c.arguments << ": " << run.out;
  }
}

}  // namespace
