// The report front ends embedded at build time: the esbuild bundles and the HTML template.
#pragma once

#include <string>
#include <string_view>

namespace marsupial::eval::internal {

/// The bundled JavaScript of report/src (three.js, uPlot and the report's own code).
std::string ReportBundle();
/// The bundled JavaScript of report/src/campaign.js (the campaign report; no three.js, no uPlot).
std::string CampaignReportBundle();
/// report/src/template.html with its @MARSUPIAL_TITLE@, @MARSUPIAL_DATA@, @MARSUPIAL_BUNDLE@ slots.
std::string_view ReportTemplate();

}  // namespace marsupial::eval::internal
