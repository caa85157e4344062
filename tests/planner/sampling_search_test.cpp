// Tests of the OMPL layer on toy validity functions: every planner, the goal region, the cost.
#include "sampling_search.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace marsupial::planner {
namespace {

// A wall |x| < 0.5 up to z = 3 that the UGV cannot cross; the UAV may fly over it.
bool InWall(const Eigen::Vector3d& p) { return std::abs(p.x()) < 0.5 && p.z() < 3.0; }

bool Valid(const JointState& s) {
  return !InWall(s.uav) && !InWall({s.ugv.x(), s.ugv.y(), 0.0}) &&
         (s.uav.head<2>() - s.ugv).norm() < 9.0;
}

SamplingProblem WallProblem(PlannerKind kind) {
  SamplingProblem p;
  p.ugv_min = {-5, -5};
  p.ugv_max = {5, 5};
  p.uav_min = {-5, -5, 0};
  p.uav_max = {5, 5, 5};
  p.start = {Eigen::Vector2d(-4, 0), Eigen::Vector3d(-4, 0, 1.5)};
  p.goal_uav = {4, 0, 2};
  p.goal_states = {{Eigen::Vector2d(-4, 0), p.goal_uav}, {Eigen::Vector2d(3, 0), p.goal_uav}};
  p.config.planner = kind;
  p.config.time_limit_s = 3.0;
  p.state_valid = Valid;
  p.motion_valid = [](const JointState& a, const JointState& b) {
    for (int i = 0; i <= 40; ++i) {
      const double t = i / 40.0;
      if (!Valid({a.ugv + t * (b.ugv - a.ugv), a.uav + t * (b.uav - a.uav)})) return false;
    }
    return true;
  };
  return p;
}

class EveryPlanner : public ::testing::TestWithParam<PlannerKind> {};

TEST_P(EveryPlanner, FliesTheUavOverAWallTheUgvCannotCross) {
  const SamplingProblem problem = WallProblem(GetParam());
  const SamplingResult r = RunSamplingSearch(problem);
  ASSERT_TRUE(r.solved);
  ASSERT_GE(r.path.size(), 2u);
  EXPECT_LT((r.path.back().uav - problem.goal_uav).norm(), problem.goal_tolerance + 1e-9);
  EXPECT_EQ((r.path.front().uav - problem.start.uav).norm(), 0.0);
  double cost = 0.0;
  for (std::size_t i = 0; i < r.path.size(); ++i) {
    EXPECT_TRUE(Valid(r.path[i]));
    EXPECT_LT(r.path[i].ugv.x(), 0.0);  // the UGV never crosses
    if (i > 0) {
      EXPECT_TRUE(problem.motion_valid(r.path[i - 1], r.path[i]));
      cost +=
          (r.path[i].ugv - r.path[i - 1].ugv).norm() + (r.path[i].uav - r.path[i - 1].uav).norm();
    }
  }
  EXPECT_NEAR(r.cost, cost, 1e-9);
  // The UAV must climb over z = 3: at least the straight distance from start to goal.
  EXPECT_GT(r.cost, (problem.goal_uav - problem.start.uav).norm());
  EXPECT_GE(r.time_to_first_solution_s, 0.0);
  EXPECT_LE(r.time_to_first_solution_s, r.planning_time_s);
}

INSTANTIATE_TEST_SUITE_P(Planners,
                         EveryPlanner,
                         ::testing::Values(PlannerKind::kRrtStar,
                                           PlannerKind::kRrtConnect,
                                           PlannerKind::kPrmStar,
                                           PlannerKind::kBitStar,
                                           PlannerKind::kInformedRrtStar));

TEST(RunSamplingSearch, ReportsNoSolutionWhenTheGoalIsWalledOff) {
  SamplingProblem problem = WallProblem(PlannerKind::kRrtStar);
  problem.uav_max.z() = 2.5;  // the UAV can no longer fly over the wall
  problem.config.time_limit_s = 0.5;
  const SamplingResult r = RunSamplingSearch(problem);
  EXPECT_FALSE(r.solved);
  EXPECT_TRUE(r.path.empty());
  EXPECT_LT(r.time_to_first_solution_s, 0.0);
  EXPECT_GE(r.planning_time_s, 0.5);
}

TEST(RunSamplingSearch, IterationStopEndsAfterTheGivenIterations) {
  SamplingProblem problem = WallProblem(PlannerKind::kRrtStar);
  problem.config.stop_rule = StopRule::kIterations;
  problem.config.iterations = 1500;
  const SamplingResult r = RunSamplingSearch(problem);
  EXPECT_EQ(r.iterations, 1500);
}

TEST(RunSamplingSearch, ConvergenceStopsBeforeTheTimeLimit) {
  SamplingProblem problem = WallProblem(PlannerKind::kRrtStar);
  problem.config.stop_rule = StopRule::kConverged;
  problem.config.time_limit_s = 20.0;
  const SamplingResult r = RunSamplingSearch(problem);
  ASSERT_TRUE(r.solved);
  EXPECT_LT(r.planning_time_s, 19.0);
  EXPECT_GE(r.planning_time_s, r.time_to_first_solution_s + problem.config.convergence_window_s);
}

// A wall |x| < 0.5 up to the workspace top with a window |y| < 0.5, 1.5 < z < 2.5; a straight
// "tether" from (UGV, z = 1) to the UAV must not touch the wall either, so with the UGV on the
// near side both must thread the window.
bool InWindowWall(const Eigen::Vector3d& p) {
  return std::abs(p.x()) < 0.5 && !(std::abs(p.y()) < 0.5 && p.z() > 1.5 && p.z() < 2.5);
}

bool WindowValid(const JointState& s) {
  if (InWindowWall(s.uav) || InWindowWall({s.ugv.x(), s.ugv.y(), 0.0})) return false;
  const Eigen::Vector3d outlet(s.ugv.x(), s.ugv.y(), 1.0);
  for (int i = 0; i <= 200; ++i) {
    if (InWindowWall(outlet + (i / 200.0) * (s.uav - outlet))) return false;
  }
  return true;
}

TEST(RunSamplingSearch, ReachesTheGoalRegionWhenTheGivenGoalStatesAreOutOfReach) {
  SamplingProblem problem = WallProblem(PlannerKind::kRrtStar);
  problem.goal_uav = {3, 0.5, 2};
  // The only given goal state has its UGV beyond the wall, where the UGV cannot go: the goal
  // samples must take their UGV positions from the states the search reaches.
  problem.goal_states = {{Eigen::Vector2d(3, 0), problem.goal_uav}};
  problem.state_valid = WindowValid;
  problem.motion_valid = [](const JointState& a, const JointState& b) {
    for (int i = 0; i <= 40; ++i) {
      const double t = i / 40.0;
      if (!WindowValid({a.ugv + t * (b.ugv - a.ugv), a.uav + t * (b.uav - a.uav)})) return false;
    }
    return true;
  };
  ASSERT_TRUE(WindowValid(problem.start));
  ASSERT_TRUE(WindowValid(problem.goal_states[0]));
  const SamplingResult r = RunSamplingSearch(problem);
  ASSERT_TRUE(r.solved);
  EXPECT_LT((r.path.back().uav - problem.goal_uav).norm(), problem.goal_tolerance + 1e-9);
  for (const JointState& s : r.path) EXPECT_LT(s.ugv.x(), 0.0);
}

TEST(RunSamplingSearch, DrawsUniformUgvSamplesFromTheGivenDistribution) {
  SamplingProblem problem = WallProblem(PlannerKind::kRrtStar);
  problem.config.stop_rule = StopRule::kIterations;
  problem.config.iterations = 2000;
  // UGV samples on a strip |y| <= 1 through the start: every state the search checks lies
  // between the start and samples, so on the strip too.
  problem.sample_ugv = [](std::mt19937_64& rng) {
    std::uniform_real_distribution<double> x(-5.0, -0.5);
    std::uniform_real_distribution<double> y(-1.0, 1.0);
    return Eigen::Vector2d(x(rng), y(rng));
  };
  double largest_y = 0.0;
  problem.state_valid = [&largest_y](const JointState& s) {
    largest_y = std::max(largest_y, std::abs(s.ugv.y()));
    return Valid(s);
  };
  RunSamplingSearch(problem);
  EXPECT_GT(largest_y, 0.2);
  EXPECT_LE(largest_y, 1.0 + 1e-9);
}

double UgvLength(const SamplingResult& r) {
  double length = 0.0;
  for (std::size_t i = 1; i < r.path.size(); ++i)
    length += (r.path[i].ugv - r.path[i - 1].ugv).norm();
  return length;
}

TEST(RunSamplingSearch, CostWeighsTheUgvAndUavPathLengths) {
  SamplingProblem problem = WallProblem(PlannerKind::kRrtConnect);
  problem.config.ugv_cost_weight = 50.0;
  problem.config.uav_cost_weight = 0.5;
  const SamplingResult r = RunSamplingSearch(problem);
  ASSERT_TRUE(r.solved);
  double uav_length = 0.0;
  for (std::size_t i = 1; i < r.path.size(); ++i)
    uav_length += (r.path[i].uav - r.path[i - 1].uav).norm();
  EXPECT_NEAR(r.cost, 50.0 * UgvLength(r) + 0.5 * uav_length, 1e-9);
}

}  // namespace
}  // namespace marsupial::planner
