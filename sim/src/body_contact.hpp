// Body contact: the UAV's sphere held out of the map's obstacle voxels.
#pragma once

#include <Eigen/Core>

#include "contact_geometry.hpp"

namespace marsupial::sim {

/// Moves a sphere of `radius` [m] at `p_W` out of the voxel cubes it overlaps, along the
/// shortest way out of each (deepest first, a few passes for corners), and removes the part of
/// `v_W` pointing into them: a frictionless, inelastic contact, so a body pushed at a wall stops
/// at it and slides along it. Returns true when the sphere touched a voxel.
bool PushSphereOut(const ContactGeometry& geometry,
                   double radius,
                   ContactCache* cache,
                   Eigen::Vector3d* p_W,
                   Eigen::Vector3d* v_W);

/// Signed distance from `p` to the cube `box` [m] (inside: minus the depth below its nearest
/// face) and the unit direction in which p leaves the cube fastest.
double DistanceToBox(const ContactBox& box, const Eigen::Vector3d& p, Eigen::Vector3d* normal);

}  // namespace marsupial::sim
