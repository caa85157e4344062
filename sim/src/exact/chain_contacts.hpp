// Contacts of an ExactChain's elements with the ground plane and the map's occupied voxel cubes.
#pragma once

#include <vector>

#include "marsupial/sim/exact_chain.hpp"

#include "../contact_geometry.hpp"

namespace marsupial::sim {

/// The voxel cubes near one element: its map region, and the cubes within a reach of the
/// element where it was when they were listed, kept while it stays within that reach.
struct ElementContactCache {
  ContactCache region;
  std::vector<ContactBox> near;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();  ///< The element's ends then [m].
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double reach = -1.0;  ///< Margin the cubes were listed for [m]; negative: none yet.
};

/// Lists, for every element of `chain` from end B, the ground plane at the element's joint
/// towards end B and the closest points of its axis and each voxel cube near it
/// (`ContactGeometry::BoxesNear`; `caches` holds one per element counted from end B and is
/// resized to the chain) whose capsule gap of radius `radius` [m] is below `margin` [m].
void FindChainContacts(const ExactChain& chain,
                       const ContactGeometry& geometry,
                       double radius,
                       double margin,
                       std::vector<ElementContactCache>* caches,
                       std::vector<ChainContact>* contacts);

/// Closest points of the segment [a, b] and the axis-aligned cube `box`, exact (the squared
/// distance is minimised on each piece where it is quadratic).
void SegmentBoxClosest(const Eigen::Vector3d& a,
                       const Eigen::Vector3d& b,
                       const ContactBox& box,
                       Eigen::Vector3d* on_segment,
                       Eigen::Vector3d* on_box);

}  // namespace marsupial::sim
