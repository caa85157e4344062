// The OMPL setup: compound state space, validity callbacks, goal region, cost, stopping rule.
#include "sampling_search.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <mutex>
#include <optional>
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

// Accepted states nearest the goal whose UGV positions the goal samples reuse.
constexpr std::size_t kApproachStates = 8;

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

// The accepted states whose UAV is nearest the goal: the motion validator offers the far end of
// every valid motion (a state the planner is about to add), the goal region proposes goal states
// with their UGV positions. Safe across threads (PRM* grows its roadmap in a second one).
class GoalApproach {
 public:
  GoalApproach(const Eigen::Vector3d& goal_uav, std::size_t capacity)
      : goal_uav_(goal_uav), capacity_(capacity) {}

  void Offer(const JointState& state) {
    const double distance = (state.uav - goal_uav_).norm();
    const std::lock_guard<std::mutex> lock(mutex_);
    if (nearest_.size() >= capacity_ && distance >= nearest_.back().first) return;
    // One entry per UGV position: the nearer state replaces the other.
    for (auto it = nearest_.begin(); it != nearest_.end(); ++it) {
      if ((it->second.ugv - state.ugv).norm() < kSameUgv) {
        if (it->first <= distance) return;
        nearest_.erase(it);
        break;
      }
    }
    const auto at = std::lower_bound(
        nearest_.begin(), nearest_.end(), distance, [](const auto& entry, double d) {
          return entry.first < d;
        });
    nearest_.insert(at, {distance, state});
    if (nearest_.size() > capacity_) nearest_.pop_back();
  }

  /// The UGV positions of the recorded states, nearest first, one per call in turn.
  std::optional<Eigen::Vector2d> NextUgv() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (nearest_.empty()) return std::nullopt;
    return nearest_[next_++ % nearest_.size()].second.ugv;
  }

  std::size_t size() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return nearest_.size();
  }

 private:
  // Recorded states whose UGV positions are closer than this count as one [m].
  static constexpr double kSameUgv = 0.05;
  Eigen::Vector3d goal_uav_;
  std::size_t capacity_;
  mutable std::mutex mutex_;
  std::vector<std::pair<double, JointState>> nearest_;
  std::size_t next_ = 0;
};

// Checks a motion as a chain of pieces so that the last valid state can be reported.
class CallbackMotionValidator : public ob::MotionValidator {
 public:
  CallbackMotionValidator(const ob::SpaceInformationPtr& si,
                          const SamplingProblem& problem,
                          GoalApproach& approach)
      : ob::MotionValidator(si), problem_(problem), approach_(approach) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const JointState to = ToJoint(s2);
    const bool valid = si_->isValid(s2) && problem_.motion_valid(ToJoint(s1), to);
    if (valid) {
      ++valid_;
      approach_.Offer(to);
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
    approach_.Offer(b);
    return true;
  }

 private:
  static constexpr double kPieceLength = 0.25;
  const SamplingProblem& problem_;
  GoalApproach& approach_;
};

// Uniform UGV samples from the problem's own distribution (the drivable ground), the rest of the
// sampler's moves (near, Gaussian) as OMPL's.
class UgvSampler : public ob::RealVectorStateSampler {
 public:
  UgvSampler(const ob::StateSpace* space, const SamplingProblem& problem)
      : ob::RealVectorStateSampler(space),
        problem_(problem),
        engine_(static_cast<std::uint64_t>(rng_.uniformInt(0, std::numeric_limits<int>::max()))) {}

  void sampleUniform(ob::State* state) override {
    const ob::RealVectorBounds& bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
    auto* values = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int draw = 0; draw < kDraws; ++draw) {
      const Eigen::Vector2d xy = problem_.sample_ugv(engine_);
      if (xy.x() >= bounds.low[0] && xy.x() <= bounds.high[0] && xy.y() >= bounds.low[1] &&
          xy.y() <= bounds.high[1]) {
        values[0] = xy.x();
        values[1] = xy.y();
        return;
      }
    }
    ob::RealVectorStateSampler::sampleUniform(state);
  }

 private:
  static constexpr int kDraws = 20;
  const SamplingProblem& problem_;
  std::mt19937_64 engine_;
};

// The UAV must reach the goal; the UGV may be anywhere. Goal samples alternate between the
// given goal states and the UAV in the goal region with the UGV where an accepted state nearest
// the goal has it (the tree's own approach, which the fixed UGV positions may not continue).
class UavGoalRegion : public ob::GoalSampleableRegion {
 public:
  UavGoalRegion(const ob::SpaceInformationPtr& si,
                const SamplingProblem& problem,
                GoalApproach& approach)
      : ob::GoalSampleableRegion(si), problem_(problem), approach_(approach) {
    setThreshold(problem.goal_tolerance);
  }
  double distanceGoal(const ob::State* state) const override {
    return (ToJoint(state).uav - problem_.goal_uav).norm();
  }
  void sampleGoal(ob::State* state) const override {
    if (next_++ % 2 == 1) {
      if (const std::optional<JointState> adapted = AdaptedGoal()) {
        FromJoint(*adapted, state);
        return;
      }
    }
    const std::size_t index = next_fixed_++ % problem_.goal_states.size();
    FromJoint(problem_.goal_states[index], state);
  }
  unsigned int maxSampleCount() const override {
    return static_cast<unsigned int>(problem_.goal_states.size() + approach_.size());
  }

 private:
  // Tries the UAV at the goal, then at random points in the goal region, with the next recorded
  // UGV position.
  std::optional<JointState> AdaptedGoal() const {
    const std::optional<Eigen::Vector2d> ugv = approach_.NextUgv();
    if (!ugv) return std::nullopt;
    JointState candidate{*ugv, problem_.goal_uav};
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
      if (attempt > 0) {
        Eigen::Vector3d offset;
        do {
          offset = Eigen::Vector3d(rng_.uniformReal(-1.0, 1.0),
                                   rng_.uniformReal(-1.0, 1.0),
                                   rng_.uniformReal(-1.0, 1.0));
        } while (offset.squaredNorm() > 1.0);
        candidate.uav = problem_.goal_uav + kInside * problem_.goal_tolerance * offset;
      }
      if (problem_.state_valid(candidate)) return candidate;
    }
    return std::nullopt;
  }

  static constexpr int kAttempts = 4;
  // Random goal points stay this far inside the tolerance (of its radius).
  static constexpr double kInside = 0.9;
  const SamplingProblem& problem_;
  GoalApproach& approach_;
  mutable ompl::RNG rng_;
  mutable std::size_t next_ = 0;
  mutable std::size_t next_fixed_ = 0;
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
    case PlannerKind::kBitStar: {
      // OMPL 1.5's pruning can remove a goal of the best solution when there are several goal
      // states, and publishing that solution then dereferences it (ompl/ompl#949, fixed after
      // 1.5 by #1070): 52 of 174 campaign queries crashed so.
      auto planner = std::make_shared<og::BITstar>(si);
      planner->setPruning(false);
      return planner;
    }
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

// OMPL draws the seed of every generator it builds (planner, samplers, simplifier) from one
// process-wide seed generator. A search holds this lock from reseeding it until its last
// generator is built and used, so its result depends only on its own seed, whatever ran before
// it and on any thread; OMPL's console (which would report the reseed) is silent meanwhile.
class OmplSeedScope {
 public:
  explicit OmplSeedScope(std::uint32_t seed) : lock_(Mutex()), level_(ompl::msg::getLogLevel()) {
    ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    ompl::RNG::setSeed(std::max<std::uint32_t>(seed, 1));
  }
  OmplSeedScope(const OmplSeedScope&) = delete;
  OmplSeedScope& operator=(const OmplSeedScope&) = delete;
  ~OmplSeedScope() { ompl::msg::setLogLevel(level_); }

 private:
  static std::mutex& Mutex() {
    static std::mutex mutex;
    return mutex;
  }
  std::lock_guard<std::mutex> lock_;
  ompl::msg::LogLevel level_;
};

}  // namespace

SamplingResult RunSamplingSearch(const SamplingProblem& problem) {
  const OmplSeedScope seed_scope(problem.seed);
  SamplingResult result;

  auto ugv_space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds ugv_bounds(2);
  for (int i = 0; i < 2; ++i) {
    ugv_bounds.setLow(i, problem.ugv_min[i]);
    ugv_bounds.setHigh(i, problem.ugv_max[i]);
  }
  ugv_space->setBounds(ugv_bounds);
  if (problem.sample_ugv) {
    ugv_space->setStateSamplerAllocator([&problem](const ob::StateSpace* space) {
      return std::make_shared<UgvSampler>(space, problem);
    });
  }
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
  GoalApproach approach(problem.goal_uav, kApproachStates);
  si->setStateValidityChecker(std::make_shared<CallbackValidityChecker>(si, problem));
  si->setMotionValidator(std::make_shared<CallbackMotionValidator>(si, problem, approach));
  si->setup();

  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  {
    ob::ScopedState<> start(space);
    FromJoint(problem.start, start.get());
    pdef->addStartState(start);
  }
  pdef->setGoal(std::make_shared<UavGoalRegion>(si, problem, approach));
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

  bool stopped = false;
  const ob::PlannerTerminationCondition ptc([&] {
    if (ShouldStop(problem.should_stop)) {
      stopped = true;
      return true;
    }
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
  result.stopped = stopped;
  if (stopped) return result;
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
