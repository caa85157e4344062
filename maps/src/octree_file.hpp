// Checked reading of OctoMap .bt and .ot files: header and bit stream validated before OctoMap.
#pragma once

#include <filesystem>
#include <memory>
#include <string>

#include <octomap/OcTree.h>

namespace marsupial::maps::detail {

/// Reads and validates an OctoMap file, then has OctoMap parse the checked bytes.
/// Throws InputError (source = path) for a missing file, a non-octree, a bad header, truncated or
/// corrupt data, or a tree without occupied voxels.
std::unique_ptr<octomap::OcTree> ReadOctreeFile(const std::filesystem::path& path);

/// The same over bytes in memory; `source` names them in errors.
std::unique_ptr<octomap::OcTree> ReadOctreeBytes(const std::string& bytes,
                                                 const std::string& source);

}  // namespace marsupial::maps::detail
