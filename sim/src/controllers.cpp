// The default controllers of the UAV, the UGV and the winch.
#include "marsupial/sim/controllers.hpp"

#include <algorithm>
#include <cmath>

#include "marsupial/mission/tether_config.hpp"

namespace marsupial::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kMaxTilt = 0.7;  // [rad] largest commanded tilt (40 degrees).

double WrapAngle(double a) { return std::remainder(a, 2.0 * kPi); }

Eigen::Vector3d Clip(const Eigen::Vector3d& v, double limit) {
  const double n = v.norm();
  return n > limit ? Eigen::Vector3d(v * (limit / n)) : v;
}

class DefaultUavController final : public UavController {
 public:
  DefaultUavController(const UavConfig& uav, const UavControllerGains& gains)
      : uav_(uav), gains_(gains), inertia_(UavInertia(uav.mass, uav.radius)) {}

  UavActuation Update(const UavState& s,
                      const UavCommand& command,
                      double max_thrust,
                      double dt) override {
    const Eigen::Matrix3d R = s.q_WA.toRotationMatrix();
    const Eigen::Vector3d gravity(0.0, 0.0, -kGravity);
    // Disturbance observer: the external force is what the measured acceleration needs beyond
    // gravity and the thrust applied in the last step.
    if (started_) {
      const Eigen::Vector3d external = uav_.mass * (s.a_WA - gravity) - last_force_;
      const double alpha = std::min(1.0, dt / gains_.observer);
      disturbance_ += alpha * (external - disturbance_);
    }
    started_ = true;

    Eigen::Vector3d v_des = Eigen::Vector3d::Zero();
    if (command.mode == UavMode::kPosition) {
      const Eigen::Vector3d e = command.p_WA - s.p_WA;
      const double d = e.norm();
      // Cruise, then slow down inside slow_down_distance at constant deceleration (speed as
      // the square root of the distance), then hold with the position gain.
      double speed = std::min(command.speed, gains_.position * d);
      if (uav_.slow_down_distance > 0.0) {
        speed = std::min(speed, command.speed * std::sqrt(d / uav_.slow_down_distance));
      }
      if (d > 1e-12) v_des = e * (speed / d);
    } else if (command.mode == UavMode::kVelocity) {
      v_des = command.v_WA;
    } else {
      v_des = command.v_WA + gains_.position * (command.p_WA - s.p_WA);
    }
    v_des = Clip(v_des, uav_.max_speed);
    const Eigen::Vector3d a_ff =
        command.mode == UavMode::kTrajectory ? command.a_WA : Eigen::Vector3d::Zero();
    const Eigen::Vector3d a_des = Clip(a_ff + gains_.velocity * (v_des - s.v_WA), uav_.max_accel);

    // Force wanted, tilt-limited; thrust is its projection on the current body z axis.
    Eigen::Vector3d f = uav_.mass * (a_des - gravity) - disturbance_;
    f.z() = std::max(f.z(), 0.1 * uav_.mass * kGravity);
    const double horizontal = f.head<2>().norm();
    const double max_horizontal = f.z() * std::tan(kMaxTilt);
    if (horizontal > max_horizontal) f.head<2>() *= max_horizontal / horizontal;
    const Eigen::Vector3d z_d = f.normalized();
    const double thrust = std::clamp(f.dot(R.col(2)), 0.0, max_thrust);

    // Attitude (geometric error on SO(3)) with the current heading, then heading separately.
    const double yaw = std::atan2(R(1, 0), R(0, 0));
    const Eigen::Vector3d x_c(std::cos(yaw), std::sin(yaw), 0.0);
    Eigen::Vector3d y_d = z_d.cross(x_c);
    if (y_d.norm() < 1e-9) y_d = R.col(1);
    y_d.normalize();
    Eigen::Matrix3d R_d;
    R_d.col(0) = y_d.cross(z_d);
    R_d.col(1) = y_d;
    R_d.col(2) = z_d;
    const Eigen::Matrix3d E = 0.5 * (R_d.transpose() * R - R.transpose() * R_d);
    const Eigen::Vector3d e_R(E(2, 1), E(0, 2), E(1, 0));
    Eigen::Vector3d w_des = Eigen::Vector3d::Zero();
    w_des.z() = gains_.yaw * WrapAngle(command.yaw - yaw);
    Eigen::Vector3d alpha = -gains_.attitude * e_R + gains_.rate * (w_des - s.w_A);
    alpha.z() = gains_.rate * (w_des.z() - s.w_A.z());
    const Eigen::Vector3d Iw = inertia_.cwiseProduct(s.w_A);
    UavActuation out;
    out.thrust = thrust;
    out.torque_A = inertia_.cwiseProduct(alpha) + s.w_A.cross(Iw);
    last_force_ = thrust * R.col(2);
    return out;
  }

  void StartHolding(const Eigen::Vector3d& f_W) override { disturbance_ = f_W; }

 private:
  UavConfig uav_;
  UavControllerGains gains_;
  Eigen::Vector3d inertia_;
  Eigen::Vector3d disturbance_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d last_force_ = Eigen::Vector3d::Zero();
  bool started_ = false;
};

class DefaultUgvController final : public UgvController {
 public:
  DefaultUgvController(const UgvConfig& ugv, const UgvControllerGains& gains)
      : ugv_(ugv), gains_(gains) {}

  UgvMotion Update(const UgvState& s, const UgvCommand& command, double /*dt*/) override {
    const Eigen::Vector2d e = command.p_WG - s.p_WG.head<2>();
    const double d = e.norm();
    UgvMotion out;
    double yaw_rate = gains_.yaw * WrapAngle(command.yaw - s.yaw);
    if (command.mode == UgvMode::kTrajectory) {
      out.v_WG = command.v_WG + gains_.position * e;
      yaw_rate += command.yaw_rate;
    } else if (d > 1e-12) {
      out.v_WG = e * (std::min(command.speed, gains_.position * d) / d);
    }
    out.yaw_rate = std::clamp(yaw_rate, -ugv_.max_yaw_rate, ugv_.max_yaw_rate);
    return out;
  }

 private:
  UgvConfig ugv_;
  UgvControllerGains gains_;
};

class DefaultWinchController final : public WinchController {
 public:
  DefaultWinchController(const WinchConfig& winch, const WinchControllerGains& gains)
      : winch_(winch), gains_(gains) {}

  double Update(const WinchState& s, double target_length, double /*dt*/) override {
    return std::clamp(gains_.length * (target_length - s.length),
                      -winch_.MaxPayoutRate(),
                      winch_.MaxPayoutRate());
  }

 private:
  WinchConfig winch_;
  WinchControllerGains gains_;
};

}  // namespace

Eigen::Vector3d UavInertia(double mass, double radius) {
  // Four rotor masses on arms of `radius`/sqrt(2) each way plus a central body: roughly a disc.
  const double ixx = 0.25 * mass * radius * radius;
  return {ixx, ixx, 2.0 * ixx};
}

std::unique_ptr<UavController> MakeUavController(const UavConfig& uav,
                                                 const UavControllerGains& gains) {
  return std::make_unique<DefaultUavController>(uav, gains);
}

std::unique_ptr<UgvController> MakeUgvController(const UgvConfig& ugv,
                                                 const UgvControllerGains& gains) {
  return std::make_unique<DefaultUgvController>(ugv, gains);
}

std::unique_ptr<WinchController> MakeWinchController(const WinchConfig& winch,
                                                     const WinchControllerGains& gains) {
  return std::make_unique<DefaultWinchController>(winch, gains);
}

}  // namespace marsupial::sim
