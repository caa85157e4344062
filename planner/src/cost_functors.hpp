// The trajectory optimiser's residuals as Ceres autodiff functors, and the field lookups they use.
#pragma once

#include <vector>

#include <Eigen/Core>
#include <ceres/ceres.h>

#include "marsupial/catenary/catenary_autodiff.hpp"
#include "marsupial/maps/distance_field.hpp"

#include "drivable_field.hpp"

namespace marsupial::planner {

/// Smooth |x| for autodiff: sqrt(|x|^2 + eps^2), differentiable at 0.
template <typename T, int N>
T SmoothNorm(const Eigen::Matrix<T, N, 1>& x) {
  using std::sqrt;
  return sqrt(x.squaredNorm() + T(1e-8));
}

/// w * max(0, x), the hinge of every limit residual.
template <typename T>
T Hinge(const T& x, double weight) {
  return x > T(0.0) ? T(weight) * x : T(0.0);
}

/// Distance-field lookup d(p) with the interpolant's gradient: one residual, one block of 3.
class FieldDistanceCost : public ceres::SizedCostFunction<1, 3> {
 public:
  explicit FieldDistanceCost(const maps::DistanceField& field) : field_(field) {}
  bool Evaluate(double const* const* parameters,
                double* residuals,
                double** jacobians) const override {
    const Eigen::Vector3d p(parameters[0][0], parameters[0][1], parameters[0][2]);
    Eigen::Vector3d gradient;
    residuals[0] = field_.Distance(p, &gradient);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      for (int i = 0; i < 3; ++i) jacobians[0][i] = gradient[i];
    }
    return true;
  }

 private:
  const maps::DistanceField& field_;
};

/// Distance to non-drivable ground d(x, y) with its gradient: one residual, one block of 2.
class DrivableDistanceCost : public ceres::SizedCostFunction<1, 2> {
 public:
  explicit DrivableDistanceCost(const DrivableField& field) : field_(field) {}
  bool Evaluate(double const* const* parameters,
                double* residuals,
                double** jacobians) const override {
    Eigen::Vector2d gradient;
    residuals[0] = field_.Distance({parameters[0][0], parameters[0][1]}, &gradient);
    if (jacobians != nullptr && jacobians[0] != nullptr) {
      jacobians[0][0] = gradient.x();
      jacobians[0][1] = gradient.y();
    }
    return true;
  }

 private:
  const DrivableField& field_;
};

/// w * (|p1 - p0| - target): successive waypoints equally spaced.
template <int Dim>
struct SpacingResidual {
  double target = 0.0;
  double weight = 1.0;
  template <typename T>
  bool operator()(const T* p0, const T* p1, T* r) const {
    const Eigen::Map<const Eigen::Matrix<T, Dim, 1>> a(p0);
    const Eigen::Map<const Eigen::Matrix<T, Dim, 1>> b(p1);
    r[0] = T(weight) * (SmoothNorm<T, Dim>(b - a) - T(target));
    return true;
  }
};

/// w * (p0 - 2 p1 + p2): the second difference of the path.
template <int Dim>
struct SmoothnessResidual {
  double weight = 1.0;
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, T* r) const {
    for (int i = 0; i < Dim; ++i) r[i] = T(weight) * (p0[i] - 2.0 * p1[i] + p2[i]);
    return true;
  }
};

/// w * max(0, threshold - d(p)): the UAV kept `threshold` from the obstacles.
struct PointClearanceResidual {
  PointClearanceResidual(const maps::DistanceField& field, double threshold, double weight)
      : distance(new FieldDistanceCost(field)), threshold(threshold), weight(weight) {}
  template <typename T>
  bool operator()(const T* p, T* r) const {
    T d;
    distance(p, &d);
    r[0] = Hinge(T(threshold) - d, weight);
    return true;
  }
  ceres::CostFunctionToFunctor<1, 3> distance;
  double threshold;
  double weight;
};

/// The UGV's body axis at heights `axis_z` (fixed ground under it) kept `threshold` from the
/// obstacles: one hinge per height.
template <int Heights>
struct UgvClearanceResidual {
  UgvClearanceResidual(const maps::DistanceField& field,
                       const std::array<double, Heights>& axis_z,
                       double threshold,
                       double weight)
      : distance(new FieldDistanceCost(field)),
        axis_z(axis_z),
        threshold(threshold),
        weight(weight) {}
  template <typename T>
  bool operator()(const T* ugv, T* r) const {
    for (int k = 0; k < Heights; ++k) {
      const T p[3] = {ugv[0], ugv[1], T(axis_z[k])};
      T d;
      distance(p, &d);
      r[k] = Hinge(T(threshold) - d, weight);
    }
    return true;
  }
  ceres::CostFunctionToFunctor<1, 3> distance;
  std::array<double, Heights> axis_z;
  double threshold;
  double weight;
};

/// w * max(0, margin - d(x, y)) with d the distance to non-drivable ground.
struct DrivableResidual {
  DrivableResidual(const DrivableField& field, double margin, double weight)
      : distance(new DrivableDistanceCost(field)), margin(margin), weight(weight) {}
  template <typename T>
  bool operator()(const T* ugv, T* r) const {
    T d;
    distance(ugv, &d);
    r[0] = Hinge(T(margin) - d, weight);
    return true;
  }
  ceres::CostFunctionToFunctor<1, 2> distance;
  double margin;
  double weight;
};

/// w * dt: the total duration.
struct TimeResidual {
  double weight = 1.0;
  template <typename T>
  bool operator()(const T* dt, T* r) const {
    r[0] = T(weight) * dt[0];
    return true;
  }
};

/// w * max(0, |p1 - p0| / dt - limit): a speed limit (Dim 1: the winch payout rate).
template <int Dim>
struct VelocityResidual {
  double limit = 1.0;
  double weight = 1.0;
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* dt, T* r) const {
    const Eigen::Map<const Eigen::Matrix<T, Dim, 1>> a(p0);
    const Eigen::Map<const Eigen::Matrix<T, Dim, 1>> b(p1);
    r[0] = Hinge(SmoothNorm<T, Dim>(b - a) / dt[0] - T(limit), weight);
    return true;
  }
};

/// w * max(0, |v1 - v0| / mean(dt0, dt1) - limit): an acceleration limit.
template <int Dim>
struct AccelerationResidual {
  double limit = 1.0;
  double weight = 1.0;
  template <typename T>
  bool operator()(const T* p0, const T* p1, const T* p2, const T* dt0, const T* dt1, T* r) const {
    const Eigen::Map<const Eigen::Matrix<T, Dim, 1>> a(p0);
    const Eigen::Map<const Eigen::Matrix<T, Dim, 1>> b(p1);
    const Eigen::Map<const Eigen::Matrix<T, Dim, 1>> c(p2);
    const Eigen::Matrix<T, Dim, 1> dv = (c - b) / dt1[0] - (b - a) / dt0[0];
    r[0] = Hinge(SmoothNorm<T, Dim>(dv) / (0.5 * (dt0[0] + dt1[0])) - T(limit), weight);
    return true;
  }
};

/// The outlet of a UGV at (x, y) on ground z_ground: p_GO on its vertical axis.
template <typename T>
Eigen::Matrix<T, 3, 1> OutletOf(const T* ugv, double z_ground, const Eigen::Vector3d& p_GO) {
  return {ugv[0] + T(p_GO.x()), ugv[1] + T(p_GO.y()), T(z_ground + p_GO.z())};
}

/// Catenary points at `fractions` of the tether (derivatives through the catenary formulas)
/// kept `threshold` from the obstacles: one hinge per point.
struct TetherClearanceResidual {
  static constexpr int kPoints = 12;
  TetherClearanceResidual(const maps::DistanceField& field,
                          double z_ground,
                          const Eigen::Vector3d& p_GO,
                          double threshold,
                          double weight)
      : distance(new FieldDistanceCost(field)),
        z_ground(z_ground),
        p_GO(p_GO),
        threshold(threshold),
        weight(weight) {}
  template <typename T>
  bool operator()(const T* ugv, const T* uav, const T* length, T* r) const {
    const Eigen::Matrix<T, 3, 1> p_WO = OutletOf(ugv, z_ground, p_GO);
    const Eigen::Matrix<T, 3, 1> p_WA(uav[0], uav[1], uav[2]);
    for (int k = 0; k < kPoints; ++k) {
      const double fraction = (k + 1.0) / (kPoints + 1.0);
      const Eigen::Matrix<T, 3, 1> p =
          catenary::CatenaryPointAtFraction<T>(p_WO, p_WA, length[0], fraction);
      T d;
      distance(p.data(), &d);
      r[k] = Hinge(T(threshold) - d, weight);
    }
    return true;
  }
  ceres::CostFunctionToFunctor<1, 3> distance;
  double z_ground;
  Eigen::Vector3d p_GO;
  double threshold;
  double weight;
};

/// w * max(0, ratio * |A - O| - L) and w * max(0, L - max_length): the length bounds.
struct TetherLengthResidual {
  double z_ground = 0.0;
  Eigen::Vector3d p_GO = Eigen::Vector3d::Zero();
  double min_slack_ratio = 1.005;
  double max_length = 18.95;
  double weight = 1.0;
  template <typename T>
  bool operator()(const T* ugv, const T* uav, const T* length, T* r) const {
    const Eigen::Matrix<T, 3, 1> p_WO = OutletOf(ugv, z_ground, p_GO);
    const Eigen::Matrix<T, 3, 1> p_WA(uav[0], uav[1], uav[2]);
    r[0] = Hinge(T(min_slack_ratio) * SmoothNorm<T, 3>(p_WA - p_WO) - length[0], weight);
    r[1] = Hinge(length[0] - T(max_length), weight);
    return true;
  }
};

}  // namespace marsupial::planner
