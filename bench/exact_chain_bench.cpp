// Benchmark of ExactChain on the "hanging" scene: N elements of 0.15 m between a held outlet and
// a UAV held at 45 degrees elevation, tether 20 % longer than their distance.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "marsupial/sim/exact_chain.hpp"

#include "hanging_catenary.hpp"

namespace {

using Eigen::Vector3d;
using marsupial::sim::ChainEnd;
using marsupial::sim::ExactChain;
using marsupial::sim::ExactChainParams;

void BM_ExactChainHanging(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Vector3d> joints =
      marsupial::bench::HangingCatenaryJoints(n, 0.15, Vector3d::Zero());
  ExactChain chain(ExactChainParams{}, joints);
  ChainEnd outlet;
  outlet.p_W = joints.front();
  ChainEnd uav;
  uav.p_W = joints.back();
  // Let the chain find its tension, then step at the step it picks.
  for (int i = 0; i < 200; ++i) chain.Step(chain.StableStep(), outlet, uav);
  const double step = chain.StableStep();
  double max_gap = 0.0;
  for (auto _ : state) {
    const auto r = chain.Step(step, outlet, uav);
    max_gap = std::max(max_gap, r.max_gap);
    benchmark::DoNotOptimize(r);
  }
  state.counters["step_ms"] = 1e3 * step;
  // Rates are per CPU second: the real-time factor on one core.
  state.counters["rtf"] = benchmark::Counter(step, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["max_gap_m"] = max_gap;
  state.counters["end_tension_N"] = chain.Tension(n);
}
BENCHMARK(BM_ExactChainHanging)->Arg(100)->Arg(300)->Arg(700)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
