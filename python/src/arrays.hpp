// Arrays between numpy and Eigen: (N, 3) points in, columns and matrices out, without Python loops.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <pybind11/numpy.h>

namespace marsupial::python {

namespace py = pybind11;

/// A C-contiguous float64 copy (or view) of any array-like.
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Rows of an (N, 3) array, or one row for a (3,) array. Throws InputError naming `name`
/// otherwise.
struct Points {
  DoubleArray array;
  std::size_t count = 0;
  Eigen::Vector3d operator[](std::size_t i) const {
    const double* p = array.data() + 3 * i;
    return {p[0], p[1], p[2]};
  }
};
Points ToPoints(const py::handle& value, const std::string& name);

/// A scalar or an (N,) array broadcast over `count` rows (count 1 takes any length).
struct Column {
  DoubleArray array;
  std::size_t count = 0;
  double operator[](std::size_t i) const { return array.data()[count == 1 ? 0 : i]; }
};
Column ToColumn(const py::handle& value, const std::string& name);

/// The common row count of broadcast inputs (1 broadcasts); throws InputError when they differ.
std::size_t BroadcastCount(const std::vector<std::pair<std::string, std::size_t>>& counts);

/// New float64 arrays of shape (n,), (n, k) and (n, k, m).
py::array_t<double> NewArray(std::size_t n);
py::array_t<double> NewArray(std::size_t n, std::size_t k);
py::array_t<double> NewArray(std::size_t n, std::size_t k, std::size_t m);

/// A numpy unicode array of `width` characters per item, filled from `names` (n items).
py::array NewStringArray(const std::vector<std::string_view>& names, std::size_t width);

/// `value` as InputError shows it: shortest round-trip digits.
std::string NumberText(double value);

/// The (n, 3) array of `points`.
py::array_t<double> ToArray(const std::vector<Eigen::Vector3d>& points);

}  // namespace marsupial::python
