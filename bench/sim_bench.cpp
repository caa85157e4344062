// Both tether backends in one run, side by side, on one core (CPU time of this process).
//
// Both scenes run the whole simulator (controllers, ODE world, recording at the default rates),
// the UGV still, N elements of 0.15 m (none on the drum, drum capacity raised), the UAV holding
// its start point, the tether at rest at start. Scene "hanging": no ground and no map, the UAV at
// 45 degrees elevation from the outlet where the tether is 20 % longer than the straight
// distance, the tether in its static catenary. Scene "lying": flat ground, contacts on, the
// tether in static equilibrium: a catenary from the UAV 5 m up down to the ground, the rest
// straight along the ground towards the UGV and a catenary of the same horizontal tension up to
// the outlet (the UAV as far out as the tether's length puts it: 100 m at N = 700). Scene "lying
// on voxels": the same on a map's floor of 0.05 m voxels, whose contacts are voxel contacts.
//
// Every run simulates kSimTime. Each backend runs once at sim.step (1 ms, the default) and once
// at its best setting: the largest step of kSteps at which the scene's bounds hold (the UAV
// within kHoldBound of its point and, lying, no joint deeper than kDepthBound below the ground,
// after the first second, the run not diverged; b_best_step_ms 0 when no step of kSteps holds
// them, the figures then those of the smallest step). Counters per backend b: b_rtf (from
// kSettle on, like the accuracy figures), b_rtf_run (the whole run, its start included), b_hold_mm,
// b_deepest_mm, b_stretch and b_substeps (the most tether sub-steps in one step) at 1 ms; the
// same with b_best_ and b_best_step_ms at the best setting; ratio (exact / ode real-time factor
// at 1 ms) and best_ratio. MultiRate*: the exact backend at its defaults against lock-step.
// Contacts: the exact backend at its defaults, hanging, lying and lying on voxels, with each lying
// scene's cost per step against hanging (plane_cost, voxels_cost).
#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "marsupial/catenary/solver.hpp"
#include "marsupial/eval/csv_recorder.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/recorder.hpp"
#include "marsupial/sim/simulation.hpp"

namespace {

using Eigen::Vector3d;
using marsupial::TetherBackend;

constexpr double kElement = 0.15;
constexpr double kSettle = 1.0;           // [s] accuracy figures from then on.
constexpr double kSimTime = 3.0;          // [s] simulated by every run.
constexpr double kHoldBound = 5e-3;       // [m] UAV distance from its point.
constexpr double kDepthBound = 2e-3;      // [m] joint below the ground.
constexpr double kLyingHeight = 5.0;      // [m] the UAV above the ground, lying.
constexpr double kAccelerationRun = 5.0;  // [m] the accelerating UAV's run.
constexpr double kLyingCatenary = 3.0;    // [m] the lying tether's catenary parameter.
// The steps tried for a backend's best setting, largest first [s].
constexpr double kSteps[] = {0.02, 0.01, 0.005, 0.002, 0.001, 0.0005};

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Largest relative stretch of a recorded tether: consecutive hanging joints against the rest
// length the first one records.
double Stretch(const std::vector<marsupial::sim::TetherJointRow>& joints) {
  double stretch = 0.0;
  for (std::size_t k = 1; k < joints.size(); ++k) {
    const auto& a = joints[k - 1];
    const auto& b = joints[k];
    if (a.on_drum || b.on_drum || a.rest_length <= 0.0) continue;
    stretch = std::max(stretch, std::abs((b.p_W - a.p_W).norm() - a.rest_length) / a.rest_length);
  }
  return stretch;
}

marsupial::TetherConfig SceneTether(int n) {
  marsupial::TetherConfig tether;
  tether.initial_free_elements = n;
  tether.initial_free_element_length = kElement;
  tether.element_length = kElement;
  tether.coiled_elements = 0;
  tether.max_length = n * kElement;
  return tether;
}

// Forwards rows to a CSV recorder and measures the recorded tether's stretch.
class MeasuringRecorder final : public marsupial::sim::Recorder {
 public:
  MeasuringRecorder(double radius, const Vector3d& hold_point)
      : csv_(uav_, ugv_, events_, tether_), radius_(radius), hold_point_(hold_point) {}
  void Uav(const marsupial::sim::UavRow& row) override {
    csv_.Uav(row);
    rows.push_back(row);
    if (row.t >= kSettle && settle_cpu < 0.0) {
      settle_cpu = CpuSeconds();
      settle_t = row.t;
    }
    if (row.t >= kSettle) hold = std::max(hold, (row.p_WA - hold_point_).norm());
  }
  void Ugv(const marsupial::sim::UgvRow& row) override { csv_.Ugv(row); }
  void Event(const marsupial::sim::EventRow& row) override { csv_.Event(row); }
  void Tether(double t, const std::vector<marsupial::sim::TetherJointRow>& joints) override {
    csv_.Tether(t, joints);
    if (t < kSettle) return;
    for (const auto& j : joints) {
      if (!j.on_drum) deepest = std::min(deepest, j.p_W.z() - radius_);
    }
    stretch = std::max(stretch, Stretch(joints));
  }
  void Flush() override { csv_.Flush(); }
  double stretch = 0.0;
  double deepest = 0.0;      // Lowest joint surface below z = 0 [m].
  double hold = 0.0;         // Largest UAV distance from its point [m].
  double settle_cpu = -1.0;  // CPU time [s] at the first row from kSettle on, and its time.
  double settle_t = 0.0;
  std::vector<marsupial::sim::UavRow> rows;

 private:
  std::ostringstream uav_, ugv_, events_, tether_;
  marsupial::eval::CsvRecorder csv_;
  double radius_;
  Vector3d hold_point_;
};

struct SceneResult {
  double step_s = 0.0;
  double chain_step_s = 0.0;  // Longest step of the tether [s].
  double rtf = 0.0;           // Simulated / CPU seconds from kSettle on.
  double rtf_run = 0.0;       // Simulated / CPU seconds of the whole run (start and settling).
  double stretch = 0.0;       // Largest relative stretch of the recorded tether.
  double deepest = 0.0;       // Lowest joint below the ground [m] (lying).
  double hold = 0.0;          // Largest UAV distance from its point [m].
  double substeps = 1.0;      // Most tether sub-steps in one step.
  // Largest relative error of the UAV's tether force against the static catenary's end
  // tension, after kSettle (hanging).
  double force_error = 0.0;
  std::vector<marsupial::sim::UavRow> rows;
  std::string error;
};

// Joints from path.front() along the polyline `path`, consecutive ones exactly one element
// apart, n in all; false when the path runs out first.
bool WalkPath(const std::vector<Vector3d>& path, int n, std::vector<Vector3d>* joints) {
  joints->assign(1, path.front());
  std::size_t segment = 0;
  double along = 0.0;  // Position on path[segment] -> path[segment + 1], in [0, 1].
  for (int k = 1; k < n; ++k) {
    const Vector3d from = joints->back();
    // The first point further along the path exactly one element from the last joint.
    bool found = false;
    while (segment + 1 < path.size() && !found) {
      const Vector3d p0 = path[segment];
      const Vector3d d = path[segment + 1] - p0;
      const double a = d.squaredNorm();
      const double b = 2.0 * d.dot(p0 - from);
      const double c = (p0 - from).squaredNorm() - kElement * kElement;
      const double disc = b * b - 4.0 * a * c;
      if (disc >= 0.0) {
        const double t = (-b + std::sqrt(disc)) / (2.0 * a);
        if (t >= along && t <= 1.0) {
          joints->push_back(p0 + t * d);
          along = t;
          found = true;
          continue;
        }
      }
      ++segment;
      along = 0.0;
    }
    if (!found) return false;
  }
  return true;
}

struct LyingStart {
  Vector3d p_WA;
  std::vector<Vector3d> joints;  // UAV first, outlet last.
};

// The lying scene in static equilibrium (without friction): from the UAV kLyingHeight up, a
// catenary down to its vertex on the ground, the rest straight along the ground towards the
// outlet, and a catenary of the same horizontal tension (parameter kLyingCatenary) from its
// vertex up to the outlet; the UAV as far along +x as the tether's length puts it.
LyingStart Lying(int n, const Vector3d& p_WO, double radius) {
  const double a = kLyingCatenary;
  // A catenary rising `height` from its vertex: horizontal extent and points from the vertex.
  auto rise = [&](double height) { return a * std::acosh(1.0 + height / a); };
  const double x_outlet = rise(p_WO.z() - radius);
  const double x_uav = rise(kLyingHeight - radius);
  auto path = [&](double ground) {
    constexpr int kSamples = 4000;
    std::vector<Vector3d> points;
    const double x_touch_uav = p_WO.x() + x_outlet + ground;
    for (int k = kSamples; k >= 0; --k) {  // UAV down to its touch-down point.
      const double x = x_uav * k / kSamples;
      points.emplace_back(x_touch_uav + x, p_WO.y(), radius + a * (std::cosh(x / a) - 1.0));
    }
    for (int k = 0; k <= kSamples; ++k) {  // Touch-down below the outlet up to the outlet.
      const double x = x_outlet * k / kSamples;
      points.emplace_back(p_WO.x() + x_outlet - x, p_WO.y(), radius + a * (std::cosh(x / a) - 1.0));
    }
    return points;
  };
  // Bisection on the ground length: the last joint lands one element from the outlet.
  LyingStart start;
  double lo = 0.0;
  double hi = n * kElement;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const bool reaches =
        WalkPath(path(mid), n, &start.joints) && (start.joints.back() - p_WO).norm() >= kElement;
    (reaches ? hi : lo) = mid;
  }
  const std::vector<Vector3d> points = path(hi);
  WalkPath(points, n, &start.joints);
  start.joints.push_back(p_WO);
  start.p_WA = points.front();
  return start;
}

// kAccelerating: the hanging scene's start, the UAV sent kAccelerationRun along +x at its speed
// limit (it accelerates at robot.uav.max_accel). kLyingOnVoxels: the lying scene on a map's
// floor of 0.05 m voxels (MakeFlatWorld) instead of the ground plane.
enum class Scene { kHanging, kLying, kLyingOnVoxels, kAccelerating };

// The UAV's tether force against the static catenary's tension at the UAV, largest relative
// error over the rows after kSettle.
double ForceError(const std::vector<marsupial::sim::UavRow>& rows,
                  const Vector3d& p_WO,
                  const Vector3d& p_WA,
                  double length,
                  double weight_per_length) {
  marsupial::catenary::CatenaryProblem problem;
  problem.p_WO = p_WO;
  problem.p_WA = p_WA;
  problem.length = length;
  problem.weight_per_length = weight_per_length;
  const double tension = marsupial::catenary::SolveCatenary(problem).tension_A;
  double error = 0.0;
  for (const auto& row : rows) {
    if (row.t >= kSettle) error = std::max(error, std::abs(row.tension - tension) / tension);
  }
  return error;
}

SceneResult RunScene(Scene scene,
                     int n,
                     TetherBackend backend,
                     double step_s,
                     double sim_time_s,
                     double tether_max_step_s = marsupial::SimConfig{}.tether_max_step_s) {
  marsupial::RobotConfig robot;
  // Accelerating at robot.uav.max_accel up to its speed limit.
  if (scene == Scene::kAccelerating) robot.uav.cruise_speed = robot.uav.max_speed;
  const marsupial::TetherConfig tether = SceneTether(n);
  const double length = n * kElement;
  robot.winch.capacity = length;
  marsupial::SimConfig sim;
  sim.backend = backend;
  sim.step_s = step_s;
  sim.winch_mode = marsupial::WinchMode::kPtr;
  sim.uav_tolerance = 1e-9;  // Never "reached": the UAV holds its point for the whole run.
  sim.waypoint_timeout_s = 1e9;
  sim.max_sim_time_s = sim_time_s;
  sim.tether_max_step_s = tether_max_step_s;
  const Vector3d p_WO = robot.winch.p_GO;
  const bool lying = scene == Scene::kLying || scene == Scene::kLyingOnVoxels;
  LyingStart start;
  if (lying) start = Lying(n, p_WO, tether.radius);
  std::optional<marsupial::maps::World> world;
  if (scene == Scene::kLyingOnVoxels) {
    const marsupial::Box box =
        marsupial::Box::Empty().Including(p_WO).Including(start.p_WA).Inflated(1.0);
    marsupial::maps::WorldOptions coarse;  // The field is never read here.
    coarse.field.resolution = 0.5;
    world = marsupial::maps::MakeFlatWorld(box, 0.05, coarse);
  }
  marsupial::sim::Model model =
      marsupial::sim::MakeModel(robot, tether, sim, world ? &*world : nullptr);
  marsupial::sim::SimulationOptions options;
  Vector3d p_WA;
  if (!lying) {
    model.ground_plane = false;
    p_WA = p_WO + length / 1.2 * Vector3d(std::sqrt(0.5), 0.0, std::sqrt(0.5));
  } else {
    p_WA = start.p_WA;
    options.initial_joints = std::move(start.joints);
  }
  options.uav_start = p_WA;
  options.deployed_length = length;
  const Vector3d target =
      scene == Scene::kAccelerating ? Vector3d(p_WA + kAccelerationRun * Vector3d::UnitX()) : p_WA;
  marsupial::Mission mission;
  mission.waypoints.push_back(
      {.p_WG = Vector3d::Zero(), .yaw_WG = 0.0, .p_WA = target, .tether_length = length});
  MeasuringRecorder recorder(tether.radius, p_WA);
  SceneResult result;
  result.step_s = step_s;
  const double cpu_start = CpuSeconds();
  try {
    const auto summary = marsupial::sim::Simulate(model, mission, std::move(options), &recorder);
    if (summary.status == marsupial::sim::SimStatus::kDiverged) result.error = summary.message;
    const double cpu_end = CpuSeconds();
    result.rtf_run = summary.sim_time_s / (cpu_end - cpu_start);
    if (recorder.settle_cpu >= 0.0 && summary.sim_time_s > recorder.settle_t) {
      result.rtf = (summary.sim_time_s - recorder.settle_t) / (cpu_end - recorder.settle_cpu);
    }
    result.chain_step_s = summary.tether_step_max_s;
    if (summary.tether_step_min_s > 0.0) {
      result.substeps = std::round(summary.step_s / summary.tether_step_min_s);
    }
  } catch (const marsupial::InputError& e) {
    result.error = e.what();
  }
  result.stretch = recorder.stretch;
  result.deepest = recorder.deepest;
  result.hold = recorder.hold;
  if (scene == Scene::kHanging) {
    result.force_error =
        ForceError(recorder.rows, p_WO, p_WA, length, tether.linear_density * marsupial::kGravity);
  }
  result.rows = std::move(recorder.rows);
  return result;
}

// The hold bound in both scenes, the depth bound on the ground (the hanging scene has none).
bool WithinBounds(Scene scene, const SceneResult& r) {
  return r.error.empty() && r.hold <= kHoldBound &&
         (scene == Scene::kHanging || -r.deepest <= kDepthBound);
}

// The run at the largest step of kSteps at which the scene's bounds hold; when none does, the
// smallest step's run with step_s = 0.
SceneResult BestSetting(Scene scene, int n, TetherBackend backend) {
  SceneResult run;
  for (const double step : kSteps) {
    run = RunScene(scene, n, backend, step, kSimTime);
    if (WithinBounds(scene, run)) return run;
  }
  run.step_s = 0.0;
  return run;
}

void SetCounters(benchmark::State& state,
                 Scene scene,
                 const std::string& prefix,
                 const SceneResult& r) {
  state.counters[prefix + "rtf"] = r.rtf;
  state.counters[prefix + "rtf_run"] = r.rtf_run;
  state.counters[prefix + "hold_mm"] = 1e3 * r.hold;
  if (scene == Scene::kLying || scene == Scene::kLyingOnVoxels)
    state.counters[prefix + "deepest_mm"] = -1e3 * std::min(0.0, r.deepest);
  state.counters[prefix + "stretch"] = r.stretch;
  state.counters[prefix + "substeps"] = r.substeps;
}

void BothBackends(benchmark::State& state, Scene scene) {
  const int n = static_cast<int>(state.range(0));
  const double step = marsupial::SimConfig{}.step_s;
  SceneResult ode, exact, ode_best, exact_best;
  for (auto _ : state) {
    ode = RunScene(scene, n, TetherBackend::kOde, step, kSimTime);
    exact = RunScene(scene, n, TetherBackend::kExact, step, kSimTime);
    ode_best = BestSetting(scene, n, TetherBackend::kOde);
    exact_best = BestSetting(scene, n, TetherBackend::kExact);
  }
  for (const auto& [name, r] : {std::pair{"ode", &ode}, std::pair{"exact", &exact}}) {
    if (!r->error.empty()) state.SkipWithError((std::string(name) + ": " + r->error).c_str());
  }
  SetCounters(state, scene, "ode_", ode);
  SetCounters(state, scene, "exact_", exact);
  SetCounters(state, scene, "ode_best_", ode_best);
  SetCounters(state, scene, "exact_best_", exact_best);
  state.counters["ode_best_step_ms"] = 1e3 * ode_best.step_s;
  state.counters["exact_best_step_ms"] = 1e3 * exact_best.step_s;
  state.counters["ratio"] = ode.rtf > 0.0 ? exact.rtf / ode.rtf : 0.0;
  state.counters["best_ratio"] = ode_best.rtf > 0.0 ? exact_best.rtf / ode_best.rtf : 0.0;
}

// The exact backend at its defaults (the chain at its own step inside the 1 ms world) against
// the same in lock-step (tether_max_step = step), on one scene: real-time factors, hold,
// depth, force error against the static catenary and, between the two runs at equal row times,
// the largest UAV position and tension differences.
void MultiRate(benchmark::State& state, Scene scene) {
  const int n = static_cast<int>(state.range(0));
  const double step = marsupial::SimConfig{}.step_s;
  SceneResult multi, lock;
  for (auto _ : state) {
    multi = RunScene(scene, n, TetherBackend::kExact, step, kSimTime);
    lock = RunScene(scene, n, TetherBackend::kExact, step, kSimTime, step);
  }
  for (const SceneResult* r : {&multi, &lock}) {
    if (!r->error.empty()) state.SkipWithError(r->error.c_str());
  }
  double path = 0.0;
  double tension = 0.0;
  for (std::size_t k = 0; k < std::min(multi.rows.size(), lock.rows.size()); ++k) {
    path = std::max(path, (multi.rows[k].p_WA - lock.rows[k].p_WA).norm());
    tension = std::max(tension, std::abs(multi.rows[k].tension - lock.rows[k].tension));
  }
  for (const auto& [prefix, r] : {std::pair{"multi_", &multi}, std::pair{"lock_", &lock}}) {
    SetCounters(state, scene, prefix, *r);
    state.counters[std::string(prefix) + "chain_step_ms"] = 1e3 * r->chain_step_s;
    if (scene == Scene::kHanging)
      state.counters[std::string(prefix) + "force_error"] = r->force_error;
  }
  state.counters["path_diff_mm"] = 1e3 * path;
  state.counters["tension_diff_N"] = tension;
  state.counters["speedup"] = lock.rtf > 0.0 ? multi.rtf / lock.rtf : 0.0;
}

// The exact backend at its defaults on the hanging scene and on the lying one, on the ground
// plane and on voxels: real-time factors and each lying run's cost per step against hanging.
void Contacts(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const double step = marsupial::SimConfig{}.step_s;
  SceneResult hanging, plane, voxels;
  for (auto _ : state) {
    hanging = RunScene(Scene::kHanging, n, TetherBackend::kExact, step, kSimTime);
    plane = RunScene(Scene::kLying, n, TetherBackend::kExact, step, kSimTime);
    voxels = RunScene(Scene::kLyingOnVoxels, n, TetherBackend::kExact, step, kSimTime);
  }
  for (const SceneResult* r : {&hanging, &plane, &voxels}) {
    if (!r->error.empty()) state.SkipWithError(r->error.c_str());
  }
  SetCounters(state, Scene::kHanging, "hanging_", hanging);
  SetCounters(state, Scene::kLying, "plane_", plane);
  SetCounters(state, Scene::kLyingOnVoxels, "voxels_", voxels);
  state.counters["plane_cost"] = plane.rtf > 0.0 ? hanging.rtf / plane.rtf : 0.0;
  state.counters["voxels_cost"] = voxels.rtf > 0.0 ? hanging.rtf / voxels.rtf : 0.0;
}

void Hanging(benchmark::State& state) { BothBackends(state, Scene::kHanging); }
void MultiRateHanging(benchmark::State& state) { MultiRate(state, Scene::kHanging); }
void MultiRateLying(benchmark::State& state) { MultiRate(state, Scene::kLying); }
void MultiRateAccelerating(benchmark::State& state) { MultiRate(state, Scene::kAccelerating); }
void Lying(benchmark::State& state) { BothBackends(state, Scene::kLying); }

BENCHMARK(Hanging)->Arg(100)->Arg(300)->Arg(700)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(Lying)->Arg(100)->Arg(300)->Arg(700)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(Contacts)->Arg(100)->Arg(700)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(MultiRateHanging)->Arg(700)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(MultiRateLying)->Arg(700)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(MultiRateAccelerating)->Arg(100)->Arg(700)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
