// Tests of the predicted tether tensions and the UAV thrust they ask, against the exact backend.
#include "marsupial/planner/tether_load.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/tether_config.hpp"
#include "marsupial/sim/exact_chain.hpp"

namespace marsupial::planner {
namespace {

// The exact chain settled on a static span (15 s, drag 0.15) carries the catenary's tensions at
// both ends within 1 %.
TEST(PredictTetherLoad, MatchesTheExactBackendsSettledTetherOnStaticSpans) {
  struct Span {
    double span, elevation_deg, slack;
  };
  for (const Span& sp : {Span{5.0, 0.0, 1.02}, Span{8.0, 20.0, 1.05}, Span{4.0, 45.0, 1.1}}) {
    const TetherConfig tether;
    const Eigen::Vector3d p_WO(0, 0, 1.25);
    const double e = sp.elevation_deg * M_PI / 180.0;
    const Eigen::Vector3d p_WA = p_WO + sp.span * Eigen::Vector3d(std::cos(e), 0.0, std::sin(e));
    const double length = sp.slack * sp.span;
    const catenary::Catenary c =
        catenary::SolveCatenary({.p_WO = p_WO,
                                 .p_WA = p_WA,
                                 .length = length,
                                 .weight_per_length = tether.WeightPerLength()});
    sim::ExactChainParams params = sim::ExactChainParamsFrom(tether);
    params.drag = 0.15;
    const int n = static_cast<int>(std::lround(length / params.element_length));
    std::vector<Eigen::Vector3d> start = catenary::SamplePoints(c, n + 1);
    std::reverse(start.begin(), start.end());  // joint 0 at the UAV
    sim::ExactChain chain(params, start);
    sim::ChainEnd a, b;
    a.p_W = p_WA;
    b.p_W = p_WO;
    for (int i = 0; i < 1500; ++i)
      ASSERT_EQ(chain.Step(0.01, a, b).status, sim::ChainStepStatus::kOk);
    const TetherLoad load = PredictTetherLoad({.p_WO = p_WO,
                                               .p_WA = p_WA,
                                               .length = chain.length(),
                                               .weight_per_length = tether.WeightPerLength()});
    EXPECT_NEAR(load.tension_uav / chain.Tension(0), 1.0, 0.01) << sp.span;
    EXPECT_NEAR(load.tension_outlet / chain.Tension(chain.size()), 1.0, 0.01) << sp.span;
  }
}

// A tether hanging straight down from the UAV pulls it down with its whole weight.
TEST(ThrustNeeded, OfAVerticalTetherIsTheWeightsPlusTheAcceleration) {
  const UavLoadLimits uav;
  const TetherState s{
      .p_WO = {0, 0, 1}, .p_WA = {0, 0, 4}, .length = 3.0, .weight_per_length = 0.654};
  const TetherLoad load = PredictTetherLoad(s);
  EXPECT_NEAR(load.tension_uav, 0.654 * 3.0, 1e-3);
  EXPECT_NEAR(load.f_uav.z(), -0.654 * 3.0, 1e-3);
  EXPECT_NEAR(
      ThrustNeeded(load, uav), uav.mass * kGravity + 0.654 * 3.0 + uav.mass * uav.max_accel, 2e-3);
  EXPECT_NEAR(ThrustLimit(uav, 3.0), 2.0 * (1.5 + 3.0 * 0.01 / 0.15) * kGravity, 1e-9);
}

// Over seeded displaced states of the tolerances, none pulls the UAV harder than the worst state.
TEST(WorstTensionState, BoundsTheTensionOverTheTolerances) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::normal_distribution<double> normal;
  const TrackingTolerances t;
  for (int c = 0; c < 30; ++c) {
    const double span = 2.0 + 10.0 * unit(rng);
    const double elevation = unit(rng) * 1.2;
    TetherState s{.p_WO = {0, 0, 1.25}};
    s.p_WA = s.p_WO + span * Eigen::Vector3d(std::cos(elevation), 0, std::sin(elevation));
    s.length = span + t.uav + t.length + 0.05 + 0.2 * span * unit(rng);
    const double worst = PredictTetherLoad(WorstTensionState(s, t)).tension_uav;
    for (int k = 0; k < 200; ++k) {
      Eigen::Vector3d u(normal(rng), normal(rng), normal(rng));
      TetherState d = s;
      d.p_WA += t.uav * std::cbrt(unit(rng)) * u.normalized();
      d.length += t.length * (2.0 * unit(rng) - 1.0);
      EXPECT_LE(PredictTetherLoad(d).tension_uav, worst * 1.02) << span;
    }
  }
}

}  // namespace
}  // namespace marsupial::planner
