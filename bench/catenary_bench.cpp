// Solves per second of SolveCatenary on one core over the random sweep of the tests.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "marsupial/catenary/catenary_autodiff.hpp"
#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/distance.hpp"
#include "marsupial/catenary/solver.hpp"

namespace {

using marsupial::catenary::CatenaryProblem;

// Spans log-uniform in [0.1, 50] m, any direction, slack ratios 1 + 10^U(-6, log10 2).
std::vector<CatenaryProblem> RandomProblems(int count) {
  std::mt19937_64 random(20240601);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  std::vector<CatenaryProblem> problems;
  problems.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    Eigen::Vector3d direction(normal(random), normal(random), normal(random));
    direction.normalize();
    const double distance = 0.1 * std::pow(500.0, unit(random));
    const double excess = std::pow(10.0, -6.0 + unit(random) * (6.0 + std::log10(2.0)));
    CatenaryProblem problem;
    problem.p_WO = Eigen::Vector3d(unit(random), unit(random), unit(random));
    problem.p_WA = problem.p_WO + distance * direction;
    problem.length = distance * (1.0 + excess);
    problems.push_back(problem);
  }
  return problems;
}

void SolveCatenaryRandomSweep(benchmark::State& state) {
  const std::vector<CatenaryProblem> problems = RandomProblems(1 << 14);
  std::size_t i = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores)
    benchmark::DoNotOptimize(marsupial::catenary::SolveCatenary(problems[i]));
    i = (i + 1) & (problems.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(SolveCatenaryRandomSweep);

void SolveCatenaryOnGround(benchmark::State& state) {
  std::vector<CatenaryProblem> problems = RandomProblems(1 << 12);
  for (CatenaryProblem& problem : problems) {
    const auto free = marsupial::catenary::SolveCatenary(problem);
    problem.ground_z = 0.5 * (free.lowest_point.z() + std::min(problem.p_WO.z(), problem.p_WA.z()));
  }
  std::size_t i = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores)
    benchmark::DoNotOptimize(marsupial::catenary::SolveCatenary(problems[i]));
    i = (i + 1) & (problems.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(SolveCatenaryOnGround);

void CatenaryPointAtFractionRandomSweep(benchmark::State& state) {
  const std::vector<CatenaryProblem> problems = RandomProblems(1 << 14);
  std::size_t i = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores)
    const CatenaryProblem& p = problems[i];
    benchmark::DoNotOptimize(
        marsupial::catenary::CatenaryPointAtFraction<double>(p.p_WO, p.p_WA, p.length, 0.3));
    i = (i + 1) & (problems.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(CatenaryPointAtFractionRandomSweep);

void ClosestPointRandomSweep(benchmark::State& state) {
  const std::vector<CatenaryProblem> problems = RandomProblems(1 << 10);
  std::vector<marsupial::catenary::Catenary> curves;
  curves.reserve(problems.size());
  for (const CatenaryProblem& p : problems) curves.push_back(marsupial::catenary::SolveCatenary(p));
  std::size_t i = 0;
  for (auto _ : state) {  // NOLINT(clang-analyzer-deadcode.DeadStores)
    const auto& c = curves[i];
    const Eigen::Vector3d query = 0.5 * (c.p_WO + c.p_WA) + Eigen::Vector3d(0.1, -0.2, 0.3);
    benchmark::DoNotOptimize(marsupial::catenary::ClosestPoint(c, query));
    i = (i + 1) & (curves.size() - 1);
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(ClosestPointRandomSweep);

}  // namespace

BENCHMARK_MAIN();
