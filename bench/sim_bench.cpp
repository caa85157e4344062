// Both tether backends in one run, side by side, on one core (CPU time of this process).
//
// Both scenes run the whole simulator (controllers, ODE world, recording at the default rates),
// the UGV still, N elements of 0.15 m (none on the drum, drum capacity raised), the UAV holding
// its start point, the tether at rest at start. Scene "hanging": no ground and no map, the UAV at
// 45 degrees elevation from the outlet where the tether is 20 % longer than the straight
// distance, the tether in its static catenary. Scene "lying": flat ground, the UAV 5 m up and
// 5 m away, the excess tether laid straight on the ground along the UGV-to-UAV line, contacts on.
//
// Each backend at its own step: ode at sim.step (1 ms, 50 iterations), exact at the step its
// tension limit picks for the scene (ExactChain::StableStep at the hanging scene's static
// tension). Counters: *_rtf (simulated / CPU seconds), exact_step_s, ratio = exact_rtf /
// ode_rtf, and accuracy figures per backend after the first second: the largest relative
// stretch of the recorded tether (polyline through its joints against the deployed length) and,
// lying, the deepest joint below the ground [m].
#include <algorithm>
#include <cmath>
#include <ctime>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "marsupial/eval/csv_recorder.hpp"
#include "marsupial/mission/input_error.hpp"
#include "marsupial/sim/exact_chain.hpp"
#include "marsupial/sim/model.hpp"
#include "marsupial/sim/recorder.hpp"
#include "marsupial/sim/simulation.hpp"

#include "hanging_catenary.hpp"

namespace {

using Eigen::Vector3d;
using marsupial::TetherBackend;

constexpr double kElement = 0.15;
constexpr double kSettle = 1.0;  // [s] accuracy figures from then on.

double CpuSeconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Largest relative stretch of a recorded tether: the polyline through the hanging joints
// against their arc length.
double Stretch(const std::vector<Vector3d>& joints, double arc) {
  double polyline = 0.0;
  for (std::size_t k = 1; k < joints.size(); ++k) polyline += (joints[k] - joints[k - 1]).norm();
  return arc > 0.0 ? std::abs(polyline - arc) / arc : 0.0;
}

// The step the exact backend picks for a chain settled through `joints` with both ends held,
// rounded down to 0.1 ms.
double ExactStep(const marsupial::TetherConfig& tether, const std::vector<Vector3d>& joints) {
  marsupial::sim::ExactChain chain(marsupial::sim::ExactChainParamsFrom(tether), joints);
  marsupial::sim::ChainEnd a;
  a.p_W = joints.front();
  marsupial::sim::ChainEnd b;
  b.p_W = joints.back();
  for (int i = 0; i < 200; ++i) chain.Step(chain.StableStep(), a, b);
  return std::floor(chain.StableStep() * 1e4) / 1e4;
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
  MeasuringRecorder(double arc, double radius)
      : csv_(uav_, ugv_, events_, tether_), arc_(arc), radius_(radius) {}
  void Uav(const marsupial::sim::UavRow& row) override { csv_.Uav(row); }
  void Ugv(const marsupial::sim::UgvRow& row) override { csv_.Ugv(row); }
  void Event(const marsupial::sim::EventRow& row) override { csv_.Event(row); }
  void Tether(double t, const std::vector<marsupial::sim::TetherJointRow>& joints) override {
    csv_.Tether(t, joints);
    if (t < kSettle) return;
    points_.clear();
    for (const auto& j : joints) {
      if (j.on_drum) continue;
      points_.push_back(j.p_W);
      deepest = std::min(deepest, j.p_W.z() - radius_);
    }
    stretch = std::max(stretch, Stretch(points_, arc_));
  }
  void Flush() override { csv_.Flush(); }
  double stretch = 0.0;
  double deepest = 0.0;  // Lowest joint surface below z = 0 [m].

 private:
  std::ostringstream uav_, ugv_, events_, tether_;
  marsupial::eval::CsvRecorder csv_;
  double arc_;
  double radius_;
  std::vector<Vector3d> points_;
};

struct SceneResult {
  double rtf = 0.0;      // Simulated / CPU seconds.
  double stretch = 0.0;  // Largest relative stretch of the recorded tether.
  double deepest = 0.0;  // Lowest joint below the ground [m] (lying).
  std::string error;
};

// The lying scene's tether from the UAV (joint 0) to the outlet: a straight rise from the UAV to
// a touch-down point beyond it, straight along the ground back to below the outlet, then up to
// the outlet; consecutive joints exactly one element apart.
std::vector<Vector3d> LyingJoints(int n, const Vector3d& p_WA, const Vector3d& p_WO, double rest) {
  const Vector3d below(p_WO.x(), p_WO.y(), rest);
  auto walk = [&](double touch_x, std::vector<Vector3d>* joints) {
    const std::vector<Vector3d> path = {p_WA, Vector3d(touch_x, 0.0, rest), below, p_WO};
    joints->assign(1, p_WA);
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
      if (!found) return -1.0;  // The path ran out: too short.
    }
    return (joints->back() - p_WO).norm() - kElement;
  };
  // Bisection on the touch-down point: the last joint lands one element from the outlet.
  std::vector<Vector3d> joints;
  double lo = p_WA.x();
  double hi = p_WA.x() + 0.5 * n * kElement;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (walk(mid, &joints) < 0.0) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  walk(hi, &joints);
  joints.push_back(p_WO);
  return joints;
}

enum class Scene { kHanging, kLying };

SceneResult RunScene(Scene scene, int n, TetherBackend backend, double step_s, double sim_time_s) {
  marsupial::RobotConfig robot;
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
  marsupial::sim::Model model = marsupial::sim::MakeModel(robot, tether, sim);
  const Vector3d p_WO = robot.winch.p_GO;
  marsupial::sim::SimulationOptions options;
  Vector3d p_WA;
  if (scene == Scene::kHanging) {
    model.ground_plane = false;
    p_WA = p_WO + length / 1.2 * Vector3d(std::sqrt(0.5), 0.0, std::sqrt(0.5));
  } else {
    p_WA = p_WO + Vector3d(5.0, 0.0, 5.0);
    options.initial_joints = LyingJoints(n, p_WA, p_WO, tether.radius);
  }
  options.uav_start = p_WA;
  options.deployed_length = length;
  marsupial::Mission mission;
  mission.waypoints.push_back(
      {.p_WG = Vector3d::Zero(), .yaw_WG = 0.0, .p_WA = p_WA, .tether_length = length});
  MeasuringRecorder recorder(length, tether.radius);
  SceneResult result;
  const double cpu_start = CpuSeconds();
  try {
    const auto summary = marsupial::sim::Simulate(model, mission, std::move(options), &recorder);
    if (summary.status == marsupial::sim::SimStatus::kDiverged) result.error = summary.message;
    result.rtf = summary.sim_time_s / (CpuSeconds() - cpu_start);
  } catch (const marsupial::InputError& e) {
    result.error = e.what();
  }
  result.stretch = recorder.stretch;
  result.deepest = recorder.deepest;
  return result;
}

void BothBackends(benchmark::State& state, Scene scene) {
  const int n = static_cast<int>(state.range(0));
  const marsupial::TetherConfig tether = SceneTether(n);
  const Vector3d p_WO = marsupial::RobotConfig{}.winch.p_GO;
  const double ode_step = marsupial::SimConfig{}.step_s;
  // Both scenes: the step for the hanging scene's static tension (lying, the tether's hanging
  // part pulls less).
  const double exact_step =
      ExactStep(tether, marsupial::bench::HangingCatenaryJoints(n, kElement, p_WO));
  const double ode_time = n <= 100 ? 4.0 : 2.0;
  const double exact_time = 20.0;
  SceneResult ode;
  SceneResult exact;
  for (auto _ : state) {
    ode = RunScene(scene, n, TetherBackend::kOde, ode_step, ode_time);
    exact = RunScene(scene, n, TetherBackend::kExact, exact_step, exact_time);
  }
  if (!ode.error.empty()) state.SkipWithError(("ode: " + ode.error).c_str());
  if (!exact.error.empty()) state.SkipWithError(("exact: " + exact.error).c_str());
  state.counters["ode_rtf"] = ode.rtf;
  state.counters["exact_rtf"] = exact.rtf;
  state.counters["ratio"] = ode.rtf > 0.0 ? exact.rtf / ode.rtf : 0.0;
  state.counters["exact_step_s"] = exact_step;
  state.counters["ode_stretch"] = ode.stretch;
  state.counters["exact_stretch"] = exact.stretch;
  if (scene == Scene::kLying) {
    state.counters["ode_deepest_m"] = ode.deepest;
    state.counters["exact_deepest_m"] = exact.deepest;
  }
}

void Hanging(benchmark::State& state) { BothBackends(state, Scene::kHanging); }
void Lying(benchmark::State& state) { BothBackends(state, Scene::kLying); }

BENCHMARK(Hanging)->Arg(100)->Arg(300)->Arg(700)->Iterations(1)->Unit(benchmark::kSecond);
BENCHMARK(Lying)->Arg(100)->Arg(300)->Arg(700)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
