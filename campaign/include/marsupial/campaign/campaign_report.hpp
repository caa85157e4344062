// The campaign report: success rates, figure distributions and failures of a campaign folder.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "marsupial/campaign/merge.hpp"
#include "marsupial/campaign/task_result.hpp"

namespace marsupial::campaign {

/// Whether the report counts a task as failed: it has no result, or a status other than solved
/// and validated (a flown plan that is not validated fails).
bool IsFailure(const std::optional<TaskResult>& result);

/// Success counts of the tasks of one map and configuration.
struct GroupRates {
  std::string map;  ///< Empty for a configuration over all maps.
  std::string configuration;
  int tasks = 0;      ///< Tasks of the group, missing ones included.
  int solved = 0;     ///< Tasks whose plan was solved (figure `solved` = 1), flown or not.
  int flown = 0;      ///< Tasks to be flown (`fly`), solved or not.
  int validated = 0;  ///< Tasks validated.
  int failures = 0;   ///< Tasks for which IsFailure holds.
};

/// One GroupRates per map and configuration that has tasks (maps, then configurations, in task
/// order), then, when there is more than one map, one per configuration over all maps.
std::vector<GroupRates> RatesByMapAndConfiguration(const FolderResults& results);

/// A figure the report draws as box plots, with its unit.
struct ReportFigure {
  std::string_view name;  ///< A kFigureColumns name.
  std::string_view unit;
  std::string_view title;
};

/// The figures the report plots, in order; one with no value in any task is left out.
inline constexpr std::array<ReportFigure, 10> kReportFigures{{
    {"planning_time", "s", "planning time (unsolved tasks: the whole search)"},
    {"optimization_time", "s", "optimisation time"},
    {"uav_length", "m", "UAV path length"},
    {"ugv_length", "m", "UGV path length"},
    {"duration", "s", "planned duration"},
    {"clearance_uav", "m", "planned UAV clearance"},
    {"clearance_tether", "m", "planned tether clearance"},
    {"tether_length_max", "m", "longest planned tether"},
    {"sim_clearance_tether", "m", "simulated tether clearance"},
    {"catenary_deviation_max", "m", "largest deviation from the planned catenary"},
}};

/// The report's data blob: JSON in the schema `marsupial-campaign-report/1` (docs/campaigns.md).
std::string FormatCampaignReportData(const FolderResults& results);

/// The campaign's report.html: the campaign front end of report/ with FormatCampaignReportData.
std::string RenderCampaignReport(const FolderResults& results);

}  // namespace marsupial::campaign
