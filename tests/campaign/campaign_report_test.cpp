// Tests of the campaign report: which tasks fail, the rates per map and configuration, the data
// blob's plots and failure rows, and the page that carries it.
#include "marsupial/campaign/campaign_report.hpp"

#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

namespace marsupial::campaign {
namespace {

using Json = nlohmann::json;

TaskResult WithStatus(TaskStatus status) {
  TaskResult result;
  result.status = status;
  return result;
}

TaskResult Result(TaskStatus status, double planning_time_s, double uav_length_m = -1.0) {
  TaskResult result = WithStatus(status);
  result.figures["planning_time"] = planning_time_s;
  const bool solved = uav_length_m >= 0.0;
  result.figures["solved"] = solved ? 1.0 : 0.0;
  if (solved) result.figures["uav_length"] = uav_length_m;
  if (status == TaskStatus::kNotValidated) result.reason = "UAV clearance 0.1 m < 0.3 m";
  if (status == TaskStatus::kUnsolved) result.plan_status = "no_solution";
  return result;
}

// Two maps, two configurations: corridor has two seeds each (b flown: one validated, one not),
// room one task each (a without a result, b unsolved).
FolderResults SmallFolder() {
  FolderResults folder;
  folder.record.source = "campaigns/small.yaml";
  folder.record.hash = "0123456789abcdef";
  folder.record.configurations = {{.name = "a", .planner = "rrtstar", .overrides = {}},
                                  {.name = "b", .planner = "rrtconnect", .overrides = {}}};
  const auto add = [&](const std::string& map,
                       const std::string& configuration,
                       std::uint64_t seed,
                       bool fly,
                       std::optional<TaskResult> result) {
    const int index = static_cast<int>(folder.record.tasks.size());
    const std::string key = map + "/builtin/" + configuration + "/s" + std::to_string(seed);
    folder.record.tasks.push_back({.index = index,
                                   .key = key,
                                   .map = map,
                                   .query = "builtin",
                                   .configuration = configuration,
                                   .planner = configuration == "a" ? "rrtstar" : "rrtconnect",
                                   .seed = seed,
                                   .fly = fly});
    if (result) {
      result->index = index;
      result->key = key;
    }
    folder.results.push_back(std::move(result));
  };
  add("corridor", "a", 0, false, Result(TaskStatus::kSolved, 0.5, 10.0));
  add("corridor", "a", 1, false, Result(TaskStatus::kSolved, 0.7, 11.0));
  add("corridor", "b", 0, true, Result(TaskStatus::kValidated, 0.2, 12.0));
  add("corridor", "b", 1, true, Result(TaskStatus::kNotValidated, 0.4, 13.0));
  add("room", "a", 0, false, std::nullopt);
  add("room", "b", 0, false, Result(TaskStatus::kUnsolved, 1.5));
  return folder;
}

TEST(IsFailure, OnlySolvedAndValidatedTasksSucceed) {
  EXPECT_TRUE(IsFailure(std::nullopt));
  EXPECT_FALSE(IsFailure(WithStatus(TaskStatus::kSolved)));
  EXPECT_FALSE(IsFailure(WithStatus(TaskStatus::kValidated)));
  for (const TaskStatus status : {TaskStatus::kNotValidated,
                                  TaskStatus::kUnsolved,
                                  TaskStatus::kFailed,
                                  TaskStatus::kError,
                                  TaskStatus::kCrashed,
                                  TaskStatus::kTimeout,
                                  TaskStatus::kMemoryLimit}) {
    EXPECT_TRUE(IsFailure(WithStatus(status))) << EnumName(status);
  }
}

TEST(RatesByMapAndConfiguration, CountsEachMapAndConfigurationThenEachConfiguration) {
  const std::vector<GroupRates> rates = RatesByMapAndConfiguration(SmallFolder());
  ASSERT_EQ(rates.size(), 6u);
  const auto row = [](const GroupRates& r) {
    return std::vector<int>{r.tasks, r.solved, r.flown, r.validated, r.failures};
  };
  EXPECT_EQ(rates[0].map, "corridor");
  EXPECT_EQ(rates[0].configuration, "a");
  EXPECT_EQ(row(rates[0]), (std::vector<int>{2, 2, 0, 0, 0}));
  EXPECT_EQ(row(rates[1]), (std::vector<int>{2, 2, 2, 1, 1}));
  EXPECT_EQ(rates[2].map, "room");
  EXPECT_EQ(row(rates[2]), (std::vector<int>{1, 0, 0, 0, 1}));  // missing
  EXPECT_EQ(row(rates[3]), (std::vector<int>{1, 0, 0, 0, 1}));  // unsolved
  EXPECT_EQ(rates[4].map, "");
  EXPECT_EQ(rates[4].configuration, "a");
  EXPECT_EQ(row(rates[4]), (std::vector<int>{3, 2, 0, 0, 1}));
  EXPECT_EQ(row(rates[5]), (std::vector<int>{3, 2, 2, 1, 2}));
}

TEST(RatesByMapAndConfiguration, OneMapHasNoPooledRows) {
  FolderResults folder = SmallFolder();
  folder.record.tasks.resize(4);
  folder.results.resize(4);
  EXPECT_EQ(RatesByMapAndConfiguration(folder).size(), 2u);
}

TEST(FormatCampaignReportData, ListsEveryFailureWithItsReasonAndMissingTasks) {
  const Json data = Json::parse(FormatCampaignReportData(SmallFolder()));
  EXPECT_EQ(data.at("schema"), "marsupial-campaign-report/1");
  const Json& rows = data.at("failures").at("rows");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], Json::parse(R"(["3", "corridor/builtin/b/s1", "corridor", "builtin", "b", "1",
                                     "not_validated", "UAV clearance 0.1 m < 0.3 m"])"));
  EXPECT_EQ(rows[1].at(6), "missing");
  EXPECT_EQ(rows[1].at(7), "no result.json: the task has not run, or was interrupted");
  EXPECT_EQ(rows[2].at(6), "unsolved");
  EXPECT_EQ(rows[2].at(7), "no_solution");  // no reason: the planner's status
  EXPECT_EQ(data.at("rates").at("rows").at(1),
            Json::parse(R"(["corridor", "b", "2", "2", "100.0", "2", "1", "50.0", "1"])"));
  EXPECT_EQ(data.at("rates").at("rows").at(0).at(7), "-");  // nothing flown
}

TEST(FormatCampaignReportData, PlotsEachFigureThatATaskHasPooledThenPerMap) {
  const Json data = Json::parse(FormatCampaignReportData(SmallFolder()));
  std::vector<std::string> ids;
  for (const Json& plot : data.at("plots")) ids.push_back(plot.at("id"));
  EXPECT_EQ(ids, (std::vector<std::string>{"planning_time", "uav_length"}));
  const Json& groups = data.at("plots").at(0).at("groups");
  ASSERT_EQ(groups.size(), 6u);  // (all maps, corridor, room) x (a, b)
  EXPECT_EQ(groups[0].at("pooled"), true);
  EXPECT_EQ(groups[0].at("values"), Json::parse("[0.5, 0.7]"));
  EXPECT_EQ(groups[1].at("values"), Json::parse("[0.2, 0.4, 1.5]"));
  EXPECT_EQ(groups[3].at("map"), "corridor");
  EXPECT_EQ(groups[3].at("values"), Json::parse("[0.2, 0.4]"));
  EXPECT_EQ(groups[4].at("map"), "room");
  EXPECT_EQ(groups[4].at("values"), Json::array());  // missing
  // The unsolved task has a planning time but no path.
  EXPECT_EQ(data.at("plots").at(1).at("groups").at(5).at("values"), Json::array());
}

TEST(RenderCampaignReport, CarriesTheCampaignFrontEndAndTheData) {
  const std::string page = RenderCampaignReport(SmallFolder());
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(page.find("<title>marsupial campaign: small.yaml</title>"), std::string::npos);
  EXPECT_NE(page.find("marsupial-campaign-report/1"), std::string::npos);
  // The reason's '<' cannot end the data's script element.
  EXPECT_NE(page.find(R"(0.1 m \u003c 0.3 m)"), std::string::npos);
  EXPECT_NE(page.find("box-plot"), std::string::npos);
  // Without three.js: the campaign bundle alone.
  EXPECT_LT(page.size(), 100000u);
}

}  // namespace
}  // namespace marsupial::campaign
