// Example 1: hang a tether between the winch outlet and the UAV and read its shape and tensions.
#include <cstdio>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/distance.hpp"
#include "marsupial/catenary/solver.hpp"

int main() {
  using marsupial::catenary::Catenary;
  using marsupial::catenary::SolveCatenary;

  // Outlet on the UGV 0.5 m above the ground; UAV 8 m away and 4 m up; 9.5 m of tether.
  const Eigen::Vector3d outlet(0.0, 0.0, 0.5);
  const Eigen::Vector3d uav(6.4, 4.8, 4.5);
  const Catenary c = SolveCatenary({.p_WO = outlet, .p_WA = uav, .length = 9.5});
  std::printf("status %s, a = %.4f m, sag = %.4f m\n", ToString(c.status), c.a, c.sag);
  std::printf("lowest point (%.3f, %.3f, %.3f) m\n",
              c.lowest_point.x(),
              c.lowest_point.y(),
              c.lowest_point.z());
  std::printf("tension at the winch %.3f N, at the UAV %.3f N, horizontal %.3f N\n",
              c.tension_O,
              c.tension_A,
              c.horizontal_tension);
  for (const Eigen::Vector3d& p : marsupial::catenary::SamplePoints(c, 6)) {
    std::printf("  (%7.3f, %7.3f, %7.3f)\n", p.x(), p.y(), p.z());
  }

  // Pay out more tether than the ground allows: part of it lies on the ground at z = 0.
  const Catenary lying =
      SolveCatenary({.p_WO = outlet, .p_WA = uav, .length = 11.0, .ground_z = 0.0});
  std::printf("with 11 m: status %s, %.3f m lying on the ground, tension at the UAV %.3f N\n",
              ToString(lying.status),
              lying.lying_length,
              lying.tension_A);

  // How far a point of an obstacle is from the tether.
  const Eigen::Vector3d obstacle(3.0, 2.0, 1.0);
  const marsupial::catenary::CurvePoint nearest = ClosestPoint(c, obstacle);
  std::printf("obstacle point is %.3f m from the tether, %.3f m along it from the winch\n",
              nearest.distance,
              nearest.arclength);
  return 0;
}
