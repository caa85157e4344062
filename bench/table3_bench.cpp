// Benchmark of the paper's Table 3 static catenary on both tether backends. The outlet and a
// held UAV are 5, 10 or 15 m apart, level or with the UAV 40 degrees above the outlet; the
// tether is 20 % longer than their distance, of 0.05 to 0.20 m elements, joint stiffness 0. Each
// backend starts at rest on the continuous catenary, not swung (neither backend has air drag, and
// joint damping alone leaves a swing about the chord undamped), and settles until its joints move
// slower than 1e-4 m/s or 20 s have passed; its joints are then measured
// against the continuous catenary: the mean exact distance and the paper's nearest-of-100-samples
// metric (joints within 0.25 m of the outlet left out), both in % of the length.
#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>
#include <benchmark/benchmark.h>
#include <ode/ode.h>

#include "marsupial/catenary/distance.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/sim/hanging_start.hpp"
#include "marsupial/sim/model.hpp"

#include "tether_physics.hpp"

namespace {

using Eigen::Vector3d;
using marsupial::TetherBackend;
using marsupial::sim::TetherJointState;
using marsupial::sim::TetherPhysics;

constexpr double kPi = 3.14159265358979323846;
constexpr double kSwing = 0.05;            // Sideways swing of the start about the chord [rad].
constexpr double kSettledSpeed = 1e-4;     // Settled below this joint speed [m/s].
constexpr double kMaxSettle = 20.0;        // Settling stops here at the latest [s].
constexpr double kCheckEvery = 0.1;        // Joint speed measured over this interval [s].
constexpr double kOdeStep = 0.001;         // The ode backend's step [s] (50 iterations).
constexpr double kExactStep = 0.01;        // The exact backend sub-steps to its stable step.
constexpr double kOutletExclusion = 0.25;  // Paper metric: joints this near the outlet skipped.

struct Table3Case {
  double span;
  double elevation_deg;
  double element;
};

Table3Case CaseOf(const benchmark::State& state) {
  return {static_cast<double>(state.range(0)),
          static_cast<double>(state.range(1)),
          static_cast<double>(state.range(2)) / 100.0};
}

marsupial::sim::Model ChainModel(int elements, double element_length, TetherBackend backend) {
  marsupial::TetherConfig tether;
  tether.initial_free_elements = elements;
  tether.initial_free_element_length = element_length;
  tether.element_length = element_length;
  tether.coiled_elements = 0;
  tether.joint_stiffness = 0.0;
  tether.max_length = elements * element_length;
  marsupial::sim::Model model;
  model.tether = tether;
  model.sim.backend = backend;
  model.sim.step_s = backend == TetherBackend::kOde ? kOdeStep : kExactStep;
  model.sim.ode_iterations = 50;
  model.layout = marsupial::sim::MakeTetherLayout(tether);
  model.ground_plane = false;
  return model;
}

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

struct Settled {
  std::vector<Vector3d> joints;
  double cpu_s = 0.0;
  double settle_s = 0.0;  // Simulated time to settle (kMaxSettle when it did not) [s].
  double speed = 0.0;     // Max joint speed over the last check [m/s].
  bool diverged = false;
};

std::vector<Vector3d> Positions(const TetherPhysics& tether) {
  std::vector<TetherJointState> joints;
  tether.HangingJoints(&joints);
  std::vector<Vector3d> out;
  for (const TetherJointState& j : joints) out.push_back(j.p_W);
  return out;
}

// Builds `backend` between kinematic bodies at the UAV and outlet points and settles it.
Settled Settle(TetherBackend backend, const Table3Case& c) {
  const double e = c.elevation_deg * kPi / 180.0;
  const Vector3d p_WO = Vector3d::Zero();
  const Vector3d p_WA(c.span * std::cos(e), 0.0, c.span * std::sin(e));
  const double length = 1.2 * c.span;
  const int n = static_cast<int>(std::lround(length / c.element));
  const marsupial::sim::Model model = ChainModel(n, c.element, backend);
  const std::optional<marsupial::sim::HangingStart> start = marsupial::sim::CatenaryStart(
      model.layout, model.tether.linear_density, p_WA, p_WO, length, std::nullopt);
  Settled out;
  if (!start) {
    out.diverged = true;
    return out;
  }
  dWorldID world = dWorldCreate();
  dWorldSetGravity(world, 0.0, 0.0, -marsupial::kGravity);
  auto body_at = [&](const Vector3d& p) {
    dBodyID body = dBodyCreate(world);
    dBodySetPosition(body, p.x(), p.y(), p.z());
    dBodySetKinematic(body);
    return body;
  };
  marsupial::sim::TetherInit init;
  init.model = &model;
  init.world = world;
  init.uav.body = body_at(p_WA);
  init.drum.body = body_at(p_WO);
  init.deployed_length = length;
  init.p_W_joints = start->p_W_joints;
  init.contacts = nullptr;
  const double t0 = CpuSeconds();
  std::unique_ptr<TetherPhysics> tether = marsupial::sim::MakeTetherPhysics(backend, init);
  const double dt = model.sim.step_s;
  const int per_check = static_cast<int>(std::lround(kCheckEvery / dt));
  std::vector<Vector3d> before = Positions(*tether);
  out.settle_s = kMaxSettle;
  for (double t = 0.0; t < kMaxSettle - 1e-9; t += kCheckEvery) {
    for (int i = 0; i < per_check; ++i) tether->Step(dt);
    if (!tether->Divergence().empty()) {
      out.diverged = true;
      break;
    }
    const std::vector<Vector3d> now = Positions(*tether);
    out.speed = 0.0;
    for (std::size_t k = 0; k < now.size() && k < before.size(); ++k) {
      out.speed = std::max(out.speed, (now[k] - before[k]).norm() / kCheckEvery);
    }
    before = now;
    if (out.speed < kSettledSpeed) {
      out.settle_s = t + kCheckEvery;
      break;
    }
  }
  out.cpu_s = CpuSeconds() - t0;
  out.joints = before;
  tether.reset();
  dWorldDestroy(world);
  return out;
}

struct Errors {
  double mean_pct = 0.0;
  double paper_pct = 0.0;
};

Errors Measure(const Settled& s, const Table3Case& c) {
  const double e = c.elevation_deg * kPi / 180.0;
  const Vector3d p_WO = Vector3d::Zero();
  const Vector3d p_WA(c.span * std::cos(e), 0.0, c.span * std::sin(e));
  const double length = 1.2 * c.span;
  const marsupial::catenary::Catenary curve = marsupial::catenary::SolveCatenary(
      {.p_WO = p_WO,
       .p_WA = p_WA,
       .length = length,
       .weight_per_length = marsupial::TetherConfig{}.WeightPerLength()});
  std::vector<Vector3d> away;
  for (const Vector3d& p : s.joints) {
    if ((p - p_WO).norm() >= kOutletExclusion) away.push_back(p);
  }
  Errors out;
  out.mean_pct = 100.0 * marsupial::catenary::MeanPerpendicularError(curve, s.joints) / length;
  out.paper_pct = 100.0 * marsupial::catenary::NearestSampleError(curve, away, 100) / length;
  return out;
}

void BM_Table3(benchmark::State& state) {
  const Table3Case c = CaseOf(state);
  Settled ode;
  Settled exact;
  for (auto _ : state) {
    ode = Settle(TetherBackend::kOde, c);
    exact = Settle(TetherBackend::kExact, c);
  }
  if (ode.diverged || exact.diverged) {
    state.SkipWithError("a backend diverged or had no catenary start");
    return;
  }
  const Errors ode_err = Measure(ode, c);
  const Errors exact_err = Measure(exact, c);
  state.counters["ode_mean_pct"] = ode_err.mean_pct;
  state.counters["exact_mean_pct"] = exact_err.mean_pct;
  state.counters["ode_paper_pct"] = ode_err.paper_pct;
  state.counters["exact_paper_pct"] = exact_err.paper_pct;
  state.counters["ode_cpu_s"] = ode.cpu_s;
  state.counters["exact_cpu_s"] = exact.cpu_s;
  state.counters["ode_settle_s"] = ode.settle_s;
  state.counters["exact_settle_s"] = exact.settle_s;
  state.counters["ode_speed"] = ode.speed;
  state.counters["exact_speed"] = exact.speed;
}

void Table3Args(benchmark::internal::Benchmark* b) {
  b->ArgNames({"span", "elev", "element_cm"});
  for (int span : {5, 10, 15}) {
    for (int elevation : {0, 40}) {
      for (int element_cm : {5, 10, 15, 20}) b->Args({span, elevation, element_cm});
    }
  }
}

BENCHMARK(BM_Table3)->Apply(Table3Args)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

int main(int argc, char** argv) {
  dInitODE2(0);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  dCloseODE();
  return 0;
}
