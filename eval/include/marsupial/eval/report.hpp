// RenderReportHtml: one self-contained report page from an embedded front end and a data blob.
#pragma once

#include <string>
#include <string_view>

namespace marsupial::eval {

/// Which front end of report/ a page carries, and so which data blob it draws.
enum class ReportPage {
  kRun,       ///< report/src/main.js: a run folder's report (docs/report.md).
  kCampaign,  ///< report/src/campaign.js: a campaign folder's report (docs/campaigns.md).
};

/// The report page: the front end `front_end` bundled from report/ at build time, inlined with
/// `data_json` (a JSON document in that front end's schema). The page needs no network and no
/// other file. `title` is plain text (escaped here); `data_json` must be valid JSON (not checked).
std::string RenderReportHtml(std::string_view title,
                             std::string_view data_json,
                             ReportPage front_end = ReportPage::kRun);

}  // namespace marsupial::eval
