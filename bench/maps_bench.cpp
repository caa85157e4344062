// Benchmarks of the maps module: map loading, distance field builds and interpolated queries.
// Real maps come from MARSUPIAL_SHARED_DATA_DIR; benchmarks needing them skip when it is absent.
#include <cmath>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "marsupial/maps/distance_field.hpp"
#include "marsupial/maps/occupancy_map.hpp"

namespace {

using marsupial::Box;
using marsupial::maps::DistanceField;
using marsupial::maps::OccupancyMap;

std::filesystem::path SharedMap(const std::string& name) {
  return std::filesystem::path(MARSUPIAL_SHARED_DATA_DIR) / "maps" / name;
}

// teatro_wall_workspace.yaml and stage_7_workspace.yaml.
const Box kTeatroWall{{-9.0, -10.0, -0.5}, {4.7, 10.0, 6.2}};
const Box kStage7{{-22.0, -20.0, 0.0}, {22.0, 12.0, 14.0}};

const OccupancyMap* Teatro() {
  static const std::unique_ptr<OccupancyMap> map =
      std::filesystem::exists(SharedMap("teatro.bt"))
          ? std::make_unique<OccupancyMap>(OccupancyMap::Load(SharedMap("teatro.bt")))
          : nullptr;
  return map.get();
}

const DistanceField* TeatroWallField() {
  static const std::unique_ptr<DistanceField> field =
      Teatro() != nullptr ? std::make_unique<DistanceField>(
                                DistanceField::Build(*Teatro(), kTeatroWall, {.margin = 0.0}))
                          : nullptr;
  return field.get();
}

void LoadMap(benchmark::State& state, const std::string& name) {
  if (!std::filesystem::exists(SharedMap(name))) {
    state.SkipWithError("shared maps absent");
    return;
  }
  for (auto _ : state) {
    OccupancyMap map = OccupancyMap::Load(SharedMap(name));
    benchmark::DoNotOptimize(map);
  }
}
BENCHMARK_CAPTURE(LoadMap, stage_1, std::string("stage_1.bt"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMap, stage_4, std::string("stage_4.bt"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMap, stage_7, std::string("stage_7.bt"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMap, stage_7_obstacles, std::string("stage_7_obstacles.bt"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(LoadMap, teatro, std::string("teatro.bt"))->Unit(benchmark::kMillisecond);

void BuildTeatroWallField(benchmark::State& state) {
  if (Teatro() == nullptr) {
    state.SkipWithError("shared maps absent");
    return;
  }
  for (auto _ : state) {
    DistanceField field = DistanceField::Build(*Teatro(), kTeatroWall, {.margin = 0.0});
    state.counters["nodes"] = static_cast<double>(field.node_count());
    state.counters["MiB"] = static_cast<double>(field.memory_bytes()) / (1 << 20);
    benchmark::DoNotOptimize(field);
  }
}
BENCHMARK(BuildTeatroWallField)->Unit(benchmark::kSecond)->Iterations(3);

void BuildStage7Field(benchmark::State& state) {
  if (!std::filesystem::exists(SharedMap("stage_7_obstacles.bt"))) {
    state.SkipWithError("shared maps absent");
    return;
  }
  const OccupancyMap map = OccupancyMap::Load(SharedMap("stage_7_obstacles.bt"));
  for (auto _ : state) {
    DistanceField field = DistanceField::Build(map, kStage7, {.margin = 0.0});
    state.counters["nodes"] = static_cast<double>(field.node_count());
    state.counters["MiB"] = static_cast<double>(field.memory_bytes()) / (1 << 20);
    benchmark::DoNotOptimize(field);
  }
}
BENCHMARK(BuildStage7Field)->Unit(benchmark::kSecond)->Iterations(1);

// Points of random catenaries in the workspace, 5 cm apart along each.
std::vector<Eigen::Vector3d> CatenaryPoints(const Box& box, std::size_t count) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  points.reserve(count);
  const Eigen::Vector3d size = box.Size();
  while (points.size() < count) {
    const Eigen::Vector3d start = box.min + Eigen::Vector3d(u(rng), u(rng), 0.1).cwiseProduct(size);
    const double heading = 2.0 * M_PI * u(rng);
    const double span = 2.0 + 6.0 * u(rng);
    const double a = 1.0 + 4.0 * u(rng);
    const int samples = static_cast<int>(span / 0.05);
    for (int i = 0; i <= samples && points.size() < count; ++i) {
      const double s = i * 0.05 - 0.5 * span;
      const Eigen::Vector3d p = start + Eigen::Vector3d(std::cos(heading) * (s + 0.5 * span),
                                                        std::sin(heading) * (s + 0.5 * span),
                                                        a * (std::cosh(s / a) - 1.0));
      points.push_back(box.Clamp(p));
    }
  }
  return points;
}

std::vector<Eigen::Vector3d> RandomPoints(const Box& box, std::size_t count) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> points(count);
  for (auto& p : points)
    p = box.min + Eigen::Vector3d(u(rng), u(rng), u(rng)).cwiseProduct(box.Size());
  return points;
}

void Query(benchmark::State& state, const std::vector<Eigen::Vector3d>& points) {
  const DistanceField* field = TeatroWallField();
  if (field == nullptr) {
    state.SkipWithError("shared maps absent");
    return;
  }
  for (auto _ : state) {
    double sum = 0.0;
    Eigen::Vector3d gradient;
    for (const Eigen::Vector3d& p : points) {
      sum += field->Distance(p, &gradient);
      sum += gradient.x();
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points.size()));
}

void QueryAlongCatenaries(benchmark::State& state) {
  static const std::vector<Eigen::Vector3d> points = CatenaryPoints(kTeatroWall, 1 << 20);
  Query(state, points);
}
BENCHMARK(QueryAlongCatenaries)->Unit(benchmark::kMillisecond);

void QueryRandomPoints(benchmark::State& state) {
  static const std::vector<Eigen::Vector3d> points = RandomPoints(kTeatroWall, 1 << 20);
  Query(state, points);
}
BENCHMARK(QueryRandomPoints)->Unit(benchmark::kMillisecond);

// The same 4096 catenary points over and over: the field's cells stay in cache, so this is the
// arithmetic's own rate.
void QueryCachedPoints(benchmark::State& state) {
  static const std::vector<Eigen::Vector3d> points = CatenaryPoints(kTeatroWall, 4096);
  Query(state, points);
}
BENCHMARK(QueryCachedPoints);

}  // namespace

BENCHMARK_MAIN();
