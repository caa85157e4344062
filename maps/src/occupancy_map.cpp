// OccupancyMap: checked loading, queries and voxel traversal over an OctoMap occupancy octree.
#include "marsupial/maps/occupancy_map.hpp"

#include <sstream>
#include <stdexcept>

#include "marsupial/mission/atomic_file.hpp"
#include "marsupial/mission/input_error.hpp"

#include "occupancy_map_impl.hpp"
#include "octree_file.hpp"

namespace marsupial::maps {
namespace {

bool ValidResolution(double resolution) {
  return std::isfinite(resolution) && resolution > 0.0 && resolution <= 1000.0;
}

std::unique_ptr<OccupancyMap::Impl> MakeImpl(std::shared_ptr<octomap::OcTree> tree,
                                             const MapOptions& options) {
  auto impl = std::make_unique<OccupancyMap::Impl>();
  impl->tree = std::move(tree);
  impl->options = options;
  return impl;
}

octomap::OcTreeKey KeyOf(const octomap::OcTree& tree, const Eigen::Vector3d& p, bool* ok) {
  octomap::OcTreeKey key;
  *ok = tree.coordToKeyChecked(p.x(), p.y(), p.z(), key);
  return key;
}

// Every finest voxel of the leaves meeting `box` that satisfy `want`.
template <typename Want>
void ForEachVoxel(const octomap::OcTree& tree,
                  const Box& box,
                  Want&& want,
                  const std::function<void(const Eigen::Vector3d&, double)>& visit) {
  const double res = tree.getResolution();
  const detail::KeyBox keys = detail::KeysMeeting(box, res);
  detail::ForEachLeafMeeting(
      tree, keys, [&](const octomap::OcTreeNode* node, const std::array<int, 3>& lower, int size) {
        if (!want(node)) return;
        detail::ForEachKeyOfLeaf(lower, size, keys, [&](int x, int y, int z) {
          visit(Eigen::Vector3d(detail::KeyToCoord(x, res),
                                detail::KeyToCoord(y, res),
                                detail::KeyToCoord(z, res)),
                res);
        });
      });
}

}  // namespace

void MapOptions::Validate() const {
  if (unknown != UnknownSpace::kFree && unknown != UnknownSpace::kOccupied) {
    throw InputError(
        "map.unknown", std::to_string(static_cast<int>(unknown)), "must be free or occupied");
  }
}

OccupancyMap::OccupancyMap(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;
OccupancyMap::~OccupancyMap() = default;

OccupancyMap OccupancyMap::Load(const std::filesystem::path& path, const MapOptions& options) {
  options.Validate();
  std::shared_ptr<octomap::OcTree> tree = detail::ReadOctreeFile(path);
  return OccupancyMap(MakeImpl(std::move(tree), options));
}

OccupancyMap OccupancyMap::FromBytes(const std::string& bytes,
                                     const std::string& source,
                                     const MapOptions& options) {
  options.Validate();
  std::shared_ptr<octomap::OcTree> tree = detail::ReadOctreeBytes(bytes, source);
  return OccupancyMap(MakeImpl(std::move(tree), options));
}

OccupancyMap OccupancyMap::Empty(double resolution, const MapOptions& options) {
  options.Validate();
  if (!ValidResolution(resolution)) {
    throw InputError("resolution", std::to_string(resolution), "must be in (0, 1000] m");
  }
  return OccupancyMap(MakeImpl(std::make_shared<octomap::OcTree>(resolution), options));
}

OccupancyMap OccupancyMap::FromVoxels(double resolution,
                                      const std::vector<Eigen::Vector3d>& occupied_centres,
                                      const std::vector<Eigen::Vector3d>& free_centres,
                                      const MapOptions& options) {
  OccupancyMap map = Empty(resolution, options);
  for (const Eigen::Vector3d& p : free_centres) map.SetFree(p);
  for (const Eigen::Vector3d& p : occupied_centres) map.SetOccupied(p);
  map.Prune();
  return map;
}

OccupancyMap OccupancyMap::Clone() const {
  return OccupancyMap(MakeImpl(std::make_shared<octomap::OcTree>(*impl_->tree), impl_->options));
}

double OccupancyMap::resolution() const { return impl_->tree->getResolution(); }

const MapOptions& OccupancyMap::options() const { return impl_->options; }

MapInfo OccupancyMap::Info() const {
  const octomap::OcTree& tree = *impl_->tree;
  MapInfo info;
  info.resolution = tree.getResolution();
  const double res = info.resolution;
  const detail::KeyBox all = detail::AllKeys();
  detail::ForEachLeafMeeting(
      tree, all, [&](const octomap::OcTreeNode* node, const std::array<int, 3>& lower, int size) {
        const Eigen::Vector3d lo((lower[0] - detail::kKeyOffset) * res,
                                 (lower[1] - detail::kKeyOffset) * res,
                                 (lower[2] - detail::kKeyOffset) * res);
        const Eigen::Vector3d hi = lo + Eigen::Vector3d::Constant(size * res);
        const double volume = std::pow(size * res, 3);
        if (tree.isNodeOccupied(node)) {
          ++info.occupied_leaves;
          info.occupied_volume += volume;
          info.occupied_bounds = info.occupied_bounds.Including(lo).Including(hi);
        } else {
          ++info.free_leaves;
          info.free_volume += volume;
        }
        info.known_bounds = info.known_bounds.Including(lo).Including(hi);
      });
  return info;
}

OccupancyMap::Cell OccupancyMap::Query(const Eigen::Vector3d& p) const {
  bool ok = false;
  const octomap::OcTreeKey key = KeyOf(*impl_->tree, p, &ok);
  if (!ok) return Cell::kUnknown;
  const octomap::OcTreeNode* node = impl_->tree->search(key);
  if (node == nullptr) return Cell::kUnknown;
  return impl_->tree->isNodeOccupied(node) ? Cell::kOccupied : Cell::kFree;
}

bool OccupancyMap::IsOccupied(const Eigen::Vector3d& p) const {
  const Cell cell = Query(p);
  return cell == Cell::kOccupied ||
         (cell == Cell::kUnknown && impl_->options.unknown == UnknownSpace::kOccupied);
}

Eigen::Vector3d OccupancyMap::VoxelCentre(const Eigen::Vector3d& p) const {
  const double res = resolution();
  return {detail::KeyToCoord(detail::CoordToKey(p.x(), res), res),
          detail::KeyToCoord(detail::CoordToKey(p.y(), res), res),
          detail::KeyToCoord(detail::CoordToKey(p.z(), res), res)};
}

void OccupancyMap::ForEachOccupiedVoxel(
    const Box& box, const std::function<void(const Eigen::Vector3d&, double)>& visit) const {
  const octomap::OcTree& tree = *impl_->tree;
  ForEachVoxel(
      tree, box, [&](const octomap::OcTreeNode* n) { return tree.isNodeOccupied(n); }, visit);
}

void OccupancyMap::ForEachFreeVoxel(
    const Box& box, const std::function<void(const Eigen::Vector3d&, double)>& visit) const {
  const octomap::OcTree& tree = *impl_->tree;
  ForEachVoxel(
      tree, box, [&](const octomap::OcTreeNode* n) { return !tree.isNodeOccupied(n); }, visit);
}

void OccupancyMap::ForEachOccupiedLeaf(
    const std::function<void(const Eigen::Vector3d&, double)>& visit) const {
  const octomap::OcTree& tree = *impl_->tree;
  const double res = tree.getResolution();
  const detail::KeyBox all = detail::AllKeys();
  detail::ForEachLeafMeeting(
      tree, all, [&](const octomap::OcTreeNode* node, const std::array<int, 3>& lower, int size) {
        if (!tree.isNodeOccupied(node)) return;
        const double half = 0.5 * size * res;
        visit(Eigen::Vector3d((lower[0] - detail::kKeyOffset) * res + half,
                              (lower[1] - detail::kKeyOffset) * res + half,
                              (lower[2] - detail::kKeyOffset) * res + half),
              size * res);
      });
}

void OccupancyMap::SetOccupied(const Eigen::Vector3d& p) {
  bool ok = false;
  const octomap::OcTreeKey key = KeyOf(*impl_->tree, p, &ok);
  if (!ok) throw InputError("voxel", "outside the octree", "must lie within the tree's range");
  impl_->tree->setNodeValue(key, impl_->tree->getClampingThresMaxLog());
}

void OccupancyMap::SetFree(const Eigen::Vector3d& p) {
  bool ok = false;
  const octomap::OcTreeKey key = KeyOf(*impl_->tree, p, &ok);
  if (!ok) throw InputError("voxel", "outside the octree", "must lie within the tree's range");
  impl_->tree->setNodeValue(key, impl_->tree->getClampingThresMinLog());
}

void OccupancyMap::Prune() { impl_->tree->prune(); }

void OccupancyMap::Save(const std::filesystem::path& path) const {
  // OctoMap's binary header, then its own encoder for the data.
  const octomap::OcTree& tree = *impl_->tree;
  std::ostringstream out;
  out << "# Octomap OcTree binary file\n"
      << "id " << tree.getTreeType() << "\n"
      << "size " << tree.size() << "\n";
  out << "res " << tree.getResolution() << "\n"
      << "data\n";
  if (tree.size() > 0) tree.writeBinaryData(out);
  if (!out) throw std::runtime_error(path.string() + ": the octree could not be encoded");
  WriteFileAtomically(path, out.str());
}

bool OccupiedWithin(const OccupancyMap& inner, const OccupancyMap& outer) {
  if (inner.resolution() != outer.resolution()) return false;
  bool within = true;
  inner.ForEachOccupiedVoxel(
      inner.Info().occupied_bounds, [&](const Eigen::Vector3d& centre, double /*size*/) {
        within = within && outer.Query(centre) == OccupancyMap::Cell::kOccupied;
      });
  return within;
}

}  // namespace marsupial::maps
