// Benchmarks of the planner's inner checks and of a whole query on a built-in world.
#include <random>

#include <benchmark/benchmark.h>

#include "marsupial/maps/builtin_worlds.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/planner/feasibility.hpp"
#include "marsupial/planner/plan.hpp"

namespace {

using marsupial::planner::FeasibilityChecker;

const marsupial::maps::World& OpenField() {
  static const marsupial::maps::World world = [] {
    const auto builtin =
        marsupial::maps::MakeBuiltinWorld("open_field", marsupial::maps::DefaultBuiltinWorldDir());
    return marsupial::maps::LoadWorld(builtin.map_path, builtin.workspace);
  }();
  return world;
}

// Random joint states in the workspace, seeded.
std::vector<std::pair<Eigen::Vector2d, Eigen::Vector3d>> States(int n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> xy(-9.0, 9.0);
  std::uniform_real_distribution<double> z(0.5, 5.5);
  std::vector<std::pair<Eigen::Vector2d, Eigen::Vector3d>> states;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d ugv(xy(rng), xy(rng));
    states.emplace_back(ugv,
                        Eigen::Vector3d(ugv.x() + 0.3 * xy(rng), ugv.y() + 0.3 * xy(rng), z(rng)));
  }
  return states;
}

void BM_CheckState(benchmark::State& state) {
  const FeasibilityChecker checker(OpenField(), {});
  const auto states = States(256);
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [ugv, uav] = states[i++ % states.size()];
    benchmark::DoNotOptimize(checker.CheckState(ugv, uav));
  }
}
BENCHMARK(BM_CheckState);

void BM_CheckMotionOneMetre(benchmark::State& state) {
  const FeasibilityChecker checker(OpenField(), {});
  std::vector<std::pair<marsupial::planner::StateCheck, marsupial::planner::StateCheck>> motions;
  for (const auto& [ugv, uav] : States(512)) {
    const auto a = checker.CheckState(ugv, uav);
    const auto b =
        checker.CheckState(ugv + Eigen::Vector2d(0.5, 0.0), uav + Eigen::Vector3d(0.0, 0.5, 0.3));
    if (a.status == marsupial::planner::StateStatus::kValid &&
        b.status == marsupial::planner::StateStatus::kValid) {
      motions.emplace_back(a, b);
    }
  }
  std::size_t i = 0;
  for (auto _ : state) {
    const auto& [a, b] = motions[i++ % motions.size()];
    benchmark::DoNotOptimize(checker.CheckMotion(a, b));
  }
}
BENCHMARK(BM_CheckMotionOneMetre);

void BM_PlanOpenField(benchmark::State& state) {
  const auto builtin =
      marsupial::maps::MakeBuiltinWorld("open_field", marsupial::maps::DefaultBuiltinWorldDir());
  marsupial::Scenario scenario;
  scenario.workspace = {builtin.workspace.min, builtin.workspace.max};
  scenario.start.p_WG_xy = builtin.ugv_start.head<2>();
  scenario.goal.p_WA = builtin.uav_goal;
  for (auto _ : state) {
    const auto result = marsupial::planner::Plan(scenario, OpenField());
    state.counters["first_solution_s"] = result.time_to_first_solution_s;
    state.counters["optimization_s"] = result.optimization_time_s;
  }
}
BENCHMARK(BM_PlanOpenField)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
