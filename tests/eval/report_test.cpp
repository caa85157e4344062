// Tests of RenderReportHtml: the page carries its front end, the title and the data, safely.
#include "marsupial/eval/report.hpp"

#include <string>

#include <gtest/gtest.h>

namespace marsupial::eval {
namespace {

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(RenderReportHtml, FillsEverySlotOnce) {
  const std::string page = RenderReportHtml("run", R"({"title":"run"})");
  EXPECT_EQ(page.find("@MARSUPIAL_"), std::string::npos);
  EXPECT_EQ(page.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(
      page.find(R"(<script id="marsupial-data" type="application/json">{"title":"run"}</script>)"),
      std::string::npos);
  // The bundle (three.js, uPlot and the report code) is inlined, not linked.
  EXPECT_NE(page.find("marsupialReport"), std::string::npos);
  EXPECT_GT(page.size(), 100000u);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
}

TEST(RenderReportHtml, DataCannotCloseItsScriptElement) {
  const std::string page =
      RenderReportHtml("t", R"({"note":"</script><script>alert(1)</script>"})");
  // Exactly the template's two script elements are closed.
  EXPECT_EQ(Count(page, "</script>"), 2u);
  EXPECT_NE(page.find(R"(\u003c/script>\u003cscript>alert(1)\u003c/script>)"), std::string::npos);
}

TEST(RenderReportHtml, EscapesTheTitle) {
  const std::string page = RenderReportHtml("a<b & \"c\"", "{}");
  EXPECT_NE(page.find("<title>a&lt;b &amp; &quot;c&quot;</title>"), std::string::npos);
}

TEST(RenderReportHtml, SlotNamesInsideDataAreNotFilledAgain) {
  const std::string page = RenderReportHtml("@MARSUPIAL_DATA@", R"({"x":"@MARSUPIAL_BUNDLE@"})");
  EXPECT_NE(page.find("<title>@MARSUPIAL_DATA@</title>"), std::string::npos);
  EXPECT_NE(page.find(R"({"x":"@MARSUPIAL_BUNDLE@"})"), std::string::npos);
}

TEST(RenderReportHtml, EachPageCarriesItsOwnFrontEnd) {
  const std::string run = RenderReportHtml("t", "{}", ReportPage::kRun);
  const std::string campaign = RenderReportHtml("t", "{}", ReportPage::kCampaign);
  // report/src/campaign.js without three.js and uPlot; report/src/main.js with its 3D view.
  EXPECT_NE(campaign.find("marsupial campaign report:"), std::string::npos);
  EXPECT_EQ(run.find("marsupial campaign report:"), std::string::npos);
  EXPECT_NE(run.find("pos_3D"), std::string::npos);
  EXPECT_EQ(campaign.find("pos_3D"), std::string::npos);
  EXPECT_LT(campaign.size(), 50000u);
  EXPECT_GT(run.size(), 100000u);
  EXPECT_EQ(campaign.find("@MARSUPIAL_"), std::string::npos);
  EXPECT_NE(campaign.find(R"(<script id="marsupial-data" type="application/json">{}</script>)"),
            std::string::npos);
}

}  // namespace
}  // namespace marsupial::eval
