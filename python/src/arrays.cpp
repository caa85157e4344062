// Arrays between numpy and Eigen.
#include "arrays.hpp"

#include <algorithm>
#include <iomanip>
#include <sstream>

#include "marsupial/mission/input_error.hpp"

namespace marsupial::python {
namespace {

std::string ShapeText(const py::array& array) {
  std::string text = "(";
  for (py::ssize_t d = 0; d < array.ndim(); ++d) {
    text += (d > 0 ? ", " : "") + std::to_string(array.shape(d));
  }
  return text + (array.ndim() == 1 ? ",)" : ")");
}

}  // namespace

Points ToPoints(const py::handle& value, const std::string& name) {
  Points points{DoubleArray::ensure(value), 0};
  if (!points.array) {
    PyErr_Clear();
    throw InputError(name, "", "must be an array of numbers");
  }
  const py::array& a = points.array;
  if (a.ndim() == 1 && a.shape(0) == 3) {
    points.count = 1;
  } else if (a.ndim() == 2 && a.shape(1) == 3) {
    points.count = static_cast<std::size_t>(a.shape(0));
  } else {
    throw InputError(name, "shape " + ShapeText(a), "must be (N, 3) or (3,)");
  }
  return points;
}

Column ToColumn(const py::handle& value, const std::string& name) {
  Column column{DoubleArray::ensure(value), 0};
  if (!column.array) {
    PyErr_Clear();
    throw InputError(name, "", "must be a number or an array of numbers");
  }
  const py::array& a = column.array;
  if (a.ndim() == 0) {
    column.count = 1;
  } else if (a.ndim() == 1) {
    column.count = static_cast<std::size_t>(a.shape(0));
  } else {
    throw InputError(name, "shape " + ShapeText(a), "must be a number or (N,)");
  }
  return column;
}

std::size_t BroadcastCount(const std::vector<std::pair<std::string, std::size_t>>& counts) {
  std::size_t n = 1;
  std::string first;
  for (const auto& [name, count] : counts) {
    if (count == 1) continue;
    if (n == 1) {
      n = count;
      first = name;
    } else if (count != n) {
      throw InputError(name,
                       std::to_string(count) + " rows",
                       "must match " + first + " (" + std::to_string(n) + " rows) or be 1");
    }
  }
  return n;
}

py::array_t<double> NewArray(std::size_t n) {
  return py::array_t<double>({static_cast<py::ssize_t>(n)});
}
py::array_t<double> NewArray(std::size_t n, std::size_t k) {
  return py::array_t<double>({static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(k)});
}
py::array_t<double> NewArray(std::size_t n, std::size_t k, std::size_t m) {
  return py::array_t<double>(
      {static_cast<py::ssize_t>(n), static_cast<py::ssize_t>(k), static_cast<py::ssize_t>(m)});
}

py::array NewStringArray(const std::vector<std::string_view>& names, std::size_t width) {
  py::array out(py::dtype("<U" + std::to_string(width)),
                py::array::ShapeContainer{static_cast<py::ssize_t>(names.size())});
  auto* chars = static_cast<char32_t*>(out.mutable_data());
  std::fill(chars, chars + names.size() * width, U'\0');
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string_view name = names[i];
    for (std::size_t c = 0; c < std::min(width, name.size()); ++c) {
      chars[i * width + c] = static_cast<unsigned char>(name[c]);
    }
  }
  return out;
}

std::string NumberText(double value) {
  std::ostringstream text;
  text << std::setprecision(17) << value;
  const std::string full = text.str();
  std::ostringstream shortest;
  shortest << std::setprecision(15) << value;
  return std::stod(shortest.str()) == value ? shortest.str() : full;
}

py::array_t<double> ToArray(const std::vector<Eigen::Vector3d>& points) {
  py::array_t<double> out = NewArray(points.size(), 3);
  double* p = out.mutable_data();
  for (const Eigen::Vector3d& point : points) {
    p[0] = point.x();
    p[1] = point.y();
    p[2] = point.z();
    p += 3;
  }
  return out;
}

}  // namespace marsupial::python
