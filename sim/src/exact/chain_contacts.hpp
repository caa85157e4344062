// Contacts of an ExactChain's elements with the ground plane and the map's occupied voxel cubes.
#pragma once

#include <vector>

#include "marsupial/sim/exact_chain.hpp"

#include "../contact_geometry.hpp"

namespace marsupial::sim {

/// Lists, for every element of `chain` from end B, the ground plane at the element's joint
/// towards end B and the closest points of its axis and each voxel cube near it
/// (`ContactGeometry::BoxesNear`; `caches` holds one region per element counted from end B and
/// is resized to the chain) whose capsule gap of radius `radius` [m] is below `margin` [m].
/// `boxes` is scratch space.
void FindChainContacts(const ExactChain& chain,
                       const ContactGeometry& geometry,
                       double radius,
                       double margin,
                       std::vector<ContactCache>* caches,
                       std::vector<ContactBox>* boxes,
                       std::vector<ChainContact>* contacts);

/// Closest points of the segment [a, b] and the axis-aligned cube `box`, exact (the squared
/// distance is minimised on each piece where it is quadratic).
void SegmentBoxClosest(const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b,
                       const ContactBox& box,
                       Eigen::Vector3d* on_segment,
                       Eigen::Vector3d* on_box);

}  // namespace marsupial::sim
