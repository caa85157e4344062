// Tests of Box3.
#include "marsupial/mission/box3.hpp"

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(Box3, DefaultsPassValidate) { EXPECT_NO_THROW(Box3{}.Validate()); }

TEST(Box3, ContainsIncludesTheFaces) {
  const Box3 box{.min = {0, 0, 0}, .max = {1, 2, 3}};
  EXPECT_TRUE(box.Contains({1, 2, 3}));
  EXPECT_TRUE(box.Contains({0.5, 1, 0}));
  EXPECT_FALSE(box.Contains({0.5, 2.01, 1}));
}

TEST(Box3, EmptyAxisIsRejectedNamingMax) {
  const Box3 box{.min = {0, 0, 0}, .max = {1, 0, 3}};
  try {
    box.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "max");
    EXPECT_EQ(error.value(), "[1, 0, 3]");
  }
}

TEST(Box3, NanCornerIsRejected) {
  const Box3 box{.min = {0, std::nan(""), 0}, .max = {1, 1, 1}};
  EXPECT_THROW(box.Validate(), InputError);
}

}  // namespace
}  // namespace marsupial
