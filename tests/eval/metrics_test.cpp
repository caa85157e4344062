// Tests of ComputeMetrics on a recording built in code, with every figure known in advance.
#include "marsupial/eval/metrics.hpp"

#include <algorithm>
#include <cmath>

#include <gtest/gtest.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"

namespace marsupial::eval {
namespace {

// UAV climbs from (0,0,1) to waypoint 0 at (0,0,2) in 10 s, then flies to waypoint 1 at (3,0,2)
// with a sideways bump of 0.2 sin(pi s); the UGV waits, then drives from (0,0,0) to (0,4,0).
// The tether is paid out 1 -> 2 m, reeled in to 1.5 m, paid out to 5.2 m.
struct Scene {
  Recording recording;
  EvaluationSetup setup;
};

Scene MakeScene() {
  Scene scene;
  scene.setup.waypoints = {
      {.p_WG = {0, 0, 0}, .yaw_WG = 0.0, .p_WA = {0, 0, 2}, .tether_length = 2.0},
      {.p_WG = {0, 4, 0}, .yaw_WG = 0.0, .p_WA = {3, 0, 2}, .tether_length = 5.2},
  };
  scene.setup.ground_z = 0.0;
  Recording& r = scene.recording;
  for (int i = 0; i <= 200; ++i) {
    const double t = 0.1 * i;
    UavSample uav;
    UgvSample ugv;
    uav.t = ugv.t = t;
    if (t <= 10.0) {
      uav.p_WA = {0.0, 0.0, 1.0 + t / 10.0};
      ugv.p_WG = {0.0, 0.0, 0.0};
      ugv.tether_length = 1.0 + t / 10.0;
    } else {
      const double s = (t - 10.0) / 10.0;
      uav.p_WA = {3.0 * s, 0.2 * std::sin(M_PI * s), 2.0};
      ugv.p_WG = {0.0, 4.0 * s, 0.0};
      ugv.tether_length = s < 0.5 ? 2.0 - s : 1.5 + 7.4 * (s - 0.5);
    }
    ugv.length_target = ugv.tether_length + 0.1;
    r.uav.push_back(uav);
    r.ugv.push_back(ugv);
    if (i % 10 == 0) {
      // The tether hangs on its catenary from the UAV to the outlet 1.25 m above the UGV.
      const Eigen::Vector3d p_WO = ugv.p_WG + Eigen::Vector3d(0, 0, 1.25);
      const double length = std::max(ugv.tether_length, 1.02 * (uav.p_WA - p_WO).norm());
      std::vector<Eigen::Vector3d> joints = catenary::SamplePoints(
          catenary::SolveCatenary({.p_WO = p_WO, .p_WA = uav.p_WA, .length = length}), 41);
      std::reverse(joints.begin(), joints.end());
      TetherFrame frame;
      frame.t = t;
      frame.p_WJ = joints;
      frame.tension.assign(joints.size(), 1.0 + t);
      frame.on_drum.assign(joints.size(), false);
      frame.p_WJ.push_back(p_WO + Eigen::Vector3d(0.1, 0, 0));  // one joint on the drum
      frame.tension.push_back(100.0);
      frame.on_drum.push_back(true);
      r.tether.push_back(frame);
    }
  }
  r.events = {{.t = 0.0, .kind = sim::SimEvent::kStart, .waypoint = 0, .detail = ""},
              {.t = 10.0, .kind = sim::SimEvent::kWaypointReached, .waypoint = 0, .detail = ""},
              {.t = 20.0, .kind = sim::SimEvent::kWaypointReached, .waypoint = 1, .detail = ""}};
  return scene;
}

TEST(ComputeMetrics, PaperFiguresFollowTheirDefinitions) {
  const Scene scene = MakeScene();
  const Metrics m = ComputeMetrics(scene.recording, scene.setup, nullptr, NAN);
  EXPECT_DOUBLE_EQ(m.paper.sim_time, 20.0);
  EXPECT_EQ(m.paper.targets_reached, 2);
  EXPECT_EQ(m.paper.targets_total, 2);
  EXPECT_NEAR(m.paper.dist_ugv, 4.0, 1e-9);
  // 1 m climb, then a 3 m leg with a bump: (0.2 pi)^2 / 12 = 0.033 m longer to first order.
  EXPECT_NEAR(m.paper.dist_uav, 4.0 + 0.033, 0.002);
  EXPECT_NEAR(m.paper.tether_released, 1.0 + 3.7, 1e-9);
  EXPECT_NEAR(m.paper.tether_collected, 0.5, 1e-9);
  EXPECT_DOUBLE_EQ(ComputeMetrics(scene.recording, scene.setup, nullptr, 25.0).paper.sim_time,
                   25.0);
}

TEST(ComputeMetrics, ComparesTheRunWithItsPlan) {
  const Scene scene = MakeScene();
  const Metrics m = ComputeMetrics(scene.recording, scene.setup, nullptr, NAN);
  const PlanComparison& p = m.plan;
  ASSERT_EQ(p.waypoints.size(), 2u);
  EXPECT_TRUE(p.waypoints[0].reached);
  EXPECT_DOUBLE_EQ(p.waypoints[1].t_end, 20.0);
  EXPECT_NEAR(p.waypoints[0].uav_error, 0.0, 1e-9);
  EXPECT_NEAR(p.waypoints[1].uav_error, 0.0, 1e-9);
  EXPECT_NEAR(p.waypoints[0].uav_leg_max, 0.0, 1e-9);  // the climb is on its leg
  EXPECT_NEAR(p.waypoints[1].uav_leg_max, 0.2, 1e-3);  // the bump's height
  EXPECT_NEAR(p.uav_cross_track.max, 0.2, 1e-3);
  EXPECT_NEAR(p.ugv_cross_track.max, 0.0, 1e-9);
  EXPECT_NEAR(p.length_error.max, 0.0, 1e-9);  // 2 m and 5.2 m when reached, as planned
  EXPECT_NEAR(p.length_tracking.mean, 0.1, 1e-9);
  // The tether hangs with the planned lengths when the waypoints are reached.
  EXPECT_LT(p.catenary_mean.max, 0.01);
}

TEST(ComputeMetrics, MeasuresTheTetherShapeAndTension) {
  const Scene scene = MakeScene();
  const Metrics m = ComputeMetrics(scene.recording, scene.setup, nullptr, NAN);
  EXPECT_EQ(m.cat_error.frames, scene.recording.tether.size());
  EXPECT_LT(m.cat_error.perpendicular.max, 0.01);
  EXPECT_GT(m.cat_error.nearest_sample.median, m.cat_error.perpendicular.median);
  EXPECT_TRUE(m.tension.measured);
  EXPECT_DOUBLE_EQ(m.tension.uav_min, 1.0);
  EXPECT_DOUBLE_EQ(m.tension.uav_max, 21.0);
  EXPECT_DOUBLE_EQ(m.tension.max, 21.0);  // the joint on the drum does not count
  EXPECT_FALSE(m.min_dist.measured);
  EXPECT_EQ(m.events.at("waypoint_reached"), 2);
}

TEST(ComputeMetrics, AMissedWaypointIsNotATarget) {
  Scene scene = MakeScene();
  scene.recording.events[2].kind = sim::SimEvent::kWaypointMissed;
  const Metrics m = ComputeMetrics(scene.recording, scene.setup, nullptr, NAN);
  EXPECT_EQ(m.paper.targets_reached, 1);
  EXPECT_FALSE(m.plan.waypoints[1].reached);
  EXPECT_DOUBLE_EQ(m.plan.waypoints[1].t_end, 20.0);
}

}  // namespace
}  // namespace marsupial::eval
