// LawTiming: the times of a planned mission stretched until its time law keeps every limit.
#pragma once

#include <vector>

#include "marsupial/mission/mission.hpp"
#include "marsupial/mission/robot_config.hpp"
#include "marsupial/mission/time_law.hpp"

namespace marsupial::planner {

/// The largest ratio of a law's peak over its limit on one knot segment: speed, turn rate and
/// payout rate over robot.*.max_speed, ugv.max_yaw_rate and winch.MaxPayoutRate(), and the square
/// roots of accelerations over ugv.max_accel, uav.max_accel and the drum's (a ratio r of time
/// stretch divides speeds by r and accelerations by r^2). At most 1 keeps every limit.
double LimitRatio(const TimeLawPeaks& peaks, const RobotConfig& robot);

/// Stretches the segments of the timed `mission` whose time law breaks a limit of `robot`
/// until none does, or `max_rounds` have passed; returns the largest LimitRatio left (<= 1 when
/// every limit is kept). Precondition: TimeLaw(*mission) succeeds.
double StretchToLimits(Mission* mission, const RobotConfig& robot, int max_rounds = 50);

}  // namespace marsupial::planner
