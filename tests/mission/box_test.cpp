// Tests of Box: containment, growth, clamping and validation.
#include "marsupial/mission/box.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(Box, ContainsItsBoundaryButNotBeyond) {
  const Box box{{0, 0, 0}, {1, 2, 3}};
  EXPECT_TRUE(box.Contains({0, 0, 0}));
  EXPECT_TRUE(box.Contains({1, 2, 3}));
  EXPECT_TRUE(box.Contains({0.5, 1, 1.5}));
  EXPECT_FALSE(box.Contains({1.0001, 1, 1}));
  EXPECT_FALSE(box.Contains({0.5, -0.1, 1}));
}

TEST(Box, EmptyIsTheIdentityOfIncluding) {
  EXPECT_TRUE(Box::Empty().IsEmpty());
  const Box box = Box::Empty().Including({1, 2, 3}).Including({-1, 5, 0});
  EXPECT_EQ(box.min, Eigen::Vector3d(-1, 2, 0));
  EXPECT_EQ(box.max, Eigen::Vector3d(1, 5, 3));
}

TEST(Box, InflatedClampAndIntersection) {
  const Box box{{0, 0, 0}, {1, 1, 1}};
  const Box big = box.Inflated(0.5);
  EXPECT_EQ(big.min, Eigen::Vector3d::Constant(-0.5));
  EXPECT_EQ(big.max, Eigen::Vector3d::Constant(1.5));
  EXPECT_EQ(box.Clamp({2, -1, 0.5}), Eigen::Vector3d(1, 0, 0.5));
  EXPECT_TRUE(box.Intersection(Box{{2, 2, 2}, {3, 3, 3}}).IsEmpty());
  EXPECT_EQ(box.Intersection(big).max, box.max);
}

TEST(Box, ValidateRejectsInvertedAndNonFiniteBoxes) {
  EXPECT_NO_THROW((Box{{0, 0, 0}, {1, 1, 1}}.Validate()));
  EXPECT_THROW((Box{{0, 0, 2}, {1, 1, 1}}.Validate()), InputError);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW((Box{{0, nan, 0}, {1, 1, 1}}.Validate("workspace")), InputError);
  try {
    Box{{0, 0, 2}, {1, 1, 1}}.Validate("workspace");
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "workspace");
  }
}

TEST(BoxWorkspace, ContainsIncludesTheFaces) {
  const Box box{.min = {0, 0, 0}, .max = {1, 2, 3}};
  EXPECT_TRUE(box.Contains({1, 2, 3}));
  EXPECT_TRUE(box.Contains({0.5, 1, 0}));
  EXPECT_FALSE(box.Contains({0.5, 2.01, 1}));
}

TEST(BoxWorkspace, EmptyAxisIsRejectedNamingMax) {
  const Box box{.min = {0, 0, 0}, .max = {1, 0, 3}};
  try {
    box.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "max");
    EXPECT_EQ(error.value(), "[1, 0, 3]");
  }
}

TEST(BoxWorkspace, NanCornerIsRejected) {
  const Box box{.min = {0, std::nan(""), 0}, .max = {1, 1, 1}};
  EXPECT_THROW(box.Validate(), InputError);
}

}  // namespace
}  // namespace marsupial
