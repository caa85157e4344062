// summary.json: written and read back with its typed status, backend and winch mode.
#include "marsupial/eval/summary_file.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::eval {
namespace {

TEST(SummaryFile, ReadsBackWhatItWrote) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "summary_roundtrip.json";
  SummaryFile file;
  file.summary.status = sim::SimStatus::kDiverged;
  file.summary.message = "step 12: joint opened";
  file.summary.sim_time_s = 12.5;
  file.summary.wall_time_s = 0.25;
  file.summary.real_time_factor = NAN;  // not measured: null in the file
  file.summary.targets_total = 4;
  file.summary.targets_reached = 2;
  file.summary.backend = TetherBackend::kExact;
  file.summary.steps = 12500;
  file.summary.step_s = 0.001;
  file.summary.tether_step_max_s = 0.02;
  file.winch_mode = WinchMode::kPtr;
  file.summary.tracking = TrackingMode::kTrajectory;
  file.build = {.version = "9.9", .build_type = "Debug", .revision = "abc"};
  WriteSummaryFile(path, file);

  std::ifstream in(path);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("schema"), kSummarySchema);
  EXPECT_EQ(j.at("status"), "diverged");
  EXPECT_TRUE(j.at("real_time_factor").is_null());

  const SummaryFile back = ReadSummaryFile(path);
  EXPECT_EQ(back.summary.status, sim::SimStatus::kDiverged);
  EXPECT_EQ(back.summary.message, file.summary.message);
  EXPECT_DOUBLE_EQ(back.summary.sim_time_s, 12.5);
  EXPECT_TRUE(std::isnan(back.summary.real_time_factor));
  EXPECT_EQ(back.summary.targets_reached, 2);
  EXPECT_EQ(back.summary.steps, 12500);
  EXPECT_DOUBLE_EQ(back.summary.tether_step_max_s, 0.02);
  EXPECT_EQ(back.summary.backend, TetherBackend::kExact);
  EXPECT_EQ(back.winch_mode, WinchMode::kPtr);
  EXPECT_EQ(back.summary.tracking, TrackingMode::kTrajectory);
  EXPECT_EQ(back.build.revision, "abc");
}

TEST(SummaryFile, AnotherSchemaIsAnInputError) {
  const auto path = std::filesystem::path(::testing::TempDir()) / "summary_schema.json";
  std::ofstream(path) << R"({"schema": "marsupial-summary/0", "status": "completed"})";
  try {
    ReadSummaryFile(path);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "schema");
    EXPECT_EQ(e.value(), "marsupial-summary/0");
  }
}

}  // namespace
}  // namespace marsupial::eval
