// Tests of whole-file reads, YAML parsing errors and path resolution.
#include "yaml_document.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::detail {
namespace {

TEST(YamlDocument, SyntaxErrorNamesSourceAndLine) {
  try {
    ParseYaml("a: 1\nb: [1, 2\nc: 3\n", "f.yaml");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.source(), "f.yaml");
    EXPECT_GE(error.line(), 2);
    EXPECT_EQ(error.rule().rfind("invalid YAML: ", 0), 0u) << error.rule();
  }
}

TEST(YamlDocument, FolderIsNotAFile) {
  EXPECT_THROW(ReadTextFile(MARSUPIAL_SOURCE_DIR), InputError);
  EXPECT_THROW(ReadTextFile("/nonexistent/file.yaml"), InputError);
}

// A device reads without end: it must be refused before reading, not read until memory runs out.
TEST(YamlDocument, DeviceIsNotARegularFile) {
  try {
    ReadTextFile("/dev/zero");
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "/dev/zero: is not a regular file");
  }
}

TEST(YamlDocument, RelativePathsResolveAgainstTheFolder) {
  EXPECT_EQ(ResolvePath("/data/scenarios", "../maps/a.bt"), "/data/maps/a.bt");
  EXPECT_EQ(ResolvePath("/data/scenarios", "/abs/./b.bt"), "/abs/b.bt");
  EXPECT_TRUE(ResolvePath("", "c.bt").is_absolute());
}

}  // namespace
}  // namespace marsupial::detail
