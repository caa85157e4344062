// Tests of the UGV, UAV and winch parameters.
#include "marsupial/mission/robot_config.hpp"

#include <numbers>

#include <gtest/gtest.h>

#include "marsupial/mission/input_error.hpp"

namespace marsupial {
namespace {

TEST(RobotConfig, DefaultsPassValidate) {
  EXPECT_NO_THROW(UgvConfig{}.Validate());
  EXPECT_NO_THROW(UavConfig{}.Validate());
  EXPECT_NO_THROW(WinchConfig{}.Validate());
  EXPECT_NO_THROW(RobotConfig{}.Validate());
}

TEST(RobotConfig, ErrorsNameThePart) {
  RobotConfig robot;
  robot.uav.mass = -1.0;
  try {
    robot.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "uav.mass");
    EXPECT_EQ(error.value(), "-1");
    EXPECT_EQ(error.rule(), "must be > 0");
  }
}

TEST(RobotConfig, MaxSpeedBelowCruiseIsRejected) {
  UgvConfig ugv;
  ugv.max_speed = 0.05;
  try {
    ugv.Validate();
    FAIL() << "expected InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.field(), "max_speed");
    EXPECT_EQ(error.rule(), "must be >= 0.07");
  }
}

TEST(RobotConfig, ThrustHeadroomMustExceedOne) {
  UavConfig uav;
  uav.thrust_headroom = 1.0;
  EXPECT_THROW(uav.Validate(), InputError);
}

TEST(RobotConfig, WinchPayoutRateIsRadiusTimesRate) {
  EXPECT_NEAR(WinchConfig{}.MaxPayoutRate(), 0.314, 1e-12);
}

TEST(RobotConfig, UgvPointInWorldRotatesAboutZ) {
  const Eigen::Vector3d p =
      UgvPointInWorld({1.0, 2.0, 0.5}, std::numbers::pi / 2.0, Eigen::Vector3d(0.3, 0.0, 1.2));
  EXPECT_NEAR(p.x(), 1.0, 1e-12);
  EXPECT_NEAR(p.y(), 2.3, 1e-12);
  EXPECT_NEAR(p.z(), 1.7, 1e-12);
}

}  // namespace
}  // namespace marsupial
