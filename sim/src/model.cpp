// The model of a run: configuration blocks and the tether's physical layout.
#include "marsupial/sim/model.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>

namespace marsupial::sim {

int TetherLayout::LastJointWithin(double s) const {
  const auto it = std::upper_bound(joint_arc.begin(), joint_arc.end(), s);
  return std::max(0, static_cast<int>(it - joint_arc.begin()) - 1);
}

TetherLayout MakeTetherLayout(const TetherConfig& tether) {
  TetherLayout layout;
  for (int i = 0; i < tether.initial_free_elements; ++i) {
    layout.element_lengths.push_back(tether.initial_free_element_length);
  }
  for (int i = 0; i < tether.coiled_elements; ++i) {
    layout.element_lengths.push_back(tether.element_length);
  }
  layout.joint_arc.push_back(0.0);
  for (const double l : layout.element_lengths)
    layout.joint_arc.push_back(layout.joint_arc.back() + l);
  return layout;
}

Model MakeModel(const RobotConfig& robot,
                const TetherConfig& tether,
                const SimConfig& sim,
                const maps::World* world) {
  robot.Validate();
  tether.Validate();
  sim.Validate();
  Model model;
  model.robot = robot;
  model.tether = tether;
  model.sim = sim;
  model.layout = MakeTetherLayout(tether);
  model.world = world;
  return model;
}

std::vector<Eigen::Vector3d> VShapeJoints(const TetherLayout& layout,
                                          const Eigen::Vector3d& p_WA,
                                          const Eigen::Vector3d& p_WO,
                                          double length) {
  const int last = layout.LastHangingJoint(length);
  // The V's lowest corner sits on the joint nearest the middle of the length.
  int vertex = 0;
  for (int k = 0; k <= last; ++k) {
    if (std::abs(layout.joint_arc[k] - 0.5 * length) <
        std::abs(layout.joint_arc[vertex] - 0.5 * length)) {
      vertex = k;
    }
  }
  const double r1 = layout.joint_arc[vertex];
  const double r2 = length - r1;
  const Eigen::Vector3d d = p_WO - p_WA;
  const double dist = d.norm();
  Eigen::Vector3d corner = p_WA;
  if (dist > 1e-12) {
    // Intersection of the spheres |x - A| = r1 and |x - O| = r2 lowest in the vertical plane.
    const Eigen::Vector3d e = d / dist;
    const double along = std::clamp((dist * dist + r1 * r1 - r2 * r2) / (2.0 * dist), -r1, r1);
    const double off = std::sqrt(std::max(0.0, r1 * r1 - along * along));
    Eigen::Vector3d down = -Eigen::Vector3d::UnitZ() + e.z() * e;
    if (down.norm() < 1e-9) down = Eigen::Vector3d::UnitX() - e.x() * e;
    corner = p_WA + along * e + off * down.normalized();
  } else {
    corner = p_WA - r1 * Eigen::Vector3d::UnitZ();
  }
  std::vector<Eigen::Vector3d> joints;
  for (int k = 0; k <= last; ++k) {
    const double s = layout.joint_arc[k];
    if (s <= r1) {
      joints.push_back(r1 > 0.0 ? Eigen::Vector3d(p_WA + (s / r1) * (corner - p_WA)) : p_WA);
    } else {
      joints.push_back(corner + ((s - r1) / r2) * (p_WO - corner));
    }
  }
  joints.push_back(p_WO);
  assert(joints.size() >= 2);
  return joints;
}

}  // namespace marsupial::sim
