// CsvRecorder: the run folder's CSV files, one whole row per write.
#include "marsupial/eval/csv_recorder.hpp"

#include <array>
#include <charconv>
#include <iterator>
#include <system_error>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace marsupial::eval {
namespace {

// Appends `value` with `precision` decimals, as printf's %.*f writes it.
void AppendFixed(std::string& out, double value, int precision) {
  std::array<char, 64> buffer{};
  const auto [end, error] = std::to_chars(
      buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed, precision);
  if (error == std::errc()) {
    out.append(buffer.data(), end);
  } else {
    fmt::format_to(std::back_inserter(out), "{:.{}f}", value, precision);
  }
}

}  // namespace

const char* const kUavCsvHeader =
    "t,x,y,z,vx,vy,vz,ax,ay,az,qw,qx,qy,qz,target_x,target_y,target_z,waypoint,thrust,tension,"
    "airborne\n";
const char* const kUgvCsvHeader =
    "t,x,y,z,yaw,vx,vy,yaw_rate,target_x,target_y,target_yaw,waypoint,tether_length,tether_rate,"
    "drum_angle,target_length,tension_uav,tension_drum,tether_contacts\n";
const char* const kEventsCsvHeader = "t,event,waypoint,value,detail\n";
const char* const kTetherCsvHeader = "t,joint,x,y,z,tension,on_drum,rest_length\n";

CsvRecorder::CsvRecorder(std::ostream& uav,
                         std::ostream& ugv,
                         std::ostream& events,
                         std::ostream& tether)
    : uav_(&uav),
      ugv_(&ugv),
      events_(&events),
      tether_(&tether),
      last_flush_(std::chrono::steady_clock::now()) {
  Write(*uav_, kUavCsvHeader);
  Write(*ugv_, kUgvCsvHeader);
  Write(*events_, kEventsCsvHeader);
  Write(*tether_, kTetherCsvHeader);
  Flush();
}

void CsvRecorder::Write(std::ostream& out, const std::string& row) {
  out.write(row.data(), static_cast<std::streamsize>(row.size()));
  const auto now = std::chrono::steady_clock::now();
  if (now - last_flush_ > std::chrono::milliseconds(500)) Flush();
}

void CsvRecorder::Uav(const sim::UavRow& r) {
  Write(*uav_,
        fmt::format(
            FMT_COMPILE("{:.3f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.5f},{:.5f},{:.5f},"
                        "{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{},{:.4f},{:.4f},{}\n"),
            r.t,
            r.p_WA.x(),
            r.p_WA.y(),
            r.p_WA.z(),
            r.v_WA.x(),
            r.v_WA.y(),
            r.v_WA.z(),
            r.a_WA.x(),
            r.a_WA.y(),
            r.a_WA.z(),
            r.q_WA.w(),
            r.q_WA.x(),
            r.q_WA.y(),
            r.q_WA.z(),
            r.target.x(),
            r.target.y(),
            r.target.z(),
            r.waypoint,
            r.thrust,
            r.tension,
            r.airborne ? 1 : 0));
}

void CsvRecorder::Ugv(const sim::UgvRow& r) {
  Write(*ugv_,
        fmt::format(
            FMT_COMPILE(
                "{:.3f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},{:.6f},"
                "{},{:.6f},{:.6f},{:.6f},{:.6f},{:.4f},{:.4f},{}\n"),
            r.t,
            r.p_WG.x(),
            r.p_WG.y(),
            r.p_WG.z(),
            r.yaw,
            r.v_WG.x(),
            r.v_WG.y(),
            r.yaw_rate,
            r.target.x(),
            r.target.y(),
            r.target_yaw,
            r.waypoint,
            r.tether_length,
            r.tether_rate,
            r.drum_angle,
            r.target_length,
            r.tension_uav,
            r.tension_drum,
            r.tether_contacts));
}

void CsvRecorder::Event(const sim::EventRow& r) {
  std::string detail = r.detail;
  for (char& c : detail) {
    if (c == ',' || c == '\n' || c == '\r') c = ' ';
  }
  Write(
      *events_,
      fmt::format("{:.3f},{},{},{:.6f},{}\n", r.t, EnumName(r.event), r.waypoint, r.value, detail));
}

void CsvRecorder::Tether(double t, const std::vector<sim::TetherJointRow>& joints) {
  std::string rows;
  std::string time;
  AppendFixed(time, t, 3);
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const sim::TetherJointRow& j = joints[k];
    rows += time;
    fmt::format_to(std::back_inserter(rows), FMT_COMPILE(",{},"), k);
    AppendFixed(rows, j.p_W.x(), 6);
    rows += ',';
    AppendFixed(rows, j.p_W.y(), 6);
    rows += ',';
    AppendFixed(rows, j.p_W.z(), 6);
    rows += ',';
    AppendFixed(rows, j.tension, 4);
    rows += j.on_drum ? ",1," : ",0,";
    AppendFixed(rows, j.rest_length, 6);
    rows += '\n';
  }
  Write(*tether_, rows);
}

void CsvRecorder::Flush() {
  uav_->flush();
  ugv_->flush();
  events_->flush();
  tether_->flush();
  last_flush_ = std::chrono::steady_clock::now();
}

}  // namespace marsupial::eval
