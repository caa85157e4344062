// Tests of the checked OctoMap reader: every bad file is an InputError, never a crash.
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <octomap/OcTree.h>

#include "marsupial/maps/occupancy_map.hpp"
#include "marsupial/mission/input_error.hpp"

#include "test_maps.hpp"

namespace marsupial::maps {
namespace {

std::string SmallTreeBytes() {
  std::vector<Eigen::Vector3d> occupied;
  std::vector<Eigen::Vector3d> free;
  for (int i = 0; i < 20; ++i) {
    occupied.emplace_back(0.1 * i, 0.05 * i, 0.3);
    free.emplace_back(0.1 * i, 0.05 * i, 0.6);
  }
  const auto dir = test::ScratchDir("octree_file_small");
  OccupancyMap::FromVoxels(0.1, occupied, free).Save(dir / "small.bt");
  std::ifstream in(dir / "small.bt", std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string Header(const std::string& size) {
  return "# Octomap OcTree binary file\nid OcTree\nsize " + size + "\nres 0.05\ndata\n";
}

// The InputError's field, or "" when the bytes load.
std::string FieldOfError(const std::string& bytes) {
  try {
    OccupancyMap::FromBytes(bytes, "test.bt");
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "test.bt");
    return e.field();
  }
  return "";
}

TEST(OctreeFile, ReadsWhatOctomapWrites) {
  const std::string bytes = SmallTreeBytes();
  const OccupancyMap map = OccupancyMap::FromBytes(bytes, "small.bt");
  EXPECT_EQ(map.Info().occupied_leaves, 20u);
  EXPECT_EQ(map.Query({0.0, 0.0, 0.3}), OccupancyMap::Cell::kOccupied);
  EXPECT_EQ(map.Query({0.0, 0.0, 0.6}), OccupancyMap::Cell::kFree);
}

TEST(OctreeFile, MissingFileNamesThePath) {
  try {
    OccupancyMap::Load("/nonexistent/where.bt");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.source(), "/nonexistent/where.bt");
    EXPECT_EQ(e.field(), "file");
  }
  const auto dir = test::ScratchDir("octree_file_dir");
  EXPECT_THROW(OccupancyMap::Load(dir), InputError);
  std::ofstream(dir / "empty.bt").close();
  EXPECT_THROW(OccupancyMap::Load(dir / "empty.bt"), InputError);
}

TEST(OctreeFile, RejectsFilesThatAreNotOctrees) {
  EXPECT_EQ(FieldOfError("hello world\n"), "header");
  EXPECT_EQ(FieldOfError(std::string(400000, '\xff')), "header");
  EXPECT_EQ(FieldOfError("# Octomap OcTree binary file\nid OcTree\nres 0.05\n"), "header");
  EXPECT_EQ(FieldOfError("# Octomap OcTree binary file\nid OcTree\nsize 3\nres -1\ndata\n"),
            "header.res");
  EXPECT_EQ(FieldOfError("# Octomap OcTree binary file\nid OcTree\nsize x\nres 0.1\ndata\n"),
            "header.size");
  EXPECT_EQ(FieldOfError("# Octomap OcTree binary file\nsize 3\nres 0.1\ndata\n"), "header.id");
  EXPECT_EQ(FieldOfError("# Octomap OcTree binary file\nid OcTree\nbogus 1\ndata\n"), "header");
}

TEST(OctreeFile, RejectsAllOnesDataThatWouldRecurseForever) {
  // 400 KB of 0xFF after a valid header: every child "inner", deeper than 16 levels.
  EXPECT_EQ(FieldOfError(Header("1000") + std::string(400000, '\xff')), "data");
}

TEST(OctreeFile, RejectsEveryTruncation) {
  const std::string bytes = SmallTreeBytes();
  const std::size_t data = bytes.find("data\n") + 5;
  for (std::size_t cut = 0; cut < bytes.size(); ++cut) {
    const std::string field = FieldOfError(bytes.substr(0, cut));
    EXPECT_NE(field, "") << "cut at " << cut;
    if (cut > data) {
      EXPECT_EQ(field, "data") << "cut at " << cut;
    }
  }
}

TEST(OctreeFile, RejectsSizeMismatchAndTrailingBytes) {
  const std::string bytes = SmallTreeBytes();
  EXPECT_EQ(FieldOfError(bytes + "xx"), "data");
  std::string wrong = bytes;
  const std::size_t at = wrong.find("size ") + 5;
  wrong.insert(at, "9");
  EXPECT_EQ(FieldOfError(wrong), "header.size");
}

TEST(OctreeFile, RejectsEmptyMaps) {
  EXPECT_EQ(FieldOfError(Header("0")), "header.size");
  // A root whose eight children are all free leaves: no occupied voxel.
  EXPECT_EQ(FieldOfError(Header("9") + std::string("\x55\x55", 2)), "data");
}

TEST(OctreeFile, RandomCorruptionNeverCrashes) {
  const std::string bytes = SmallTreeBytes();
  const std::size_t data = bytes.find("data\n") + 5;
  std::mt19937_64 rng(7);
  std::uniform_int_distribution<std::size_t> where(data, bytes.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  int rejected = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    std::string corrupt = bytes;
    for (int k = 0; k < 3; ++k) corrupt[where(rng)] = static_cast<char>(value(rng));
    if (!FieldOfError(corrupt).empty()) ++rejected;
  }
  // Most random edits break the node count or the stream length.
  EXPECT_GT(rejected, 1000);
}

TEST(OctreeFile, ReadsFullOtFiles) {
  octomap::OcTree tree(0.1);
  tree.updateNode(octomap::point3d(0.05f, 0.05f, 0.05f), true);
  tree.updateNode(octomap::point3d(1.05f, 0.05f, 0.05f), false);
  const auto dir = test::ScratchDir("octree_file_ot");
  ASSERT_TRUE(tree.write((dir / "tiny.ot").string()));
  const OccupancyMap map = OccupancyMap::Load(dir / "tiny.ot");
  EXPECT_EQ(map.Query({0.05, 0.05, 0.05}), OccupancyMap::Cell::kOccupied);
  EXPECT_EQ(map.Query({1.05, 0.05, 0.05}), OccupancyMap::Cell::kFree);
  EXPECT_EQ(map.Query({2.05, 0.05, 0.05}), OccupancyMap::Cell::kUnknown);

  std::ifstream in(dir / "tiny.ot", std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  const std::size_t data = bytes.find("data\n") + 5;
  for (std::size_t cut = data; cut < bytes.size(); ++cut) {
    EXPECT_THROW(OccupancyMap::FromBytes(bytes.substr(0, cut), "tiny.ot"), InputError);
  }
  EXPECT_THROW(OccupancyMap::FromBytes(bytes.substr(0, data) + std::string(40000, '\xff'), "x.ot"),
               InputError);
}

}  // namespace
}  // namespace marsupial::maps
