// CsvRecorder: the run folder's CSV files (uav, ugv, events, tether), written as a run streams
// them.
#pragma once

#include <chrono>
#include <ostream>
#include <string>
#include <vector>

#include "marsupial/sim/recorder.hpp"

namespace marsupial::eval {

/// Writes uav.csv, ugv.csv, events.csv and tether.csv (columns in docs/formats.md) to four
/// streams, whole rows only, flushed at least once per second of wall time and by Flush().
class CsvRecorder final : public sim::Recorder {
 public:
  CsvRecorder(std::ostream& uav, std::ostream& ugv, std::ostream& events, std::ostream& tether);
  void Uav(const sim::UavRow& row) override;
  void Ugv(const sim::UgvRow& row) override;
  void Event(const sim::EventRow& row) override;
  void Tether(double t, const std::vector<sim::TetherJointRow>& joints) override;
  void Flush() override;

 private:
  void Write(std::ostream& out, const std::string& row);
  std::ostream* uav_;
  std::ostream* ugv_;
  std::ostream* events_;
  std::ostream* tether_;
  std::string buffer_;
  std::chrono::steady_clock::time_point last_flush_;
};

/// The header lines (with newline) of the four files.
extern const char* const kUavCsvHeader;
extern const char* const kUgvCsvHeader;
extern const char* const kEventsCsvHeader;
extern const char* const kTetherCsvHeader;

}  // namespace marsupial::eval
