// Reads a run folder's configuration, mission, summary and recorded CSV files.
#include "marsupial/eval/run_folder.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"

#include "csv_table.hpp"

namespace marsupial::eval {
namespace {

using internal::CsvTable;

// What a reader needs beyond the file: the mission's size, and where notes go.
struct ReadContext {
  int waypoints = 0;  // the tracked waypoint is -1 (none) to waypoints (done)
  std::vector<std::string>* notes = nullptr;
};

CsvTable ReadTable(const std::filesystem::path& path, const ReadContext& context) {
  CsvTable table = CsvTable::Read(path);
  if (table.partial_line() > 0 && context.notes != nullptr) {
    context.notes->push_back(path.filename().string() + ": line " +
                             std::to_string(table.partial_line()) +
                             " cut short (a stopped run): read up to the last whole row");
  }
  return table;
}

std::vector<UavSample> ReadUav(const std::filesystem::path& path, const ReadContext& context) {
  const CsvTable table = ReadTable(path, context);
  const std::size_t c[] = {table.Column("t"),
                           table.Column("x"),
                           table.Column("y"),
                           table.Column("z"),
                           table.Column("vx"),
                           table.Column("vy"),
                           table.Column("vz"),
                           table.Column("target_x"),
                           table.Column("target_y"),
                           table.Column("target_z"),
                           table.Column("waypoint")};
  std::vector<UavSample> samples(table.rows());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    UavSample& s = samples[r];
    s.t = table.Finite(r, c[0]);
    s.p_WA = {table.Number(r, c[1]), table.Number(r, c[2]), table.Number(r, c[3])};
    s.v_WA = {table.Number(r, c[4]), table.Number(r, c[5]), table.Number(r, c[6])};
    s.p_target = {table.Number(r, c[7]), table.Number(r, c[8]), table.Number(r, c[9])};
    s.waypoint = table.Integer(r, c[10], -1, context.waypoints);
  }
  return samples;
}

std::vector<UgvSample> ReadUgv(const std::filesystem::path& path, const ReadContext& context) {
  const CsvTable table = ReadTable(path, context);
  const std::size_t c[] = {table.Column("t"),
                           table.Column("x"),
                           table.Column("y"),
                           table.Column("z"),
                           table.Column("yaw"),
                           table.Column("vx"),
                           table.Column("vy"),
                           table.Column("target_x"),
                           table.Column("target_y"),
                           table.Column("waypoint"),
                           table.Column("tether_length"),
                           table.Column("target_length"),
                           table.Column("tether_rate"),
                           table.Column("drum_angle")};
  std::vector<UgvSample> samples(table.rows());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    UgvSample& s = samples[r];
    s.t = table.Finite(r, c[0]);
    s.p_WG = {table.Number(r, c[1]), table.Number(r, c[2]), table.Number(r, c[3])};
    s.yaw = table.Number(r, c[4]);
    s.v_WG = {table.Number(r, c[5]), table.Number(r, c[6]), 0.0};
    s.p_target = {table.Number(r, c[7]), table.Number(r, c[8]), s.p_WG.z()};
    s.waypoint = table.Integer(r, c[9], -1, context.waypoints);
    s.tether_length = table.Number(r, c[10]);
    s.length_target = table.Number(r, c[11]);
    s.length_rate = table.Number(r, c[12]);
    s.drum_angle = table.Number(r, c[13]);
  }
  return samples;
}

// Far above any tether: 18.95 m of 0.15 m elements is 127 joints.
constexpr int kMaxJoints = 1000000;

// One frame per recorded time; a row starting at joint 0 opens a new frame.
std::vector<TetherFrame> ReadTether(const std::filesystem::path& path, const ReadContext& context) {
  const CsvTable table = ReadTable(path, context);
  const std::size_t c[] = {table.Column("t"),
                           table.Column("joint"),
                           table.Column("x"),
                           table.Column("y"),
                           table.Column("z"),
                           table.Column("tension"),
                           table.Column("on_drum")};
  std::vector<TetherFrame> frames;
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const double t = table.Finite(r, c[0]);
    const int joint = table.Integer(r, c[1], 0, kMaxJoints);
    if (frames.empty() || joint == 0 || frames.back().t != t) {
      TetherFrame frame;
      frame.t = t;
      frames.push_back(std::move(frame));
    }
    TetherFrame& f = frames.back();
    f.p_WJ.emplace_back(table.Number(r, c[2]), table.Number(r, c[3]), table.Number(r, c[4]));
    f.tension.push_back(table.Number(r, c[5]));
    f.on_drum.push_back(table.Number(r, c[6]) != 0.0);
  }
  return frames;
}

std::vector<Event> ReadEvents(const std::filesystem::path& path, const ReadContext& context) {
  const CsvTable table = ReadTable(path, context);
  const std::size_t t = table.Column("t");
  const std::size_t kind = table.Column("event");
  const std::size_t waypoint = table.Column("waypoint");
  const std::size_t detail = table.Column("detail");
  std::vector<Event> events(table.rows());
  for (std::size_t r = 0; r < table.rows(); ++r) {
    const std::string& name = table.Text(r, kind);
    const std::optional<sim::SimEvent> event = EnumFromName<sim::SimEvent>(name);
    if (!event) {
      throw InputError(path.string(), table.Line(r), "event", name, EnumRule<sim::SimEvent>());
    }
    events[r] = {.t = table.Finite(r, t),
                 .kind = *event,
                 .waypoint = table.Integer(r, waypoint, -1, context.waypoints),
                 .detail = table.Text(r, detail)};
  }
  return events;
}

// The outlet at each tether frame, from the UGV row nearest in time.
void AttachOutlets(const Scenario& config, Recording& recording) {
  if (recording.ugv.empty()) return;
  for (TetherFrame& frame : recording.tether) {
    const auto after = std::lower_bound(
        recording.ugv.begin(), recording.ugv.end(), frame.t, [](const UgvSample& s, double t) {
          return s.t < t;
        });
    const UgvSample& s = after == recording.ugv.end() ? recording.ugv.back() : *after;
    frame.p_WO = UgvPointInWorld(s.p_WG, s.yaw, config.robot.winch.p_GO);
  }
}

void RequireFile(const std::filesystem::path& path) {
  if (!std::filesystem::exists(path)) {
    throw InputError(
        path.string(), 0, "file", path.filename().string(), "missing from the run folder");
  }
}

}  // namespace

RunFolder LoadRunFolder(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) {
    throw InputError(dir.string(), 0, "folder", dir.string(), "must be a run folder");
  }
  RunFolder run;
  run.dir = dir;
  for (const char* name :
       {"config.yaml", "mission.yaml", "uav.csv", "ugv.csv", "tether.csv", "events.csv"}) {
    RequireFile(dir / name);
  }
  run.config = LoadScenario(dir / "config.yaml");
  run.mission = LoadMission(dir / "mission.yaml");
  if (std::filesystem::exists(dir / "summary.json"))
    run.summary = ReadSummaryFile(dir / "summary.json");
  const ReadContext context{.waypoints = static_cast<int>(run.mission.waypoints.size()),
                            .notes = &run.notes};
  run.recording.uav = ReadUav(dir / "uav.csv", context);
  run.recording.ugv = ReadUgv(dir / "ugv.csv", context);
  run.recording.tether = ReadTether(dir / "tether.csv", context);
  run.recording.events = ReadEvents(dir / "events.csv", context);
  AttachOutlets(run.config, run.recording);
  return run;
}

}  // namespace marsupial::eval
