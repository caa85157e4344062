// RenderReportHtml: one self-contained report page from the embedded front end and a data blob.
#pragma once

#include <string>
#include <string_view>

namespace marsupial::eval {

/// The report page: the front end bundled from report/ at build time, inlined with `data_json`
/// (a JSON document in the schema of docs/report.md). The page needs no network and no other file.
/// `title` is plain text (escaped here); `data_json` must be valid JSON (not checked).
std::string RenderReportHtml(std::string_view title, std::string_view data_json);

}  // namespace marsupial::eval
