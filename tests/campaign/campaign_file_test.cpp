// Tests of campaign files: defaults, the task list and its keys, and the one-line errors.
#include "marsupial/campaign/campaign_file.hpp"

#include <string>

#include <gtest/gtest.h>

#include "marsupial/campaign/task.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::campaign {
namespace {

constexpr const char* kTwoConfigurations = R"(time_limit: 5
seeds: [0, 7]
maps: [corridor, {name: open_field, fly: true}]
base:
  eval: {clearance_slack: 0.1}
configurations:
  - name: rrt
    planner: rrtstar
    set: {planner.stop_rule: iterations, planner.iterations: 300}
  - name: bit
    planner: bitstar
    fly: false
    set:
      optimizer:
        enabled: false
)";

std::string ErrorOf(const std::string& text) {
  try {
    ParseCampaign(text, "c.yaml", "");
  } catch (const InputError& error) {
    return error.what();
  }
  return "no error";
}

TEST(ParseCampaign, ListsEveryMapQueryConfigurationAndSeed) {
  const Campaign campaign = ParseCampaign(kTwoConfigurations, "c.yaml", "");
  const std::vector<Task> tasks = ListTasks(campaign);
  ASSERT_EQ(tasks.size(), 8U);
  EXPECT_EQ(tasks[0].key, "corridor/builtin/rrt/s0");
  EXPECT_EQ(tasks[1].key, "corridor/builtin/rrt/s7");
  EXPECT_EQ(tasks[7].key, "open_field/builtin/bit/s7");
  EXPECT_EQ(tasks[7].index, 7);
  EXPECT_EQ(tasks[1].scenario.seed, 7U);
  EXPECT_EQ(tasks[0].scenario.planner.iterations, 300);
  EXPECT_EQ(tasks[0].scenario.planner.stop_rule, StopRule::kIterations);
  EXPECT_EQ(tasks[0].scenario.planner.time_limit_s, 5.0);
  EXPECT_EQ(tasks[2].scenario.planner.planner, PlannerKind::kBitStar);
  EXPECT_FALSE(tasks[2].scenario.optimizer.enabled);
  EXPECT_EQ(tasks[2].scenario.eval.clearance_slack, 0.1);
  EXPECT_EQ(tasks[0].scenario.map.path, "builtin:corridor");
  // fly: the configuration's switch over the map's over the campaign's.
  EXPECT_FALSE(tasks[0].fly);
  EXPECT_TRUE(tasks[4].fly);
  EXPECT_FALSE(tasks[6].fly);
}

TEST(ParseCampaign, DefaultMapsAreTheBuiltinWorldsWithoutADataFolder) {
  const Campaign campaign =
      ParseCampaign("configurations: [{name: a, planner: rrtconnect}]\n", "c.yaml", "");
  ASSERT_EQ(campaign.maps.size(), 3U);
  EXPECT_EQ(campaign.seeds, std::vector<std::uint64_t>{0});
  EXPECT_EQ(campaign.keep, Keep::kResults);
  EXPECT_FALSE(campaign.fly);
}

TEST(CampaignHash, ChangesWithAnyTaskSetting) {
  const Campaign a = ParseCampaign(kTwoConfigurations, "c.yaml", "");
  std::string text = kTwoConfigurations;
  text.replace(text.find("300"), 3, "301");
  const Campaign b = ParseCampaign(text, "c.yaml", "");
  EXPECT_EQ(CampaignHash(a, ListTasks(a)), CampaignHash(a, ListTasks(a)));
  EXPECT_NE(CampaignHash(a, ListTasks(a)), CampaignHash(b, ListTasks(b)));
}

TEST(ParseCampaign, NamesTheLineFieldValueAndRuleOfEachError) {
  EXPECT_EQ(ErrorOf("time_limt: 3\n"),
            "c.yaml:1: time_limt: unknown key (expected one of base, configurations, fly, keep, "
            "limits, maps, seeds, time_limit)");
  EXPECT_EQ(ErrorOf("time_limit: -1\n"), "c.yaml:1: time_limit = -1: must be > 0");
  EXPECT_EQ(ErrorOf("keep: some\n"), "c.yaml:1: keep = some: must be one of results, all");
  EXPECT_EQ(ErrorOf("seeds: [1, 1]\n"), "c.yaml:1: seeds[1] = 1: is given twice");
  EXPECT_EQ(ErrorOf("fly: yes\n"), "c.yaml:1: fly = yes: must be true or false");
  EXPECT_EQ(ErrorOf("maps: [nowhere]\nconfigurations: [{name: a, planner: rrtstar}]\n"),
            "c.yaml:1: maps[0] = nowhere: is not a built-in world (open_field, corridor, room) "
            "and no data folder was given");
  EXPECT_EQ(ErrorOf("fly: false\n"), "c.yaml: configurations: is required (at least one)");
  EXPECT_EQ(ErrorOf("configurations:\n  - name: a\n    planner: rrt\n"),
            "c.yaml:3: configurations[0].planner = rrt: must be one of rrtstar, rrtconnect, "
            "prmstar, bitstar, informedrrtstar");
  EXPECT_EQ(ErrorOf("configurations:\n  - {name: a, planner: rrtstar}\n"
                    "  - {name: a, planner: bitstar}\n"),
            "c.yaml:3: configurations[1].name = a: is given twice (names must be unique)");
  EXPECT_EQ(ErrorOf("configurations:\n  - name: a\n    planner: rrtstar\n    set:\n"
                    "      planner.iterations: 0\n"),
            "c.yaml:5: configurations[0].set.planner.iterations = 0: must be >= 1");
  EXPECT_EQ(ErrorOf("configurations:\n  - name: a\n    planner: rrtstar\n    set:\n"
                    "      sim.step: 0.1\n"),
            "c.yaml:5: configurations[0].set.sim.step = 0.1: only planner.* and optimizer.* keys "
            "may be set");
  EXPECT_EQ(ErrorOf("configurations:\n  - name: a\n    planner: rrtstar\n    set:\n"
                    "      planner.iteration: 3\n"),
            "c.yaml:5: configurations[0].set.planner.iteration: unknown key (expected one of "
            "convergence_ratio, convergence_window, iterations, length_search_tolerance, "
            "length_tracking_tolerance, motion_check_resolution, planner, robust_lengths, "
            "stop_rule, time_limit, uav_cost_weight, uav_tracking_tolerance, ugv_cost_weight)");
  EXPECT_EQ(ErrorOf("base:\n  sim:\n    step: -1\n"), "c.yaml:3: base.sim.step = -1: must be > 0");
  EXPECT_EQ(ErrorOf("base:\n  map: {path: x.bt}\n"),
            "c.yaml:2: base.map: unknown key (expected one of eval, optimizer, planner, robot, "
            "sim, tether)");
  EXPECT_EQ(ErrorOf("limits: {memory: 10}\n"), "c.yaml:1: limits.memory = 10: must be >= 64");
}

TEST(ParseIndexRange, ReadsOneIndexOrAnInclusiveRange) {
  EXPECT_EQ(ParseIndexRange("--index", "3", 5), std::make_pair(3, 3));
  EXPECT_EQ(ParseIndexRange("--index", "1-4", 5), std::make_pair(1, 4));
  EXPECT_THROW(ParseIndexRange("--index", "5", 5), InputError);
  EXPECT_THROW(ParseIndexRange("--index", "3-2", 5), InputError);
  EXPECT_THROW(ParseIndexRange("--index", "x", 5), InputError);
}

}  // namespace
}  // namespace marsupial::campaign
