#include "marsupial/eval/paper_tables.hpp"

#include <gtest/gtest.h>

namespace marsupial::eval {
namespace {

TEST(PaperTablesTest, HoldsTheFivePublishedRows) {
  ASSERT_EQ(PaperRows().size(), 5U);
  EXPECT_EQ(PaperRowNames(), "scenario1|scenario2|scenario3|teatro_rtta|teatro_ptr");
  const PaperMetrics s3 = FindPaperRow("scenario3")->figures;
  EXPECT_EQ(s3.sim_time, 803.0);
  EXPECT_EQ(s3.targets_reached, 20);
  EXPECT_EQ(s3.dist_uav, 65.21);
  EXPECT_EQ(s3.dist_ugv, 50.88);
  EXPECT_EQ(s3.tether_released, 40.11);
  EXPECT_EQ(s3.tether_collected, 37.68);
  const PaperMetrics ptr = FindPaperRow("teatro_ptr")->figures;
  EXPECT_EQ(ptr.targets_reached, 100);
  EXPECT_EQ(ptr.tether_released, 19.57);
  EXPECT_FALSE(FindPaperRow("scenario4").has_value());
}

TEST(PaperTablesTest, ComparisonShowsOursThePaperAndTheDifference) {
  PaperMetrics ours = FindPaperRow("scenario1")->figures;
  ours.sim_time = 554.0;
  ours.dist_uav = 50.05;
  const std::string table = FormatPaperComparison(ours, *FindPaperRow("scenario1"));
  EXPECT_NE(table.find("sim_time"), std::string::npos);
  EXPECT_NE(table.find("554.0"), std::string::npos);
  EXPECT_NE(table.find("504.0"), std::string::npos);
  EXPECT_NE(table.find("+50.0"), std::string::npos);
  EXPECT_NE(table.find("+9.9 %"), std::string::npos);   // 50/504
  EXPECT_NE(table.find("+10.0 %"), std::string::npos);  // 4.55/45.50
  EXPECT_NE(table.find("+0.00"), std::string::npos);    // unchanged rows
}

}  // namespace
}  // namespace marsupial::eval
