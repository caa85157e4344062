// Reads a run folder's CSV files with errors that name the file, line and column.
#include "csv_table.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <system_error>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::eval::internal {
namespace {

std::vector<std::string> SplitCells(const std::string& line) {
  std::vector<std::string> cells;
  std::string::size_type begin = 0;
  while (true) {
    const auto comma = line.find(',', begin);
    cells.push_back(line.substr(begin, comma - begin));
    if (comma == std::string::npos) break;
    begin = comma + 1;
  }
  return cells;
}

}  // namespace

CsvTable CsvTable::Read(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw InputError(path.string(), 0, "file", path.filename().string(), "must be a regular file");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "file", path.string(), "cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  return Parse(buffer.str(), path);
}

CsvTable CsvTable::Parse(const std::string& text, const std::filesystem::path& path) {
  CsvTable table;
  table.path_ = path;
  std::size_t at = 0;
  int line_number = 0;
  bool have_header = false;
  while (at < text.size()) {
    const auto end = text.find('\n', at);
    const bool complete = end != std::string::npos;
    std::string line = text.substr(at, complete ? end - at : std::string::npos);
    at = complete ? end + 1 : text.size();
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::vector<std::string> cells = SplitCells(line);
    if (!have_header) {
      table.header_ = std::move(cells);
      have_header = true;
      continue;
    }
    // Every row is written with its line end: a last line without one was cut short.
    if (!complete) {
      table.partial_line_ = line_number;
      break;
    }
    if (cells.size() != table.header_.size()) {
      throw InputError(path.string(),
                       line_number,
                       "row",
                       std::to_string(cells.size()) + " cells",
                       "must have the header's " + std::to_string(table.header_.size()) + " cells");
    }
    table.cells_.push_back(std::move(cells));
    table.lines_.push_back(line_number);
  }
  if (!have_header) throw InputError(path.string(), 1, "header", "", "must name the columns");
  return table;
}

bool CsvTable::HasColumn(const std::string& name) const {
  for (const std::string& h : header_) {
    if (h == name) return true;
  }
  return false;
}

std::size_t CsvTable::Column(const std::string& name) const {
  for (std::size_t i = 0; i < header_.size(); ++i) {
    if (header_[i] == name) return i;
  }
  throw InputError(path_.string(), 1, "header", name, "column missing");
}

double CsvTable::Number(std::size_t row, std::size_t column) const {
  const std::string& text = cells_[row][column];
  char* end = nullptr;
  errno = 0;
  const double value = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || errno == ERANGE) {
    throw InputError(path_.string(), lines_[row], header_[column], text, "must be a number");
  }
  return value;
}

double CsvTable::Finite(std::size_t row, std::size_t column) const {
  const double value = Number(row, column);
  if (!std::isfinite(value)) {
    throw InputError(
        path_.string(), lines_[row], header_[column], cells_[row][column], "must be finite");
  }
  return value;
}

int CsvTable::Integer(std::size_t row, std::size_t column, int low, int high) const {
  const double value = Number(row, column);
  if (!(value >= low && value <= high && value == std::floor(value))) {
    throw InputError(
        path_.string(),
        lines_[row],
        header_[column],
        cells_[row][column],
        "must be a whole number from " + std::to_string(low) + " to " + std::to_string(high));
  }
  return static_cast<int>(value);
}

std::vector<double> CsvTable::Numbers(const std::string& name) const {
  const std::size_t column = Column(name);
  std::vector<double> values(rows());
  for (std::size_t r = 0; r < rows(); ++r) values[r] = Number(r, column);
  return values;
}

}  // namespace marsupial::eval::internal
