// Benchmark of ExactChain alone. Scene "hanging": N elements of 0.15 m between a held outlet and
// a UAV held at 45 degrees elevation, tether 20 % longer than their distance. Scene "lying": flat
// ground, the outlet 1.25 m up, the UAV held 5 m up and 5 m away, the excess tether laid straight
// on the ground along the outlet-to-UAV line, ground contacts at both ends of every element
// (friction 0.3). Scene "wrap": below.
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include "marsupial/sim/exact_chain.hpp"

#include "hanging_catenary.hpp"
#include "wrap_scene.hpp"

namespace {

using Eigen::Vector3d;
using marsupial::sim::ChainContact;
using marsupial::sim::ChainEnd;
using marsupial::sim::ExactChain;
using marsupial::sim::ExactChainParams;

constexpr double kElement = 0.15;
constexpr double kFriction = 0.3;
constexpr double kContactMargin = 0.02;  // As the exact backend's.

void BM_ExactChainHanging(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Vector3d> joints =
      marsupial::bench::HangingCatenaryJoints(n, kElement, Vector3d::Zero());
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

// Joints at equal arc length along the outlet -> ground below it -> touch-down -> UAV polyline,
// the touch-down point placed so that the polyline is n elements long.
std::vector<Vector3d> LyingJoints(int n, const Vector3d& p_WO, const Vector3d& p_WA, double rest) {
  const double length = n * kElement;
  auto path = [&](double touch_x) {
    return std::vector<Vector3d>{
        p_WO, Vector3d(p_WO.x(), p_WO.y(), rest), Vector3d(touch_x, 0.0, rest), p_WA};
  };
  auto path_length = [](const std::vector<Vector3d>& p) {
    double sum = 0.0;
    for (std::size_t k = 1; k < p.size(); ++k) sum += (p[k] - p[k - 1]).norm();
    return sum;
  };
  double lo = p_WO.x();
  double hi = p_WO.x() + length;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    (path_length(path(mid)) < length ? lo : hi) = mid;
  }
  const std::vector<Vector3d> p = path(0.5 * (lo + hi));
  std::vector<Vector3d> joints;
  std::size_t segment = 0;
  double start = 0.0;  // Arc length at p[segment].
  for (int j = 0; j <= n; ++j) {
    const double s = std::min(j * kElement, length);
    while (segment + 2 < p.size() && start + (p[segment + 1] - p[segment]).norm() < s) {
      start += (p[segment + 1] - p[segment]).norm();
      ++segment;
    }
    const Vector3d d = p[segment + 1] - p[segment];
    joints.push_back(p[segment] + std::min(1.0, (s - start) / d.norm()) * d);
  }
  return joints;
}

// Ground contacts (plane z = 0) within the margin as the simulator lists them: by element from
// end B, each at its joint towards end B.
void GroundContacts(const ExactChain& chain, std::vector<ChainContact>* contacts) {
  contacts->clear();
  const int n = chain.size();
  for (int i = n - 1; i >= 0; --i) {
    const double s = 0.5 * chain.element_length(i);
    const double gap = (chain.center(i) + s * chain.axis(i)).z() - chain.params().radius;
    if (gap < kContactMargin) contacts->push_back({n - 1 - i, s, Vector3d::UnitZ(), gap});
  }
}

void BM_ExactChainLying(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const ExactChainParams params;
  const Vector3d p_WO(0.0, 0.0, 1.25);
  const Vector3d p_WA(5.0, 0.0, 5.0);
  const std::vector<Vector3d> joints = LyingJoints(n, p_WO, p_WA, params.radius);
  ExactChain chain(params, joints);
  ChainEnd outlet;
  outlet.p_W = joints.front();
  ChainEnd uav;
  uav.p_W = joints.back();
  std::vector<ChainContact> contacts;
  auto step_once = [&](double dt) {
    GroundContacts(chain, &contacts);
    return chain.Step(dt, outlet, uav, 0.0, contacts, kFriction);
  };
  for (int i = 0; i < 200; ++i) step_once(chain.StableStep());
  const double step = chain.StableStep();
  double max_gap = 0.0;
  double deepest = 0.0;
  int touching = 0;
  for (auto _ : state) {
    const auto r = step_once(step);
    max_gap = std::max(max_gap, r.max_gap);
    touching = r.contacts;
    benchmark::DoNotOptimize(r);
  }
  for (int j = 0; j <= n; ++j) {
    deepest = std::min(deepest, chain.JointPosition(j).z() - params.radius);
  }
  state.counters["step_ms"] = 1e3 * step;
  state.counters["rtf"] = benchmark::Counter(step, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["max_gap_m"] = max_gap;
  state.counters["contacts"] = touching;
  state.counters["deepest_m"] = deepest;
}
BENCHMARK(BM_ExactChainLying)->Arg(100)->Arg(300)->Arg(700)->Unit(benchmark::kMicrosecond);

// Scene "wrap" (the capstan test's): a U of elements laid half round a vertical column of voxels
// (radius 0.5 m), no gravity, end A pulled along the legs at 0.1 m/s, end B a 0.5 kg mass held
// back by 10 N, stepped at 1 ms with the voxel contacts found every step; timed over 2 s of
// sliding after 2.5 s. Arguments: contacts (1) or none (0: the same chain and ends step without
// them and pull straight through the column, the cost of a free chain of that length), the voxel
// edge [mm], the friction [tenths] and the element length [mm]. Reports the tension ratio across
// the wrap over the timed steps (against e^(friction pi)) and the share of steps at which its
// change turns (a tension jumping from step to step turns at nearly every other one).
void BM_ExactChainWrap(benchmark::State& state) {
  const bool with_contacts = state.range(0) != 0;
  marsupial::bench::WrapScene scene;
  scene.resolution = 1e-3 * static_cast<double>(state.range(1));
  marsupial::TetherConfig tether;
  tether.friction = 0.1 * static_cast<double>(state.range(2));
  tether.element_length = 1e-3 * static_cast<double>(state.range(3));
  marsupial::bench::WrapRun run(scene, tether);
  const double dt = 0.001;
  for (int i = 0; i < 2500; ++i) run.Step(dt, with_contacts);
  long long solves = 0;
  marsupial::bench::RatioTrace ratio;
  const ExactChain& chain = run.chain();
  for (auto _ : state) {
    const auto result = run.Step(dt, with_contacts);
    solves += result.contact_solves;
    ratio.Add(chain.Tension(0) / chain.Tension(chain.size()));
  }
  const auto steps = static_cast<double>(state.iterations());
  state.counters["elements"] = chain.size();
  state.counters["solves_per_step"] = static_cast<double>(solves) / steps;
  state.counters["rtf"] = benchmark::Counter(dt, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["ratio"] = ratio.mean();
  state.counters["capstan"] = std::exp(tether.friction * marsupial::bench::WrapScene::kPi);
  state.counters["turning"] = ratio.turning();
}
// The capstan test's scene (0.05 m voxels, friction 0.3, 0.15 m elements) first.
BENCHMARK(BM_ExactChainWrap)
    ->ArgsProduct({{1, 0}, {50, 100}, {3, 5}, {150, 100}})
    ->Iterations(2000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
