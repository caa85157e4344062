// Benchmark of ExactChain on the "hanging" scene: N elements of 0.15 m between a held outlet and
// a UAV held at 45 degrees elevation, tether 20 % longer than their distance.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "marsupial/sim/exact_chain.hpp"

namespace {

using Eigen::Vector3d;
using marsupial::sim::ChainEnd;
using marsupial::sim::ExactChain;
using marsupial::sim::ExactChainParams;

// Joints at equal arc length along the catenary of length n * element whose chord is
// length / 1.2 at 45 degrees (the chords are a hair shorter than the arcs).
std::vector<Vector3d> HangingJoints(int n, double element) {
  const double length = n * element;
  const double distance = length / 1.2;
  const double h = distance * std::sqrt(0.5);
  const double v = h;
  const double r = std::sqrt(length * length - v * v) / h;
  double a_big = std::sqrt(6.0 * (r - 1.0));
  for (int it = 0; it < 100; ++it) {
    a_big -=
        (std::log(std::sinh(a_big) / a_big) - std::log(r)) / (1.0 / std::tanh(a_big) - 1.0 / a_big);
  }
  const double a = h / (2.0 * a_big);
  const double x0 = 0.5 * h - a * std::atanh(v / length);
  const double s0 = a * std::sinh(x0 / a);
  std::vector<Vector3d> joints;
  for (int j = 0; j <= n; ++j) {
    const double x = x0 + a * std::asinh((j * element - s0) / a);
    joints.emplace_back(x, 0.0, a * (std::cosh((x - x0) / a) - std::cosh(x0 / a)));
  }
  return joints;
}

void BM_ExactChainHanging(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Vector3d> joints = HangingJoints(n, 0.15);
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
