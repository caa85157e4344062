#include "marsupial/eval/paper_tables.hpp"

#include <fmt/format.h>

namespace marsupial::eval {
namespace {

PaperMetrics Figures(double sim_time,
                     int targets,
                     double dist_uav,
                     double dist_ugv,
                     double released,
                     double collected) {
  PaperMetrics m;
  m.sim_time = sim_time;
  m.targets_reached = targets;
  m.targets_total = targets;
  m.dist_uav = dist_uav;
  m.dist_ugv = dist_ugv;
  m.tether_released = released;
  m.tether_collected = collected;
  return m;
}

void AddRow(std::string& out,
            std::string_view figure,
            std::string_view unit,
            double ours,
            double paper,
            int decimals) {
  const double difference = ours - paper;
  const std::string percent =
      paper != 0.0 ? fmt::format("{:+.1f} %", 100.0 * difference / paper) : std::string("-");
  out += fmt::format("{:<18} {:<4} {:>10.{}f} {:>10.{}f} {:>+10.{}f} {:>9}\n",
                     figure,
                     unit,
                     ours,
                     decimals,
                     paper,
                     decimals,
                     difference,
                     decimals,
                     percent);
}

}  // namespace

const std::vector<PaperRow>& PaperRows() {
  static const std::vector<PaperRow> rows = {
      {"scenario1",
       "Table 4, missions/test1.yaml, flat ground",
       Figures(504, 20, 45.50, 0.25, 23.64, 22.08)},
      {"scenario2",
       "Table 4, missions/test2.yaml, flat ground",
       Figures(765, 20, 6.99, 49.99, 14.09, 11.65)},
      {"scenario3",
       "Table 4, missions/test3.yaml, flat ground",
       Figures(803, 20, 65.21, 50.88, 40.11, 37.68)},
      {"teatro_rtta",
       "Table 5, first 100 waypoints of missions/teatro_mission.yaml, rtta",
       Figures(628, 100, 33.92, 16.45, 17.91, 7.54)},
      {"teatro_ptr",
       "Table 5, first 100 waypoints of missions/teatro_mission.yaml, ptr",
       Figures(609, 100, 33.96, 16.41, 19.57, 8.40)},
  };
  return rows;
}

std::optional<PaperRow> FindPaperRow(std::string_view name) {
  for (const PaperRow& row : PaperRows()) {
    if (row.name == name) return row;
  }
  return std::nullopt;
}

std::string PaperRowNames() {
  std::string names;
  for (const PaperRow& row : PaperRows()) {
    names += names.empty() ? "" : "|";
    names += row.name;
  }
  return names;
}

std::string FormatPaperComparison(const PaperMetrics& ours, const PaperRow& paper) {
  const PaperMetrics& p = paper.figures;
  std::string out = fmt::format("beside the paper: {} ({})\n", paper.name, paper.description);
  out += fmt::format("{:<18} {:<4} {:>10} {:>10} {:>10} {:>9}\n",
                     "figure",
                     "unit",
                     "this run",
                     "paper",
                     "difference",
                     "");
  AddRow(out, "sim_time", "s", ours.sim_time, p.sim_time, 1);
  AddRow(out, "targets", "", ours.targets_reached, p.targets_reached, 0);
  AddRow(out, "dist_uav", "m", ours.dist_uav, p.dist_uav, 2);
  AddRow(out, "dist_ugv", "m", ours.dist_ugv, p.dist_ugv, 2);
  AddRow(out, "tether_released", "m", ours.tether_released, p.tether_released, 2);
  AddRow(out, "tether_collected", "m", ours.tether_collected, p.tether_collected, 2);
  return out;
}

}  // namespace marsupial::eval
