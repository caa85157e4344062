// CsvTable: a run folder's CSV file read whole, its columns looked up by header name.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace marsupial::eval::internal {

/// The header and cells of a CSV file with one header line and comma-separated cells (no quoting:
/// the run folder's files never quote).
class CsvTable {
 public:
  /// Reads `path`; throws InputError naming the file and line for a missing file, a missing
  /// header, or a row whose cell count differs from the header's. A last line without its line
  /// end (a run stopped while writing) is dropped; partial_line() names it.
  static CsvTable Read(const std::filesystem::path& path);
  /// The same over a file's text; `path` names it in errors.
  static CsvTable Parse(const std::string& text, const std::filesystem::path& path);

  std::size_t rows() const { return cells_.size(); }
  bool HasColumn(const std::string& name) const;
  /// The column's index; throws InputError naming the file and the column when it is absent.
  std::size_t Column(const std::string& name) const;
  /// The cell as a number ("nan", "inf" accepted); throws InputError naming file, line and column.
  double Number(std::size_t row, std::size_t column) const;
  const std::string& Text(std::size_t row, std::size_t column) const { return cells_[row][column]; }
  /// The cell as a finite number; throws InputError naming file, line and column otherwise.
  double Finite(std::size_t row, std::size_t column) const;
  /// The cell as a whole number in [low, high]; throws InputError naming file, line and column.
  int Integer(std::size_t row, std::size_t column, int low, int high) const;
  /// A whole column as numbers.
  std::vector<double> Numbers(const std::string& name) const;
  const std::filesystem::path& path() const { return path_; }
  /// The 1-based file line of a row.
  int Line(std::size_t row) const { return lines_[row]; }
  /// The 1-based line of a last row dropped because it was cut short; 0 when none was.
  int partial_line() const { return partial_line_; }

 private:
  std::filesystem::path path_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<int> lines_;  // 1-based file line of each row
  int partial_line_ = 0;
};

}  // namespace marsupial::eval::internal
