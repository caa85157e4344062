// Tests of InputError's message and attribution.
#include "marsupial/mission/input_error.hpp"

#include <gtest/gtest.h>

namespace marsupial {
namespace {

TEST(InputError, MessageNamesSourceLineFieldValueAndRule) {
  const InputError error("mission.yaml", 14, "tether.length3.length", "-1", "must be > 0");
  EXPECT_STREQ(error.what(), "mission.yaml:14: tether.length3.length = -1: must be > 0");
  EXPECT_EQ(error.line(), 14);
  EXPECT_EQ(error.field(), "tether.length3.length");
}

TEST(InputError, PartsThatAreUnknownAreLeftOut) {
  EXPECT_STREQ(InputError("step", "-1", "must be > 0").what(), "step = -1: must be > 0");
  EXPECT_STREQ(InputError("--map", 0, "--map", "", "is required").what(),
               "--map: --map: is required");
  EXPECT_STREQ(InputError("a.yaml", 3, "", "", "invalid YAML").what(), "a.yaml:3: invalid YAML");
}

TEST(InputError, WithSourceKeepsAKnownLine) {
  const InputError inner("step", "-1", "must be > 0");
  EXPECT_STREQ(inner.WithSource("s.yaml", 6).what(), "s.yaml:6: step = -1: must be > 0");
  const InputError located("x.yaml", 2, "k", "v", "r");
  EXPECT_EQ(located.WithSource("y.yaml", 9).line(), 2);
}

TEST(InputError, WithFieldPrefixNestsTheField) {
  const InputError inner("step", "-1", "must be > 0");
  EXPECT_EQ(inner.WithFieldPrefix("sim").field(), "sim.step");
  EXPECT_EQ(inner.WithFieldPrefix("sim").WithFieldPrefix("run").field(), "run.sim.step");
  EXPECT_EQ(inner.WithFieldPrefix("").field(), "step");
}

}  // namespace
}  // namespace marsupial
