// Fills the report template with the embedded bundle, the title and the data blob.
#include "marsupial/eval/report.hpp"

#include <array>
#include <cassert>

#include "report_assets.hpp"

namespace marsupial::eval {
namespace {

std::string EscapeHtml(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

// Inside <script>, "</script" or "<!--" would end or confuse the element. In JSON, '<' can only
// occur inside strings, where \u003c means the same character.
std::string EscapeScriptJson(std::string_view json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace

std::string RenderReportHtml(std::string_view title,
                             std::string_view data_json,
                             ReportPage front_end) {
  const std::string_view page = internal::ReportTemplate();
  const std::string bundle = front_end == ReportPage::kCampaign ? internal::CampaignReportBundle()
                                                                : internal::ReportBundle();
  const std::string slots[][2] = {
      {"@MARSUPIAL_TITLE@", EscapeHtml(title)},
      {"@MARSUPIAL_DATA@", EscapeScriptJson(data_json)},
      {"@MARSUPIAL_BUNDLE@", bundle},
  };
  // Each slot is replaced where it stands in the template, so no filled text is searched again.
  std::string out;
  out.reserve(page.size() + bundle.size() + data_json.size() + title.size());
  std::size_t at = 0;
  while (at < page.size()) {
    std::size_t next = std::string_view::npos;
    const std::string* fill = nullptr;
    std::size_t slot_size = 0;
    for (const auto& slot : slots) {
      const std::size_t found = page.find(slot[0], at);
      if (found < next) {
        next = found;
        fill = &slot[1];
        slot_size = slot[0].size();
      }
    }
    if (fill == nullptr) {
      out.append(page.substr(at));
      break;
    }
    out.append(page.substr(at, next - at));
    out.append(*fill);
    at = next + slot_size;
  }
  return out;
}

}  // namespace marsupial::eval
