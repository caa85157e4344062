// The report front end embedded at build time: the esbuild bundle and the HTML template.
#pragma once

#include <string>
#include <string_view>

namespace marsupial::eval::internal {

/// The bundled JavaScript of report/src (three.js, uPlot and the report's own code).
std::string ReportBundle();
/// report/src/template.html with its @MARSUPIAL_TITLE@, @MARSUPIAL_DATA@, @MARSUPIAL_BUNDLE@ slots.
std::string_view ReportTemplate();

}  // namespace marsupial::eval::internal
