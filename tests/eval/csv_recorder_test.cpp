// Tests of CsvRecorder: each row as printf's fixed notation writes it, whatever the magnitude.
#include "marsupial/eval/csv_recorder.hpp"

#include <array>
#include <cstdio>
#include <initializer_list>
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

// Each value as `format` writes it, comma-separated.
std::string Fields(const char* format, std::initializer_list<double> values) {
  std::string out;
  for (const double value : values) out += (out.empty() ? "" : ",") + Printf(format, value);
  return out;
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

// The files' rows as the printf formats of their columns write them.
TEST(CsvRecorder, UavUgvAndEventRowsReadAsPrintfWritesThem) {
  std::ostringstream uav;
  std::ostringstream ugv;
  std::ostringstream events;
  std::ostringstream tether;
  sim::UavRow a;
  a.t = 12.3456;
  a.p_WA = {1.5, -2.25, 3.0000004};
  a.v_WA = {0.1, -0.2, 0.3};
  a.a_WA = {-0.000004, 9.81, 1e-7};
  a.q_WA = Eigen::Quaterniond(0.5, 0.5, -0.5, 0.5);
  a.target = {1.0, 2.0, 3.0};
  a.waypoint = 7;
  a.thrust = 14.715;
  a.tension = 2.00005;
  a.airborne = true;
  sim::UgvRow g;
  g.t = 0.001;
  g.p_WG = {-1.0, 2.5, 0.0};
  g.yaw = 3.14159265;
  g.waypoint = -1;
  g.tether_length = 12.3456789;
  g.tension_drum = 65.43215;
  g.tether_contacts = 31;
  {
    CsvRecorder recorder(uav, ugv, events, tether);
    recorder.Uav(a);
    recorder.Ugv(g);
    recorder.Event({.t = 4.5,
                    .event = sim::SimEvent::kTakeoff,
                    .waypoint = 2,
                    .value = 0.25,
                    .detail = "a, b\nc"});
    recorder.Flush();
  }
  const Eigen::Vector3d& p = a.p_WA;
  const Eigen::Vector3d& v = a.v_WA;
  const Eigen::Quaterniond& q = a.q_WA;
  EXPECT_EQ(uav.str(),
            std::string(kUavCsvHeader) + Fields("%.3f", {a.t}) + "," +
                Fields("%.6f", {p.x(), p.y(), p.z(), v.x(), v.y(), v.z()}) + "," +
                Fields("%.5f", {a.a_WA.x(), a.a_WA.y(), a.a_WA.z()}) + "," +
                Fields("%.6f", {q.w(), q.x(), q.y(), q.z(), 1.0, 2.0, 3.0}) + ",7," +
                Fields("%.4f", {a.thrust, a.tension}) + ",1\n");
  EXPECT_EQ(ugv.str(),
            std::string(kUgvCsvHeader) + Fields("%.3f", {g.t}) + "," +
                Fields("%.6f", {-1.0, 2.5, 0.0, g.yaw, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0}) + ",-1," +
                Fields("%.6f", {g.tether_length, 0.0, 0.0, 0.0}) + "," +
                Fields("%.4f", {0.0, g.tension_drum}) + ",31\n");
  EXPECT_EQ(events.str(), std::string(kEventsCsvHeader) + "4.500,takeoff,2,0.250000,a  b c\n");
}

}  // namespace
}  // namespace marsupial::eval
