// Reads a run folder's CSV files with errors that name the file, line and column.
#include "csv_table.hpp"

#include <cerrno>
#include <cstdlib>
#include <fstream>
#include <sstream>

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
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string(), 0, "file", path.string(), "cannot be read");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();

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
    if (cells.size() != table.header_.size()) {
      if (!complete) break;  // the last row of a run stopped while writing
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

std::vector<double> CsvTable::Numbers(const std::string& name) const {
  const std::size_t column = Column(name);
  std::vector<double> values(rows());
  for (std::size_t r = 0; r < rows(); ++r) values[r] = Number(r, column);
  return values;
}

}  // namespace marsupial::eval::internal
