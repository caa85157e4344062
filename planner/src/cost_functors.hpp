// The trajectory optimiser's residuals as Ceres autodiff functors, and the field lookups they use.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>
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
  /// The same at the midpoint of p0 and p1 (between two waypoints).
  template <typename T>
  bool operator()(const T* p0, const T* p1, T* r) const {
    const T p[3] = {0.5 * (p0[0] + p1[0]), 0.5 * (p0[1] + p1[1]), 0.5 * (p0[2] + p1[2])};
    return (*this)(p, r);
  }
  ceres::CostFunctionToFunctor<1, 3> distance;
  double threshold;
  double weight;
};

/// Points on the surface of the UGV's body box, each the centre of a face patch of the given
/// radius (the patch lies in the ball of that radius around it): a box kept `clearance` from the
/// obstacles when every point is radius + clearance from them, since the nearest body point to
/// an outside obstacle lies on the surface.
struct BodyPoint {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  ///< From the UGV's (x, y) and ground [m].
  double radius = 0.0;                               ///< Patch radius [m].
};

/// The face patches of a box `length` (along the heading `yaw`) x `width` from `bottom` to
/// `top` above the ground, each patch at most `spacing` along each side [m, rad].
inline std::vector<BodyPoint> BodySurfacePoints(
    double length, double width, double bottom, double top, double yaw, double spacing) {
  const Eigen::Vector3d lo(-0.5 * length, -0.5 * width, bottom);
  const Eigen::Vector3d hi(0.5 * length, 0.5 * width, top);
  const Eigen::Matrix3d R = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  std::vector<BodyPoint> points;
  // Each face: the axis it is normal to and its side.
  for (int axis = 0; axis < 3; ++axis) {
    const int u = (axis + 1) % 3;
    const int v = (axis + 2) % 3;
    const double extent_u = hi[u] - lo[u];
    const double extent_v = hi[v] - lo[v];
    const int nu = std::max(1, static_cast<int>(std::ceil(extent_u / spacing - 1e-9)));
    const int nv = std::max(1, static_cast<int>(std::ceil(extent_v / spacing - 1e-9)));
    const double du = extent_u / nu;
    const double dv = extent_v / nv;
    for (const double side : {lo[axis], hi[axis]}) {
      for (int i = 0; i < nu; ++i) {
        for (int j = 0; j < nv; ++j) {
          Eigen::Vector3d q;
          q[axis] = side;
          q[u] = lo[u] + (i + 0.5) * du;
          q[v] = lo[v] + (j + 0.5) * dv;
          const Eigen::Vector3d xy = R * Eigen::Vector3d(q.x(), q.y(), 0.0);
          points.push_back({.offset = Eigen::Vector3d(xy.x(), xy.y(), q.z()),
                            .radius = 0.5 * std::hypot(du, dv)});
        }
      }
    }
  }
  return points;
}

/// The UGV body box at fixed ground height `z_ground`, each face patch kept its target distance
/// from the obstacles (radius + clearance guarantees the clearance): one hinge per patch. The
/// body moves with (x, y) at a fixed heading (the offsets are in the world frame).
struct UgvClearanceResidual {
  UgvClearanceResidual(const maps::DistanceField& field,
                       std::vector<BodyPoint> points,
                       double z_ground,
                       std::vector<double> targets,
                       double weight)
      : distance(new FieldDistanceCost(field)),
        points(std::move(points)),
        z_ground(z_ground),
        targets(std::move(targets)),
        weight(weight) {}
  int residuals() const { return static_cast<int>(points.size()); }
  /// Where patch k is for the UGV at (x, y) [m].
  Eigen::Vector3d PatchAt(const Eigen::Vector2d& xy, std::size_t k) const {
    return {xy.x() + points[k].offset.x(),
            xy.y() + points[k].offset.y(),
            z_ground + points[k].offset.z()};
  }
  template <typename T>
  bool operator()(T const* const* parameters, T* r) const {
    const T* ugv = parameters[0];
    for (std::size_t k = 0; k < points.size(); ++k) {
      const Eigen::Vector3d& o = points[k].offset;
      const T p[3] = {ugv[0] + T(o.x()), ugv[1] + T(o.y()), T(z_ground + o.z())};
      T d;
      distance(p, &d);
      r[k] = Hinge(T(targets[k]) - d, weight);
    }
    return true;
  }
  ceres::CostFunctionToFunctor<1, 3> distance;
  std::vector<BodyPoint> points;
  double z_ground;
  std::vector<double> targets;  ///< Per patch [m].
  double weight;
};

/// The UGV residual as a Ceres cost function of the UGV's (x, y).
inline ceres::CostFunction* MakeUgvClearanceCost(UgvClearanceResidual* residual) {
  auto* cost = new ceres::DynamicAutoDiffCostFunction<UgvClearanceResidual, 4>(residual);
  cost->AddParameterBlock(2);
  cost->SetNumResiduals(residual->residuals());
  return cost;
}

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

/// Catenary points at `fractions` of the tether (derivatives through the catenary formulas,
/// solved once per evaluation) kept `threshold` from the obstacles: one hinge per point.
struct TetherClearanceResidual {
  static constexpr int kPoints = 12;
  TetherClearanceResidual(const maps::DistanceField& field,
                          double z_ground,
                          const Eigen::Vector3d& p_GO,
                          const std::array<double, kPoints>& targets,
                          double weight)
      : distance(new FieldDistanceCost(field)),
        z_ground(z_ground),
        p_GO(p_GO),
        targets(targets),
        weight(weight) {}
  /// Every point kept `threshold` from the obstacles.
  TetherClearanceResidual(const maps::DistanceField& field,
                          double z_ground,
                          const Eigen::Vector3d& p_GO,
                          double threshold,
                          double weight)
      : TetherClearanceResidual(field, z_ground, p_GO, Filled(threshold), weight) {}
  static double Fraction(int k) { return (k + 1.0) / (kPoints + 1.0); }
  static std::array<double, kPoints> Filled(double value) {
    std::array<double, kPoints> a{};
    a.fill(value);
    return a;
  }
  template <typename T>
  bool operator()(const T* ugv, const T* uav, const T* length, T* r) const {
    const Eigen::Matrix<T, 3, 1> p_WO = OutletOf(ugv, z_ground, p_GO);
    const Eigen::Matrix<T, 3, 1> p_WA(uav[0], uav[1], uav[2]);
    // One catenary solve gives every point.
    const catenary::CatenaryCurve<T> curve(p_WO, p_WA, length[0]);
    for (int k = 0; k < kPoints; ++k) {
      const Eigen::Matrix<T, 3, 1> p = curve.PointAt(Fraction(k));
      T d;
      distance(p.data(), &d);
      r[k] = Hinge(T(targets[k]) - d, weight);
    }
    return true;
  }
  /// The same halfway between two waypoints (positions and length interpolated linearly, as
  /// the exact check interpolates them; z_ground is then the mean of their ground heights).
  template <typename T>
  bool operator()(const T* ugv0,
                  const T* uav0,
                  const T* length0,
                  const T* ugv1,
                  const T* uav1,
                  const T* length1,
                  T* r) const {
    const T ugv[2] = {0.5 * (ugv0[0] + ugv1[0]), 0.5 * (ugv0[1] + ugv1[1])};
    const T uav[3] = {
        0.5 * (uav0[0] + uav1[0]), 0.5 * (uav0[1] + uav1[1]), 0.5 * (uav0[2] + uav1[2])};
    const T length[1] = {0.5 * (length0[0] + length1[0])};
    return (*this)(ugv, uav, length, r);
  }
  ceres::CostFunctionToFunctor<1, 3> distance;
  double z_ground;
  Eigen::Vector3d p_GO;
  std::array<double, kPoints> targets;  ///< Per point [m].
  double weight;
};

/// w * max(0, ratio * (|A - O| + r) + δ - L) and w * max(0, L - max_length): the length bounds
/// (r, δ the tracking tolerances of robust lengths, else 0).
struct TetherLengthResidual {
  double z_ground = 0.0;
  Eigen::Vector3d p_GO = Eigen::Vector3d::Zero();
  double min_slack_ratio = 1.005;
  double max_length = 18.95;
  double weight = 1.0;
  double uav_tolerance = 0.0;     ///< r [m].
  double length_tolerance = 0.0;  ///< δ [m].
  template <typename T>
  bool operator()(const T* ugv, const T* uav, const T* length, T* r) const {
    const Eigen::Matrix<T, 3, 1> p_WO = OutletOf(ugv, z_ground, p_GO);
    const Eigen::Matrix<T, 3, 1> p_WA(uav[0], uav[1], uav[2]);
    r[0] = Hinge(T(min_slack_ratio) * (SmoothNorm<T, 3>(p_WA - p_WO) + T(uav_tolerance)) +
                     T(length_tolerance) - length[0],
                 weight);
    r[1] = Hinge(length[0] - T(max_length), weight);
    return true;
  }
};

}  // namespace marsupial::planner
