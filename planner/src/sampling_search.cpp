// The OMPL setup: compound state space, validity callbacks, goal region, cost, stopping rule.
#include "sampling_search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

#include <ompl/base/Goal.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace marsupial::planner {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using Clock = std::chrono::steady_clock;

JointState ToJoint(const ob::State* state) {
  const auto* compound = state->as<ob::CompoundState>();
  const auto* ugv = compound->as<ob::RealVectorStateSpace::StateType>(0)->values;
  const auto* uav = compound->as<ob::RealVectorStateSpace::StateType>(1)->values;
  return {Eigen::Vector2d(ugv[0], ugv[1]), Eigen::Vector3d(uav[0], uav[1], uav[2])};
}

void FromJoint(const JointState& joint, ob::State* state) {
  auto* compound = state->as<ob::CompoundState>();
  auto* ugv = compound->as<ob::RealVectorStateSpace::StateType>(0)->values;
  auto* uav = compound->as<ob::RealVectorStateSpace::StateType>(1)->values;
  ugv[0] = joint.ugv.x();
  ugv[1] = joint.ugv.y();
  uav[0] = joint.uav.x();
  uav[1] = joint.uav.y();
  uav[2] = joint.uav.z();
}

double WeightedLength(const JointState& a, const JointState& b, const PlannerConfig& config) {
  return config.ugv_cost_weight * (b.ugv - a.ugv).norm() +
         config.uav_cost_weight * (b.uav - a.uav).norm();
}

// Cost = weighted sum of the UGV and UAV path lengths; the straight-line cost is a lower bound.
class WeightedPathLength : public ob::OptimizationObjective {
 public:
  WeightedPathLength(const ob::SpaceInformationPtr& si, const PlannerConfig& config)
      : ob::OptimizationObjective(si), config_(config) {
    description_ = "Weighted UGV + UAV path length";
    setCostThreshold(ob::Cost(0.0));
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* s1, const ob::State* s2) const override {
    return ob::Cost(WeightedLength(ToJoint(s1), ToJoint(s2), config_));
  }
  ob::Cost motionCostHeuristic(const ob::State* s1, const ob::State* s2) const override {
    return motionCost(s1, s2);
  }

 private:
  PlannerConfig config_;
};

class CallbackValidityChecker : public ob::StateValidityChecker {
 public:
  CallbackValidityChecker(const ob::SpaceInformationPtr& si, const SamplingProblem& problem)
      : ob::StateValidityChecker(si), problem_(problem) {}
  bool isValid(const ob::State* state) const override {
    return si_->satisfiesBounds(state) && problem_.state_valid(ToJoint(state));
  }

 private:
  const SamplingProblem& problem_;
};

// Checks a motion as a chain of pieces so that the last valid state can be reported.
class CallbackMotionValidator : public ob::MotionValidator {
 public:
  CallbackMotionValidator(const ob::SpaceInformationPtr& si, const SamplingProblem& problem)
      : ob::MotionValidator(si), problem_(problem) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool valid = si_->isValid(s2) && problem_.motion_valid(ToJoint(s1), ToJoint(s2));
    if (valid) {
      ++valid_;
    } else {
      ++invalid_;
    }
    return valid;
  }

  bool checkMotion(const ob::State* s1,
                   const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const JointState a = ToJoint(s1);
    const JointState b = ToJoint(s2);
    const double length = (b.ugv - a.ugv).norm() + (b.uav - a.uav).norm();
    const int pieces = std::max(1, static_cast<int>(std::ceil(length / kPieceLength)));
    JointState from = a;
    for (int i = 1; i <= pieces; ++i) {
      const double t = static_cast<double>(i) / pieces;
      const JointState to{a.ugv + t * (b.ugv - a.ugv), a.uav + t * (b.uav - a.uav)};
      if (!problem_.state_valid(to) || !problem_.motion_valid(from, to)) {
        const double t_valid = static_cast<double>(i - 1) / pieces;
        if (last_valid.first != nullptr)
          si_->getStateSpace()->interpolate(s1, s2, t_valid, last_valid.first);
        last_valid.second = t_valid;
        ++invalid_;
        return false;
      }
      from = to;
    }
    ++valid_;
    return true;
  }

 private:
  static constexpr double kPieceLength = 0.25;
  const SamplingProblem& problem_;
};

// The UAV must reach the goal; the UGV may be anywhere. Goal samples cycle through valid states.
class UavGoalRegion : public ob::GoalSampleableRegion {
 public:
  UavGoalRegion(const ob::SpaceInformationPtr& si, const SamplingProblem& problem)
      : ob::GoalSampleableRegion(si), problem_(problem) {
    setThreshold(problem.goal_tolerance);
  }
  double distanceGoal(const ob::State* state) const override {
    return (ToJoint(state).uav - problem_.goal_uav).norm();
  }
  void sampleGoal(ob::State* state) const override {
    const std::size_t index = next_++ % problem_.goal_states.size();
    FromJoint(problem_.goal_states[index], state);
  }
  unsigned int maxSampleCount() const override {
    return static_cast<unsigned int>(problem_.goal_states.size());
  }

 private:
  const SamplingProblem& problem_;
  mutable std::size_t next_ = 0;
};

ob::PlannerPtr MakePlanner(const ob::SpaceInformationPtr& si, const SamplingProblem& problem) {
  switch (problem.config.planner) {
    case PlannerKind::kRrtStar: {
      auto planner = std::make_shared<og::RRTstar>(si);
      planner->setRange(problem.range);
      return planner;
    }
    case PlannerKind::kInformedRrtStar: {
      auto planner = std::make_shared<og::InformedRRTstar>(si);
      planner->setRange(problem.range);
      return planner;
    }
    case PlannerKind::kRrtConnect: {
      auto planner = std::make_shared<og::RRTConnect>(si);
      planner->setRange(problem.range);
      return planner;
    }
    case PlannerKind::kPrmStar:
      return std::make_shared<og::PRMstar>(si);
    case PlannerKind::kBitStar:
      return std::make_shared<og::BITstar>(si);
  }
  return nullptr;
}

// The best cost a planner reports through its "best cost" progress property (NaN when none).
std::function<double()> BestCostProbe(const ob::PlannerPtr& planner) {
  const auto& properties = planner->getPlannerProgressProperties();
  for (const auto& [name, probe] : properties) {
    if (name.rfind("best cost", 0) == 0) {
      return [probe = probe] {
        const std::string text = probe();
        try {
          return std::stod(text);
        } catch (const std::exception&) {
          return std::numeric_limits<double>::quiet_NaN();
        }
      };
    }
  }
  return [] { return std::numeric_limits<double>::quiet_NaN(); };
}

// Set once per process: OMPL draws every generator's seed from this one.
void SeedOmplOnce(std::uint32_t seed) {
  static std::once_flag once;
  std::call_once(once, [seed] {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(std::max<std::uint32_t>(seed, 1));
  });
}

}  // namespace

SamplingResult RunSamplingSearch(const SamplingProblem& problem) {
  SeedOmplOnce(problem.seed);
  SamplingResult result;

  auto ugv_space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds ugv_bounds(2);
  for (int i = 0; i < 2; ++i) {
    ugv_bounds.setLow(i, problem.ugv_min[i]);
    ugv_bounds.setHigh(i, problem.ugv_max[i]);
  }
  ugv_space->setBounds(ugv_bounds);
  auto uav_space = std::make_shared<ob::RealVectorStateSpace>(3);
  ob::RealVectorBounds uav_bounds(3);
  for (int i = 0; i < 3; ++i) {
    uav_bounds.setLow(i, problem.uav_min[i]);
    uav_bounds.setHigh(i, problem.uav_max[i]);
  }
  uav_space->setBounds(uav_bounds);
  auto space = std::make_shared<ob::CompoundStateSpace>();
  space->addSubspace(ugv_space, 1.0);
  space->addSubspace(uav_space, 1.0);

  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker(std::make_shared<CallbackValidityChecker>(si, problem));
  si->setMotionValidator(std::make_shared<CallbackMotionValidator>(si, problem));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  {
    ob::ScopedState<> start(space);
    FromJoint(problem.start, start.get());
    pdef->addStartState(start);
  }
  pdef->setGoal(std::make_shared<UavGoalRegion>(si, problem));
  pdef->setOptimizationObjective(std::make_shared<WeightedPathLength>(si, problem.config));

  ob::PlannerPtr planner = MakePlanner(si, problem);
  planner->setProblemDefinition(pdef);
  planner->setup();

  // Stopping rule: time limit always; then iterations or cost convergence.
  const auto t0 = Clock::now();
  const auto seconds_since_start = [t0] {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  };
  std::atomic<long> iterations{0};
  std::atomic<double> first_solution_s{-1.0};
  std::mutex history_mutex;
  std::deque<std::pair<double, double>> history;  // (time, best cost), sampled every 10 ms.
  double last_probe_s = -1.0;
  const std::function<double()> best_cost = BestCostProbe(planner);
  const PlannerConfig& config = problem.config;

  const ob::PlannerTerminationCondition ptc([&] {
    const long n = ++iterations;
    const double now = seconds_since_start();
    if (now >= config.time_limit_s) return true;
    if (config.stop_rule == StopRule::kIterations) return n >= config.iterations;
    std::lock_guard<std::mutex> lock(history_mutex);
    if (now - last_probe_s < 0.01) return false;
    last_probe_s = now;
    const double cost = best_cost();
    if (!std::isfinite(cost)) return false;
    if (first_solution_s.load() < 0.0) first_solution_s = now;
    if (config.stop_rule != StopRule::kConverged) return false;
    history.emplace_back(now, cost);
    while (history.size() > 1 && history[1].first <= now - config.convergence_window_s) {
      history.pop_front();
    }
    if (now - first_solution_s.load() < config.convergence_window_s) return false;
    const double old_cost = history.front().second;
    return old_cost - cost < config.convergence_ratio * old_cost;
  });

  const ob::PlannerStatus status = planner->solve(ptc);
  result.iterations = iterations.load();
  result.planning_time_s = seconds_since_start();
  const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION;
  if (!exact || !pdef->hasSolution()) return result;
  if (first_solution_s.load() < 0.0) first_solution_s = result.planning_time_s;

  auto path = std::static_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  og::PathSimplifier simplifier(si, pdef->getGoal(), pdef->getOptimizationObjective());
  simplifier.reduceVertices(*path);
  simplifier.shortcutPath(*path);
  for (std::size_t i = 0; i < path->getStateCount(); ++i) {
    result.path.push_back(ToJoint(path->getState(i)));
  }
  // Simplification keeps the endpoints; make sure the last state still reaches the goal.
  if ((result.path.back().uav - problem.goal_uav).norm() > problem.goal_tolerance) {
    result.path.clear();
    return result;
  }
  for (std::size_t i = 1; i < result.path.size(); ++i) {
    result.cost += WeightedLength(result.path[i - 1], result.path[i], config);
  }
  result.solved = true;
  result.time_to_first_solution_s = first_solution_s.load();
  result.planning_time_s = seconds_since_start();
  return result;
}

}  // namespace marsupial::planner
