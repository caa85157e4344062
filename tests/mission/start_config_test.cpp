// Tests of StartConfig and the platform rule.
#include "marsupial/mission/start_config.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(StartConfig, DefaultsPassValidate) { EXPECT_NO_THROW(StartConfig{}.Validate()); }

TEST(StartConfig, AbsentUavStartsOnThePlatform) {
  EXPECT_TRUE(UavStartsOnPlatform(StartConfig{}, WinchConfig{}, 0.0));
}

TEST(StartConfig, UavNearTheRotatedPlatformIsOnIt) {
  StartConfig start{.p_WG_xy = {1.0, 1.0}, .yaw_WG = std::numbers::pi};
  const Eigen::Vector3d rest = StartPlatformPosition(start, WinchConfig{}, 2.0);
  EXPECT_NEAR(rest.x(), 0.7, 1e-12);
  EXPECT_NEAR(rest.y(), 1.0, 1e-12);
  EXPECT_NEAR(rest.z(), 3.2, 1e-12);
  start.p_WA = rest + Eigen::Vector3d(0.0, 0.49, 0.0);
  EXPECT_TRUE(UavStartsOnPlatform(start, WinchConfig{}, 2.0));
  start.p_WA = rest + Eigen::Vector3d(0.0, 0.0, 0.51);
  EXPECT_FALSE(UavStartsOnPlatform(start, WinchConfig{}, 2.0));
}

TEST(StartConfig, NonFiniteUavIsRejected) {
  StartConfig start;
  start.p_WA = Eigen::Vector3d(0.0, INFINITY, 1.0);
  try {
    start.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "uav_position");
    EXPECT_EQ(error.value(), "[0, inf, 1]");
  }
}

}  // namespace
}  // namespace marsupial
