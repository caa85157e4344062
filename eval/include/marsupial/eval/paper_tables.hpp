// The reference paper's published run figures (Tables 4 and 5) and a run set beside them.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "marsupial/eval/metrics.hpp"

namespace marsupial::eval {

/// One published row: the run it describes and its figures.
struct PaperRow {
  std::string name;         ///< scenario1, scenario2, scenario3, teatro_rtta, teatro_ptr.
  std::string description;  ///< Which mission, map and winch mode the row was measured on.
  PaperMetrics figures;
};

/// Every published row, Table 4 (scenarios 1-3) then Table 5 (the theatre, first 100 waypoints).
const std::vector<PaperRow>& PaperRows();

/// The row called `name`, or none.
std::optional<PaperRow> FindPaperRow(std::string_view name);

/// The names of every row, joined by '|'.
std::string PaperRowNames();

/// A terminal table of `ours` beside the published row: figure, unit, ours, paper, difference.
std::string FormatPaperComparison(const PaperMetrics& ours, const PaperRow& paper);

}  // namespace marsupial::eval
