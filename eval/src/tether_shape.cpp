// Shape errors of recorded tethers against catenaries, with the exact and the paper's distances.
#include "marsupial/eval/tether_shape.hpp"

#include <algorithm>
#include <vector>

#include "marsupial/catenary/distance.hpp"
#include "marsupial/catenary/solver.hpp"

namespace marsupial::eval {

TetherShapeError MeasureTetherShape(std::span<const Eigen::Vector3d> hanging,
                                    const TetherShapeOptions& options) {
  TetherShapeError error;
  if (hanging.size() < 3) return error;
  for (std::size_t i = 1; i < hanging.size(); ++i)
    error.length += (hanging[i] - hanging[i - 1]).norm();
  if (!(error.length > 0.0)) return error;

  const Eigen::Vector3d& p_WA = hanging.front();
  const Eigen::Vector3d& p_WO = hanging.back();
  catenary::CatenaryProblem problem{.p_WO = p_WO,
                                    .p_WA = p_WA,
                                    .length = error.length,
                                    .weight_per_length = options.weight_per_length};
  if (options.ground_z && p_WO.z() >= *options.ground_z && p_WA.z() >= *options.ground_z) {
    problem.ground_z = options.ground_z;
  }
  const catenary::Catenary curve = catenary::SolveCatenary(problem);
  error.status = curve.status;
  error.valid = true;

  const std::span<const Eigen::Vector3d> interior = hanging.subspan(1, hanging.size() - 2);
  const CurveDeviation deviation = MeasureCurveDeviation(curve, interior);
  error.mean_perpendicular = deviation.mean;
  error.max_perpendicular = deviation.max;

  std::vector<Eigen::Vector3d> away_from_outlet;
  away_from_outlet.reserve(interior.size());
  for (const Eigen::Vector3d& p : interior) {
    if ((p - p_WO).norm() > options.outlet_exclusion) away_from_outlet.push_back(p);
  }
  error.nearest_sample = catenary::NearestSampleError(curve, away_from_outlet, options.samples);
  return error;
}

CurveDeviation MeasureCurveDeviation(const catenary::Catenary& curve,
                                     std::span<const Eigen::Vector3d> points) {
  CurveDeviation deviation;
  if (points.empty()) return deviation;
  double sum = 0.0;
  for (const Eigen::Vector3d& p : points) {
    const double d = catenary::ClosestPoint(curve, p).distance;
    sum += d;
    deviation.max = std::max(deviation.max, d);
  }
  deviation.mean = sum / static_cast<double>(points.size());
  return deviation;
}

}  // namespace marsupial::eval
