// TaskResult: how one task ended and its figures; the task folder's result.json.
#pragma once

#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

#include "marsupial/mission/enum_names.hpp"
#include "marsupial/pipeline/run.hpp"

namespace marsupial::campaign {

/// How a task ended.
enum class TaskStatus {
  kSolved,        ///< Planned; not flown.
  kValidated,     ///< Planned, flown and validated.
  kNotValidated,  ///< Planned and flown; the verdict is not validated.
  kUnsolved,      ///< The planner returned no plan (plan_status says why).
  kFailed,        ///< A later stage failed (the simulation diverged, the evaluation failed).
  kError,         ///< Bad input found while running the task (a map that does not load).
  kCrashed,       ///< The task's process died (a signal, or no result written).
  kTimeout,       ///< Killed after limits.task_time.
  kMemoryLimit,   ///< Ran out of its limits.memory address space.
};

/// A SQL type of an OMPL benchmark property.
enum class FigureType { kReal, kInteger, kBoolean };

/// One figure of a task: a CSV column and an OMPL run property.
struct FigureColumn {
  std::string_view name;  ///< SQL-safe.
  FigureType type;
  bool wall_clock;  ///< Depends on the wall clock (differs between two runs of one task).
};

/// Every figure, in CSV order.
inline constexpr std::array<FigureColumn, 27> kFigureColumns{{
    {"task_time", FigureType::kReal, true},
    {"planning_time", FigureType::kReal, true},
    {"optimization_time", FigureType::kReal, true},
    {"first_solution_time", FigureType::kReal, true},
    {"iterations", FigureType::kInteger, false},
    {"solved", FigureType::kBoolean, false},
    {"waypoints", FigureType::kInteger, false},
    {"ugv_length", FigureType::kReal, false},
    {"uav_length", FigureType::kReal, false},
    {"duration", FigureType::kReal, false},
    {"tether_length_min", FigureType::kReal, false},
    {"tether_length_max", FigureType::kReal, false},
    {"clearance_uav", FigureType::kReal, false},
    {"clearance_ugv", FigureType::kReal, false},
    {"clearance_tether", FigureType::kReal, false},
    {"verify_violations", FigureType::kInteger, false},
    {"unknown_fraction", FigureType::kReal, false},
    {"flown", FigureType::kBoolean, false},
    {"validated", FigureType::kBoolean, false},
    {"targets_reached", FigureType::kInteger, false},
    {"targets_total", FigureType::kInteger, false},
    {"sim_clearance_uav", FigureType::kReal, false},
    {"sim_clearance_ugv", FigureType::kReal, false},
    {"sim_clearance_tether", FigureType::kReal, false},
    {"catenary_deviation_max", FigureType::kReal, false},
    {"sim_time", FigureType::kReal, false},
    {"sim_wall_time", FigureType::kReal, true},
}};

/// The end of one task.
struct TaskResult {
  int index = 0;
  std::string key;
  TaskStatus status = TaskStatus::kCrashed;
  std::string reason;       ///< One line; empty for solved and validated.
  std::string plan_status;  ///< planner::ToString of the plan's status; empty when none.
  /// Figures by kFigureColumns name; absent where the task has none (not flown, no plan).
  std::map<std::string, double> figures;

  bool operator==(const TaskResult&) const = default;
};

/// The result of a pipeline::Run of task `key`, `fly` saying whether it was flown.
TaskResult MakeTaskResult(int index,
                          const std::string& key,
                          const pipeline::RunResult& run,
                          bool fly,
                          double task_time_s);

/// result.json's text (docs/campaigns.md).
std::string FormatTaskResult(const TaskResult& result);
/// Reads a result.json; throws InputError for a malformed file.
TaskResult ReadTaskResult(const std::filesystem::path& path);
/// Writes result.json atomically: a task folder with one is finished.
void WriteTaskResult(const std::filesystem::path& path, const TaskResult& result);

/// The value of a figure as text for the CSV and the OMPL logs: shortest round-trip form,
/// booleans 0 or 1, integers without a point; empty when absent or not finite.
std::string FormatFigure(const TaskResult& result, const FigureColumn& column);

}  // namespace marsupial::campaign

template <>
struct marsupial::EnumNames<marsupial::campaign::TaskStatus> {
  static constexpr std::array<std::pair<campaign::TaskStatus, std::string_view>, 9> kNames{{
      {campaign::TaskStatus::kSolved, "solved"},
      {campaign::TaskStatus::kValidated, "validated"},
      {campaign::TaskStatus::kNotValidated, "not_validated"},
      {campaign::TaskStatus::kUnsolved, "unsolved"},
      {campaign::TaskStatus::kFailed, "failed"},
      {campaign::TaskStatus::kError, "error"},
      {campaign::TaskStatus::kCrashed, "crashed"},
      {campaign::TaskStatus::kTimeout, "timeout"},
      {campaign::TaskStatus::kMemoryLimit, "memory_limit"},
  }};
};
