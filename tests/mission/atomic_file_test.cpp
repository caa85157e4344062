// Tests of WriteFileAtomically.
#include "marsupial/mission/atomic_file.hpp"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

namespace marsupial {
namespace {

namespace fs = std::filesystem;

std::string Read(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(WriteFileAtomically, ReplacesTheWholeFileAndLeavesNoTemporary) {
  const fs::path dir = fs::path(MARSUPIAL_BINARY_DIR) / "tests_tmp" / "atomic_file";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path path = dir / "out.yaml";
  WriteFileAtomically(path, "first version, longer than the second\n");
  WriteFileAtomically(path, std::string("second\0binary", 13));
  EXPECT_EQ(Read(path), std::string("second\0binary", 13));
  for (const fs::directory_entry& entry : fs::directory_iterator(dir)) {
    EXPECT_EQ(entry.path().filename(), "out.yaml") << "left behind";
  }
}

TEST(WriteFileAtomically, MissingFolderThrowsNamingThePath) {
  try {
    WriteFileAtomically("/nonexistent/folder/out.yaml", "x");
    FAIL() << "expected std::runtime_error";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/folder/out.yaml"), std::string::npos);
  }
}

}  // namespace
}  // namespace marsupial
