// TaskResult: the figures of a run, and result.json written and read back.
#include "marsupial/campaign/task_result.hpp"

#include <cmath>
#include <fstream>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"

namespace marsupial::campaign {
namespace {

constexpr std::string_view kSchema = "marsupial.task_result/1";

void AddPlanFigures(const planner::PlanResult& plan, std::map<std::string, double>& figures) {
  figures["planning_time"] = plan.planning_time_s;
  figures["optimization_time"] = plan.optimization_time_s;
  if (plan.time_to_first_solution_s >= 0.0) {
    figures["first_solution_time"] = plan.time_to_first_solution_s;
  }
  figures["iterations"] = static_cast<double>(plan.iterations);
  const bool solved = plan.status == planner::PlanStatus::kSolved;
  figures["solved"] = solved ? 1.0 : 0.0;
  if (!solved) return;
  const planner::PathFigures& path = planner::OutputFigures(plan);
  figures["waypoints"] = static_cast<double>(plan.waypoints.size());
  figures["ugv_length"] = path.ugv_length;
  figures["uav_length"] = path.uav_length;
  figures["duration"] = path.duration_s;
  figures["tether_length_min"] = path.min_tether_length;
  figures["tether_length_max"] = path.max_tether_length;
  figures["clearance_uav"] = path.clearance.uav;
  figures["clearance_ugv"] = path.clearance.ugv;
  figures["clearance_tether"] = path.clearance.tether;
  figures["verify_violations"] = static_cast<double>(path.violations);
  figures["unknown_fraction"] = plan.unknown_fraction;
}

void AddFlightFigures(const pipeline::RunResult& run, std::map<std::string, double>& figures) {
  if (run.summary) {
    figures["targets_reached"] = run.summary->targets_reached;
    figures["targets_total"] = run.summary->targets_total;
    figures["sim_time"] = run.summary->sim_time_s;
    figures["sim_wall_time"] = run.summary->wall_time_s;
  }
  if (!run.evaluation) return;
  const eval::Validation& validation = run.evaluation->metrics.validation;
  figures["validated"] = validation.validated ? 1.0 : 0.0;
  if (validation.clearance.measured) {
    figures["sim_clearance_uav"] = validation.clearance.uav.min_m;
    figures["sim_clearance_ugv"] = validation.clearance.ugv.min_m;
    figures["sim_clearance_tether"] = validation.clearance.tether.min_m;
  }
  if (validation.catenary_deviation.planned_max.count > 0) {
    figures["catenary_deviation_max"] = validation.catenary_deviation.planned_max.max;
  }
}

TaskStatus StatusOf(const pipeline::RunResult& run, bool fly) {
  if (run.plan.status != planner::PlanStatus::kSolved) return TaskStatus::kUnsolved;
  if (!fly) return TaskStatus::kSolved;
  if (run.evaluation && !run.evaluation->outcome.failed) {
    return run.evaluation->metrics.validation.validated ? TaskStatus::kValidated
                                                        : TaskStatus::kNotValidated;
  }
  return TaskStatus::kFailed;
}

std::string ReasonOf(const pipeline::RunResult& run, TaskStatus status) {
  if (status == TaskStatus::kSolved || status == TaskStatus::kValidated) return "";
  if (status == TaskStatus::kNotValidated) {
    const std::vector<std::string>& reasons = run.evaluation->metrics.validation.reasons;
    std::string reason;
    for (const std::string& line : reasons) reason += (reason.empty() ? "" : "; ") + line;
    return reason.empty() ? run.reason : reason;
  }
  return run.reason;
}

[[noreturn]] void Malformed(const std::filesystem::path& path, const std::string& rule) {
  throw InputError(path.string(), 0, "", "", rule);
}

}  // namespace

TaskResult MakeTaskResult(int index,
                          const std::string& key,
                          const pipeline::RunResult& run,
                          bool fly,
                          double task_time_s) {
  TaskResult result;
  result.index = index;
  result.key = key;
  result.status = StatusOf(run, fly);
  result.reason = ReasonOf(run, result.status);
  result.plan_status = planner::ToString(run.plan.status);
  result.figures["task_time"] = task_time_s;
  result.figures["flown"] = run.summary ? 1.0 : 0.0;
  AddPlanFigures(run.plan, result.figures);
  AddFlightFigures(run, result.figures);
  return result;
}

std::string FormatTaskResult(const TaskResult& result) {
  nlohmann::ordered_json json;
  json["schema"] = kSchema;
  json["index"] = result.index;
  json["key"] = result.key;
  json["status"] = EnumName(result.status);
  json["reason"] = result.reason;
  json["plan_status"] = result.plan_status;
  nlohmann::ordered_json figures = nlohmann::ordered_json::object();
  for (const FigureColumn& column : kFigureColumns) {
    const auto found = result.figures.find(std::string(column.name));
    if (found == result.figures.end() || !std::isfinite(found->second)) continue;
    figures[std::string(column.name)] = found->second;
  }
  json["figures"] = figures;
  return json.dump(1) + "\n";
}

TaskResult ReadTaskResult(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) Malformed(path, "cannot open the file");
  std::ostringstream text;
  text << in.rdbuf();
  const nlohmann::json json = nlohmann::json::parse(text.str(), nullptr, false);
  if (json.is_discarded() || !json.is_object()) Malformed(path, "is not a JSON object");
  if (json.value("schema", "") != kSchema) Malformed(path, "schema: not " + std::string(kSchema));
  TaskResult result;
  try {
    result.index = json.at("index").get<int>();
    result.key = json.at("key").get<std::string>();
    const std::string status = json.at("status").get<std::string>();
    const std::optional<TaskStatus> parsed = EnumFromName<TaskStatus>(status);
    if (!parsed) throw InputError(path.string(), 0, "status", status, EnumRule<TaskStatus>());
    result.status = *parsed;
    result.reason = json.at("reason").get<std::string>();
    result.plan_status = json.at("plan_status").get<std::string>();
    for (const FigureColumn& column : kFigureColumns) {
      const std::string name(column.name);
      if (json.at("figures").contains(name)) {
        result.figures[name] = json.at("figures").at(name).get<double>();
      }
    }
  } catch (const nlohmann::json::exception& error) {
    Malformed(path, error.what());
  }
  return result;
}

void WriteTaskResult(const std::filesystem::path& path, const TaskResult& result) {
  WriteFileAtomically(path, FormatTaskResult(result));
}

std::string FormatFigure(const TaskResult& result, const FigureColumn& column) {
  const auto found = result.figures.find(std::string(column.name));
  if (found == result.figures.end() || !std::isfinite(found->second)) return "";
  if (column.type != FigureType::kReal) {
    return fmt::format("{}", static_cast<long long>(std::llround(found->second)));
  }
  return fmt::format("{}", found->second);
}

}  // namespace marsupial::campaign
