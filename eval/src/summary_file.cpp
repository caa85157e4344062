// summary.json: the simulation's summary with typed status, backend and winch mode.
#include "marsupial/eval/summary_file.hpp"

#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/input_error.hpp"

#include "json_fields.hpp"

namespace marsupial::eval {

void WriteSummaryFile(const std::filesystem::path& path, const SummaryFile& file) {
  const sim::SimSummary& s = file.summary;
  const nlohmann::ordered_json j = {
      {"schema", kSummarySchema},
      {"status", std::string(EnumName(s.status))},
      {"message", s.message},
      {"sim_time", s.sim_time_s},
      {"wall_time", s.wall_time_s},
      {"real_time_factor", s.real_time_factor},
      {"targets_reached", s.targets_reached},
      {"targets_missed", s.targets_missed},
      {"targets_total", s.targets_total},
      {"backend", std::string(EnumName(s.backend))},
      {"step", s.step_s},
      {"steps", s.steps},
      {"tether_step_min", s.tether_step_min_s},
      {"tether_step_max", s.tether_step_max_s},
      {"winch_mode", std::string(EnumName(file.winch_mode))},
      {"tracking", std::string(EnumName(s.tracking))},
      {"build", internal::BuildJson(file.build)},
  };
  WriteFileAtomically(path, j.dump(2) + "\n");
}

SummaryFile ReadSummaryFile(const std::filesystem::path& path) {
  const internal::JsonFile j(path, kSummarySchema);
  SummaryFile file;
  sim::SimSummary& s = file.summary;
  s.status = j.Enum<sim::SimStatus>("status");
  s.message = j.Text("message");
  s.sim_time_s = j.Number("sim_time");
  s.wall_time_s = j.Number("wall_time");
  s.real_time_factor = j.Number("real_time_factor");
  constexpr long long kMaxTargets = 1000000000;
  s.targets_reached = static_cast<int>(j.Count("targets_reached", kMaxTargets));
  s.targets_missed = static_cast<int>(j.Count("targets_missed", kMaxTargets));
  s.targets_total = static_cast<int>(j.Count("targets_total", kMaxTargets));
  s.backend = j.Enum<TetherBackend>("backend");
  s.step_s = j.Number("step");
  s.steps = j.Count("steps", 1LL << 53);
  s.tether_step_min_s = j.Number("tether_step_min");
  s.tether_step_max_s = j.Has("tether_step_max") ? j.Number("tether_step_max") : s.step_s;
  file.winch_mode = j.Enum<WinchMode>("winch_mode");
  s.tracking = j.Enum<TrackingMode>("tracking");
  file.build = j.Build();
  return file;
}

}  // namespace marsupial::eval
