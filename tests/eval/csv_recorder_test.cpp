// Tests of CsvRecorder: each row as printf's fixed notation writes it, whatever the magnitude.
#include "marsupial/eval/csv_recorder.hpp"

#include <array>
#include <cstdio>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace marsupial::eval {
namespace {

std::string Printf(const char* format, double value) {
  std::array<char, 512> buffer{};
  std::snprintf(buffer.data(), buffer.size(), format, value);
  return buffer.data();
}

TEST(CsvRecorder, TetherRowsReadAsPrintfWritesThem) {
  std::ostringstream uav;
  std::ostringstream ugv;
  std::ostringstream events;
  std::ostringstream tether;
  {
    CsvRecorder recorder(uav, ugv, events, tether);
    std::vector<sim::TetherJointRow> joints(3);
    joints[0] = {.p_W = {1.2345675, -1e-9, 2.0000005}, .tension = 12.34565, .rest_length = 0.15};
    joints[1] = {.p_W = {-3.25e7, 1e300, -0.5}, .tension = 0.0, .on_drum = true};
    joints[2] = {.p_W = {0.1, 0.2, 0.3}, .tension = 1e-5, .rest_length = 0.123456789};
    recorder.Tether(740.0005, joints);
    recorder.Flush();
  }
  std::string expected = kTetherCsvHeader;
  const std::string t = Printf("%.3f", 740.0005);
  expected += t + ",0," + Printf("%.6f", 1.2345675) + "," + Printf("%.6f", -1e-9) + "," +
              Printf("%.6f", 2.0000005) + "," + Printf("%.4f", 12.34565) + ",0," +
              Printf("%.6f", 0.15) + "\n";
  expected += t + ",1," + Printf("%.6f", -3.25e7) + "," + Printf("%.6f", 1e300) + "," +
              Printf("%.6f", -0.5) + ",0.0000,1,0.000000\n";
  expected += t + ",2,0.100000,0.200000,0.300000," + Printf("%.4f", 1e-5) + ",0," +
              Printf("%.6f", 0.123456789) + "\n";
  EXPECT_EQ(tether.str(), expected);
  EXPECT_NE(tether.str().find(",-0.000000,"), std::string::npos);
}

}  // namespace
}  // namespace marsupial::eval
