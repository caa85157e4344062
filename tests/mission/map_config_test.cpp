// Tests of MapConfig.
#include "marsupial/mission/map_config.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(MapConfig, DefaultsPassValidate) { EXPECT_NO_THROW(MapConfig{}.Validate()); }

TEST(MapConfig, BuiltinNameIsTheTextAfterThePrefix) {
  const MapConfig map{.path = "builtin:wall"};
  EXPECT_TRUE(map.IsBuiltin());
  EXPECT_EQ(map.BuiltinName(), "wall");
  EXPECT_FALSE(MapConfig{.path = "maps/builtin:wall.bt"}.IsBuiltin());
}

TEST(MapConfig, BuiltinWithoutNameIsRejected) {
  try {
    MapConfig{.path = "builtin:"}.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "path");
  }
}

TEST(MapConfig, CompanionMapWithoutMapIsRejected) {
  try {
    MapConfig{.obstacles_path = "x_obstacles.bt"}.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "obstacles");
  }
}

TEST(MapConfig, UnknownSpaceNamesReadBothWays) {
  EXPECT_EQ(EnumName(UnknownSpace::kOccupied), "occupied");
  EXPECT_EQ(EnumFromName<UnknownSpace>("free"), UnknownSpace::kFree);
  EXPECT_FALSE(EnumFromName<UnknownSpace>("Free").has_value());
  EXPECT_EQ(EnumRule<UnknownSpace>(), "must be one of free, occupied");
}

}  // namespace
}  // namespace marsupial
