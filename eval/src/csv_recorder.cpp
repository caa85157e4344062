// CsvRecorder: the run folder's CSV files, one whole row per write.
#include "marsupial/eval/csv_recorder.hpp"

#include <array>
#include <charconv>
#include <iterator>
#include <string_view>
#include <system_error>

#include <fmt/format.h>

namespace marsupial::eval {
namespace {

// CSV text built field by field: numbers as printf's %d and %.*f write them.
class CsvRows {
 public:
  CsvRows& Fixed(double value, int precision) {
    Separate();
    std::array<char, 64> buffer{};
    const auto [end, error] = std::to_chars(
        buffer.data(), buffer.data() + buffer.size(), value, std::chars_format::fixed, precision);
    if (error == std::errc()) {
      text_.append(buffer.data(), static_cast<std::size_t>(end - buffer.data()));
    } else {
      fmt::format_to(std::back_inserter(text_), "{:.{}f}", value, precision);
    }
    return *this;
  }
  CsvRows& Integer(long long value) {
    Separate();
    std::array<char, 24> buffer{};
    const auto [end, error] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    text_.append(buffer.data(), static_cast<std::size_t>(end - buffer.data()));
    return *this;
  }
  CsvRows& Text(std::string_view value) {
    Separate();
    text_ += value;
    return *this;
  }
  CsvRows& EndRow() {
    text_ += '\n';
    row_begins_ = true;
    return *this;
  }
  const std::string& text() const { return text_; }

 private:
  void Separate() {
    if (!row_begins_) text_ += ',';
    row_begins_ = false;
  }
  std::string text_;
  bool row_begins_ = true;
};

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
  CsvRows row;
  row.Fixed(r.t, 3);
  for (int a = 0; a < 3; ++a) row.Fixed(r.p_WA[a], 6);
  for (int a = 0; a < 3; ++a) row.Fixed(r.v_WA[a], 6);
  for (int a = 0; a < 3; ++a) row.Fixed(r.a_WA[a], 5);
  row.Fixed(r.q_WA.w(), 6).Fixed(r.q_WA.x(), 6).Fixed(r.q_WA.y(), 6).Fixed(r.q_WA.z(), 6);
  for (int a = 0; a < 3; ++a) row.Fixed(r.target[a], 6);
  row.Integer(r.waypoint).Fixed(r.thrust, 4).Fixed(r.tension, 4).Integer(r.airborne ? 1 : 0);
  Write(*uav_, row.EndRow().text());
}

void CsvRecorder::Ugv(const sim::UgvRow& r) {
  CsvRows row;
  row.Fixed(r.t, 3).Fixed(r.p_WG.x(), 6).Fixed(r.p_WG.y(), 6).Fixed(r.p_WG.z(), 6);
  row.Fixed(r.yaw, 6).Fixed(r.v_WG.x(), 6).Fixed(r.v_WG.y(), 6).Fixed(r.yaw_rate, 6);
  row.Fixed(r.target.x(), 6).Fixed(r.target.y(), 6).Fixed(r.target_yaw, 6).Integer(r.waypoint);
  row.Fixed(r.tether_length, 6).Fixed(r.tether_rate, 6).Fixed(r.drum_angle, 6);
  row.Fixed(r.target_length, 6).Fixed(r.tension_uav, 4).Fixed(r.tension_drum, 4);
  Write(*ugv_, row.Integer(r.tether_contacts).EndRow().text());
}

void CsvRecorder::Event(const sim::EventRow& r) {
  std::string detail = r.detail;
  for (char& c : detail) {
    if (c == ',' || c == '\n' || c == '\r') c = ' ';
  }
  CsvRows row;
  row.Fixed(r.t, 3).Text(EnumName(r.event)).Integer(r.waypoint).Fixed(r.value, 6).Text(detail);
  Write(*events_, row.EndRow().text());
}

void CsvRecorder::Tether(double t, const std::vector<sim::TetherJointRow>& joints) {
  CsvRows time;
  time.Fixed(t, 3);
  CsvRows rows;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const sim::TetherJointRow& j = joints[k];
    rows.Text(time.text()).Integer(static_cast<long long>(k));
    rows.Fixed(j.p_W.x(), 6).Fixed(j.p_W.y(), 6).Fixed(j.p_W.z(), 6).Fixed(j.tension, 4);
    rows.Integer(j.on_drum ? 1 : 0).Fixed(j.rest_length, 6).EndRow();
  }
  Write(*tether_, rows.text());
}

void CsvRecorder::Flush() {
  uav_->flush();
  ugv_->flush();
  events_->flush();
  tether_->flush();
  last_flush_ = std::chrono::steady_clock::now();
}

}  // namespace marsupial::eval
