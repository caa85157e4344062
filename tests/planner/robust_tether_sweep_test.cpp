// Plans of teatro_wall and three stage maps, each planned state swept over its tracking
// tolerances and checked by brute force against the obstacle voxels.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/reference_queries.hpp"
#include "marsupial/mission/scenario_io.hpp"
#include "marsupial/pipeline/load_world.hpp"
#include "marsupial/planner/plan.hpp"

namespace marsupial::planner {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(MARSUPIAL_SHARED_DATA_DIR);

// The obstacle voxels hashed on a 0.5 m grid: a point's nearest cube within 0.5 m is found among
// the 27 cells around it, by the closed-form point-to-cube distance (neither the distance field
// nor maps' exact clearances).
class VoxelGrid {
 public:
  VoxelGrid(const maps::OccupancyMap& obstacles, const Box& box) {
    obstacles.ForEachOccupiedVoxel(box, [&](const Eigen::Vector3d& c, double size) {
      cells_[Key(c)].push_back({c, 0.5 * size});
    });
  }
  // Distance to the nearest cube, capped at 0.5 m.
  double Distance(const Eigen::Vector3d& p) const {
    double best = 0.5;
    const Eigen::Vector3i k = Cell(p);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(Pack(k + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const auto& [c, half] : it->second) {
            const double d = ((p - c).cwiseAbs().array() - half).cwiseMax(0.0).matrix().norm();
            best = std::min(best, d);
          }
        }
      }
    }
    return best;
  }

 private:
  static Eigen::Vector3i Cell(const Eigen::Vector3d& p) {
    return (p / 0.5).array().floor().cast<int>();
  }
  static long long Pack(const Eigen::Vector3i& k) {
    return (static_cast<long long>(k.x() + 100000) << 40) ^
           (static_cast<long long>(k.y() + 100000) << 20) ^ static_cast<long long>(k.z() + 100000);
  }
  static long long Key(const Eigen::Vector3d& p) { return Pack(Cell(p)); }
  std::unordered_map<long long, std::vector<std::pair<Eigen::Vector3d, double>>> cells_;
};

struct SweepResult {
  int states = 0;
  int clearance_violations = 0;
  int taut_violations = 0;
  double min_clearance = 1e9;
};

// 200 displaced states per waypoint (half on the ball's surface, half inside it; a quarter at
// L - δ, a quarter at L + δ, half uniformly between), each catenary sampled every 2 cm.
SweepResult Sweep(const PlanResult& plan, const Scenario& scenario, const VoxelGrid& voxels) {
  SweepResult out;
  std::mt19937_64 rng(2026);
  std::normal_distribution<double> normal;
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double r = scenario.planner.uav_tracking_tolerance;
  const double delta = scenario.planner.length_tracking_tolerance;
  for (const PlannedWaypoint& w : plan.waypoints) {
    const Eigen::Vector3d p_WO =
        w.p_WG + Eigen::AngleAxisd(w.yaw_WG, Eigen::Vector3d::UnitZ()) * scenario.robot.winch.p_GO;
    for (int k = 0; k < 200; ++k) {
      Eigen::Vector3d u(normal(rng), normal(rng), normal(rng));
      u.normalize();
      const Eigen::Vector3d p_WA = w.p_WA + (k % 2 == 0 ? r : r * std::cbrt(unit(rng))) * u;
      const double length = w.tether_length + (k % 4 == 0   ? -delta
                                               : k % 4 == 1 ? delta
                                                            : delta * (2.0 * unit(rng) - 1.0));
      ++out.states;
      if (length <= (p_WA - p_WO).norm()) {
        ++out.taut_violations;
        continue;
      }
      const catenary::Catenary shape =
          catenary::SolveCatenary({.p_WO = p_WO,
                                   .p_WA = p_WA,
                                   .length = length,
                                   .weight_per_length = scenario.tether.WeightPerLength(),
                                   .ground_z = w.p_WG.z()});
      const int count = static_cast<int>(std::ceil(shape.length / 0.02)) + 1;
      double nearest = 1e9;
      for (const Eigen::Vector3d& q : catenary::SamplePoints(shape, count))
        nearest = std::min(nearest, voxels.Distance(q));
      out.min_clearance = std::min(out.min_clearance, nearest);
      if (nearest < scenario.tether.clearance - 1e-3) ++out.clearance_violations;
    }
  }
  return out;
}

Scenario StageQuery(const std::string& stage, const std::string& start, const std::string& goal) {
  Scenario s;
  const fs::path scenarios = kData / "scenarios";
  s.map.path = (kData / "maps" / ((stage == "teatro_wall" ? std::string("teatro") : stage) + ".bt"))
                   .string();
  s.workspace = LoadReferenceWorkspace(scenarios / (stage + "_workspace.yaml"));
  s.start = LoadReferenceStart(scenarios / (stage + "_starts.yaml"), start);
  s.goal = LoadReferenceGoal(scenarios / (stage + "_goals.yaml"), goal);
  return s;
}

struct Query {
  std::string name;
  Scenario scenario;
};

TEST(RobustLengths, NoDisplacedStateOfAPlanBreaksTheTetherRulesAndNominalPlansDo) {
  if (!fs::exists(kData / "scenarios")) GTEST_SKIP() << "no shared data at " << kData;
  std::vector<Query> queries;
  queries.push_back(
      {"teatro_wall",
       LoadScenario(fs::path(MARSUPIAL_SOURCE_DIR) / "examples/scenarios/teatro_wall.yaml")});
  queries.push_back({"stage_1", StageQuery("stage_1", "test_1", "stage_1_pos_final_1")});
  queries.push_back({"stage_2", StageQuery("stage_2", "test_1", "stage_2_pos_final_1")});
  queries.push_back({"stage_5", StageQuery("stage_5", "test_1", "stage_5_pos_final_1")});
  queries.push_back({"stage_6", StageQuery("stage_6", "test_1", "stage_6_pos_comparison_1")});
  int nominal_violations = 0;
  int robust_solved = 0;
  int nominal_solved = 0;
  for (const Query& q : queries) {
    const maps::World world = pipeline::LoadWorld(q.scenario);
    const VoxelGrid voxels(world.obstacles, world.workspace.Inflated(2.0));
    for (const bool robust : {true, false}) {
      Scenario s = q.scenario;
      s.planner.robust_lengths = robust;
      s.planner.time_limit_s = 10.0;
      if (q.name == "teatro_wall" && robust) {
        // Few lengths clear its wall over the tolerance ball: seed 0 finds a robust path after
        // about 200,000 iterations (26 s), counted so that the plan is the same on any machine.
        s.seed = 0;
        s.planner.stop_rule = StopRule::kIterations;
        s.planner.iterations = 210000;
        s.planner.time_limit_s = 300.0;
      }
      const PlanResult plan = Plan(s, world);
      if (plan.status != PlanStatus::kSolved) {
        std::printf("%s robust %d: %s (%s)\n",
                    q.name.c_str(),
                    robust ? 1 : 0,
                    ToString(plan.status),
                    plan.reason.c_str());
        continue;
      }
      ++(robust ? robust_solved : nominal_solved);
      const SweepResult sweep = Sweep(plan, s, voxels);
      std::printf(
          "%s robust %d: %zu waypoints, %d states, %d clearance and %d taut violations, "
          "smallest clearance %.3f m\n",
          q.name.c_str(),
          robust ? 1 : 0,
          plan.waypoints.size(),
          sweep.states,
          sweep.clearance_violations,
          sweep.taut_violations,
          sweep.min_clearance);
      if (robust) {
        EXPECT_EQ(sweep.clearance_violations, 0) << q.name;
        EXPECT_EQ(sweep.taut_violations, 0) << q.name;
        EXPECT_GE(sweep.min_clearance, s.tether.clearance - 1e-3) << q.name;
      } else {
        nominal_violations += sweep.clearance_violations + sweep.taut_violations;
      }
    }
  }
  EXPECT_GT(nominal_violations, 0);
  EXPECT_GE(robust_solved, 4);
  EXPECT_GE(nominal_solved, 3);
}

}  // namespace
}  // namespace marsupial::planner
