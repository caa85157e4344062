// Run: the stages of `marsupial run` (plan, simulate, evaluate) and the files each leaves.
#include "marsupial/pipeline/run.hpp"

#include <cmath>
#include <fstream>
#include <utility>

#include <fmt/format.h>

#include "marsupial/eval/csv_recorder.hpp"
#include "marsupial/eval/plan_file.hpp"
#include "marsupial/eval/report.hpp"
#include "marsupial/eval/summary_file.hpp"
#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/enum_names.hpp"
#include "marsupial/mission/mission_io.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/sim/model.hpp"

namespace marsupial::pipeline {
namespace {

// Passes every row to the CSV files and to the caller's observer.
class TeeRecorder final : public sim::Recorder {
 public:
  TeeRecorder(sim::Recorder& files, sim::Recorder* observer) : files_(files), observer_(observer) {}
  void Uav(const sim::UavRow& row) override {
    files_.Uav(row);
    if (observer_ != nullptr) observer_->Uav(row);
  }
  void Ugv(const sim::UgvRow& row) override {
    files_.Ugv(row);
    if (observer_ != nullptr) observer_->Ugv(row);
  }
  void Event(const sim::EventRow& row) override {
    files_.Event(row);
    if (observer_ != nullptr) observer_->Event(row);
  }
  void Tether(double t, const std::vector<sim::TetherJointRow>& joints) override {
    files_.Tether(t, joints);
    if (observer_ != nullptr) observer_->Tether(t, joints);
  }
  void Flush() override {
    files_.Flush();
    if (observer_ != nullptr) observer_->Flush();
  }

 private:
  sim::Recorder& files_;
  sim::Recorder* observer_;
};

std::ofstream OpenCsv(const std::filesystem::path& path) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return out;
}

void Tell(const RunOptions& options, eval::RunStage stage, bool began, const std::string& line) {
  if (options.on_stage) options.on_stage(stage, began, line);
}

// Ends the run at `stage`: metrics.json and report.html name the stage and the reason.
RunResult Fail(RunResult result,
               const Scenario& scenario,
               const RunOptions& options,
               eval::RunStage stage,
               std::string reason) {
  const std::filesystem::path& dir = options.output_dir;
  eval::RunOutcome outcome;
  outcome.ok = false;
  outcome.failed = true;
  outcome.stage = stage;
  outcome.reason = reason;
  outcome.folder = dir.string();
  outcome.winch_mode = std::string(EnumName(scenario.sim.winch_mode));
  outcome.backend = std::string(EnumName(scenario.sim.backend));
  outcome.wall_time = NAN;
  outcome.real_time_factor = NAN;
  WriteFileAtomically(dir / "metrics.json", eval::FormatFailureJson(outcome));
  eval::WriteFailureReport(dir, outcome);
  result.files.push_back(dir / "metrics.json");
  result.files.push_back(dir / "report.html");
  result.ok = false;
  result.failed_stage = stage;
  result.reason = std::move(reason);
  return result;
}

// Simulates `mission` into the folder's CSV files and summary.json.
sim::SimSummary Simulate(const Scenario& scenario,
                         const maps::World& world,
                         const Mission& mission,
                         const RunOptions& options,
                         RunResult& result) {
  const std::filesystem::path& dir = options.output_dir;
  const sim::Model model = sim::MakeModel(
      scenario.robot, scenario.tether, scenario.sim, SimulatedWorld(scenario, world));
  sim::SimSummary summary;
  {
    std::ofstream uav = OpenCsv(dir / "uav.csv");
    std::ofstream ugv = OpenCsv(dir / "ugv.csv");
    std::ofstream events = OpenCsv(dir / "events.csv");
    std::ofstream tether = OpenCsv(dir / "tether.csv");
    eval::CsvRecorder csv(uav, ugv, events, tether);
    TeeRecorder recorder(csv, options.observer);
    sim::SimulationOptions sim_options;
    sim_options.should_stop = options.should_stop;
    if (scenario.start.p_WA) sim_options.uav_start = *scenario.start.p_WA;
    summary = sim::Simulate(model, mission, std::move(sim_options), &recorder);
    recorder.Flush();
  }
  for (const char* name : {"uav.csv", "ugv.csv", "events.csv", "tether.csv"}) {
    result.files.push_back(dir / name);
  }
  eval::WriteSummaryFile(
      dir / "summary.json",
      {.summary = summary, .winch_mode = scenario.sim.winch_mode, .build = eval::CurrentBuild()});
  result.files.push_back(dir / "summary.json");
  return summary;
}

}  // namespace

RunResult Run(const Scenario& scenario, const maps::World& world, const RunOptions& options) {
  const std::filesystem::path& dir = options.output_dir;
  RunResult result;
  std::filesystem::create_directories(dir);
  SaveScenario(dir / "config.yaml", scenario);
  result.files.push_back(dir / "config.yaml");

  // Plan.
  Tell(options,
       eval::RunStage::kPlan,
       true,
       fmt::format("planning with {} (time limit {:.0f} s)",
                   EnumName(scenario.planner.planner),
                   scenario.planner.time_limit_s));
  result.plan = planner::Plan(scenario, world, {.should_stop = options.should_stop});
  for (const std::filesystem::path& p :
       eval::WritePlanFiles(dir, scenario, result.plan, options.world_build_s)) {
    result.files.push_back(p);
  }
  if (result.plan.status != planner::PlanStatus::kSolved) {
    result.interrupted = result.plan.status == planner::PlanStatus::kInterrupted;
    std::string reason =
        std::string(planner::ToString(result.plan.status)) + ": " + result.plan.reason;
    return Fail(std::move(result), scenario, options, eval::RunStage::kPlan, std::move(reason));
  }
  const Mission mission = eval::ToMission(result.plan);
  SaveMission(dir / "mission.yaml", mission);
  result.files.push_back(dir / "mission.yaml");
  result.mission = mission;
  Tell(options,
       eval::RunStage::kPlan,
       false,
       fmt::format("planned {} waypoints in {:.2f} s: {}",
                   mission.waypoints.size(),
                   result.plan.planning_time_s + result.plan.optimization_time_s,
                   result.plan.reason));
  if (!options.fly) {
    result.ok = true;
    return result;
  }
  if (ShouldStop(options.should_stop)) {
    result.interrupted = true;
    return Fail(std::move(result), scenario, options, eval::RunStage::kSimulate, "interrupted");
  }

  // Simulate.
  if (options.on_mission) options.on_mission(mission);
  Tell(options, eval::RunStage::kSimulate, true, "simulating");
  const sim::SimSummary summary = Simulate(scenario, world, mission, options, result);
  result.summary = summary;
  Tell(options,
       eval::RunStage::kSimulate,
       false,
       fmt::format("simulated {:.1f} s in {:.1f} s: {}, {} of {} targets",
                   summary.sim_time_s,
                   summary.wall_time_s,
                   sim::SimStatusName(summary.status),
                   summary.targets_reached,
                   summary.targets_total));
  if (summary.status == sim::SimStatus::kInterrupted) {
    result.interrupted = true;
    return Fail(std::move(result), scenario, options, eval::RunStage::kSimulate, "interrupted");
  }

  // Evaluate and report; a simulation that did not complete is still evaluated up to its end.
  Tell(options, eval::RunStage::kEvaluate, true, "evaluating");
  eval::Evaluation evaluation;
  try {
    evaluation = eval::EvaluateRunFolder(dir, SimulatedWorld(scenario, world));
  } catch (const std::exception& e) {
    return Fail(std::move(result), scenario, options, eval::RunStage::kEvaluate, e.what());
  }
  result.files.push_back(dir / "metrics.json");
  result.files.push_back(dir / "report.html");
  if (summary.status != sim::SimStatus::kCompleted) {
    evaluation.outcome.ok = false;
    evaluation.outcome.failed = true;
    evaluation.outcome.stage = eval::RunStage::kSimulate;
    evaluation.outcome.reason = std::string(sim::SimStatusName(summary.status)) +
                                (summary.message.empty() ? "" : ": " + summary.message);
    WriteFileAtomically(dir / "metrics.json",
                        eval::FormatMetricsJson(evaluation.metrics, evaluation.outcome));
  }
  result.ok = evaluation.outcome.ok && !evaluation.outcome.failed;
  if (evaluation.outcome.failed) result.failed_stage = evaluation.outcome.stage;
  result.reason = result.ok ? "" : evaluation.outcome.reason;
  result.evaluation = std::move(evaluation);
  return result;
}

}  // namespace marsupial::pipeline
