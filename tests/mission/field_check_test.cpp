// Tests of the shared field checks and number formatting.
#include "field_check.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace marsupial::detail {
namespace {

TEST(FieldCheck, FormatNumberIsShortestAndExact) {
  EXPECT_EQ(FormatNumber(0.1), "0.1");
  EXPECT_EQ(FormatNumber(-1.0), "-1");
  EXPECT_EQ(FormatNumber(18.95), "18.95");
  EXPECT_EQ(FormatNumber(std::nan("")), "nan");
  EXPECT_EQ(FormatNumber(-INFINITY), "-inf");
  const double third = 1.0 / 3.0;
  EXPECT_EQ(std::stod(FormatNumber(third)), third);
}

TEST(FieldCheck, RulesQuoteTheBound) {
  try {
    RequireAtLeast("k", 0.5, 1.0);
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_STREQ(error.what(), "k = 0.5: must be >= 1");
  }
  EXPECT_THROW(RequirePositive("x", 0.0), InputError);
  EXPECT_THROW(RequireNonNegative("x", std::nan("")), InputError);
  EXPECT_NO_THROW(RequireInRange("x", 0.2, 0.0, 0.2));
  EXPECT_THROW(RequireInRange("x", 0.0, 0.0, 0.2), InputError);
}

TEST(FieldCheck, PartErrorsGetThePrefix) {
  struct Part {
    void Validate() const { throw InputError("mass", "-1", "must be > 0"); }
  };
  try {
    ValidatePart("uav", Part{});
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "uav.mass");
  }
}

}  // namespace
}  // namespace marsupial::detail
