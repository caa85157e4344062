// marsupial.catenary.solve: SolveCatenary over arrays of problems.
#include <cmath>
#include <cstdint>
#include <string_view>
#include <vector>

#include <pybind11/pybind11.h>

#include "marsupial/catenary/curve.hpp"
#include "marsupial/catenary/solver.hpp"
#include "marsupial/mission/input_error.hpp"

#include "arrays.hpp"
#include "bindings.hpp"

namespace marsupial::python {
namespace {

/// The solved tethers of one call, one row per problem.
struct CatenarySolution {
  py::array_t<std::uint8_t> status_code;  ///< CatenaryStatus per row; names on request.
  py::array_t<double> a;
  py::array_t<double> sag;
  py::array_t<double> lowest_point;
  py::array_t<double> tension_outlet;
  py::array_t<double> tension_uav;
  py::array_t<double> horizontal_tension;
  py::array_t<double> lying_length;
  py::object points = py::none();
};

// Rows are checked before solving: SolveCatenary needs finite points, length > 0, weight > 0.
void CheckRow(const catenary::CatenaryProblem& problem, std::size_t i) {
  const bool lengths_ok = problem.length > 0.0 && std::isfinite(problem.length) &&
                          problem.weight_per_length > 0.0 &&
                          std::isfinite(problem.weight_per_length);
  if (problem.p_WO.allFinite() && problem.p_WA.allFinite() && lengths_ok) return;
  const std::string row = "[" + std::to_string(i) + "]";
  if (!problem.p_WO.allFinite()) throw InputError("p_from" + row, "", "must be finite");
  if (!problem.p_WA.allFinite()) throw InputError("p_to" + row, "", "must be finite");
  if (!(problem.length > 0.0 && std::isfinite(problem.length))) {
    throw InputError("length" + row, NumberText(problem.length), "must be finite and > 0");
  }
  throw InputError("weight" + row, NumberText(problem.weight_per_length), "must be finite and > 0");
}

CatenarySolution Solve(const py::object& p_from_in,
                       const py::object& p_to_in,
                       const py::object& length_in,
                       const py::object& weight_in,
                       const py::object& ground_in,
                       int samples) {
  if (samples == 1 || samples < 0) {
    throw InputError("samples", std::to_string(samples), "must be 0 (none) or >= 2");
  }
  const Points p_from = ToPoints(p_from_in, "p_from");
  const Points p_to = ToPoints(p_to_in, "p_to");
  const Column length = ToColumn(length_in, "length");
  const Column weight = ToColumn(weight_in, "weight");
  // No ground: NaN on every row.
  const Column ground =
      ToColumn(ground_in.is_none() ? py::object(py::float_(std::nan(""))) : ground_in, "ground");
  const std::size_t n = BroadcastCount({{"p_from", p_from.count},
                                        {"p_to", p_to.count},
                                        {"length", length.count},
                                        {"weight", weight.count},
                                        {"ground", ground.count}});
  CatenarySolution out;
  out.a = NewArray(n);
  out.sag = NewArray(n);
  out.lowest_point = NewArray(n, 3);
  out.tension_outlet = NewArray(n);
  out.tension_uav = NewArray(n);
  out.horizontal_tension = NewArray(n);
  out.lying_length = NewArray(n);
  py::array_t<double> points =
      samples > 0 ? NewArray(n, static_cast<std::size_t>(samples), 3) : py::array_t<double>();
  out.status_code = py::array_t<std::uint8_t>({static_cast<py::ssize_t>(n)});
  std::uint8_t* status = out.status_code.mutable_data();
  double* a = out.a.mutable_data();
  double* sag = out.sag.mutable_data();
  double* lowest = out.lowest_point.mutable_data();
  double* t_o = out.tension_outlet.mutable_data();
  double* t_a = out.tension_uav.mutable_data();
  double* h = out.horizontal_tension.mutable_data();
  double* lying = out.lying_length.mutable_data();
  double* sampled = samples > 0 ? points.mutable_data() : nullptr;
  {
    py::gil_scoped_release release;
    for (std::size_t i = 0; i < n; ++i) {
      catenary::CatenaryProblem problem{.p_WO = p_from[p_from.count == 1 ? 0 : i],
                                        .p_WA = p_to[p_to.count == 1 ? 0 : i],
                                        .length = length[i],
                                        .weight_per_length = weight[i]};
      CheckRow(problem, i);
      if (!std::isnan(ground[i])) problem.ground_z = ground[i];
      const catenary::Catenary c = catenary::SolveCatenary(problem);
      status[i] = static_cast<std::uint8_t>(c.status);
      a[i] = c.a;
      sag[i] = c.sag;
      lowest[3 * i] = c.lowest_point.x();
      lowest[3 * i + 1] = c.lowest_point.y();
      lowest[3 * i + 2] = c.lowest_point.z();
      t_o[i] = c.tension_O;
      t_a[i] = c.tension_A;
      h[i] = c.horizontal_tension;
      lying[i] = c.lying_length;
      if (sampled != nullptr) {
        const std::vector<Eigen::Vector3d> along = catenary::SamplePoints(c, samples);
        for (const Eigen::Vector3d& p : along) {
          sampled[0] = p.x();
          sampled[1] = p.y();
          sampled[2] = p.z();
          sampled += 3;
        }
      }
    }
  }
  if (samples > 0) out.points = points;
  return out;
}

// The status names of the rows, as a numpy str array.
py::array StatusNames(const CatenarySolution& solution) {
  const std::uint8_t* code = solution.status_code.data();
  std::vector<std::string_view> names(static_cast<std::size_t>(solution.status_code.size()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    names[i] = catenary::ToString(static_cast<catenary::CatenaryStatus>(code[i]));
  }
  return NewStringArray(names, 14);
}

}  // namespace

void BindCatenary(py::module_& m) {
  py::module_ c = m.def_submodule("catenary", "The analytic catenary, vectorised over problems.");
  py::class_<CatenarySolution>(
      c, "Solution", "Solved tethers, one row per problem; lengths [m], tensions [N].")
      .def_property_readonly(
          "status", &StatusNames, "(N,) str: 'slack', 'taut', 'vertical' or 'touches_ground'.")
      .def_readonly("a",
                    &CatenarySolution::a,
                    "(N,) catenary parameter H / w [m]; inf when taut, 0 when vertical.")
      .def_readonly("sag", &CatenarySolution::sag, "(N,) largest drop below the chord O-A [m].")
      .def_readonly("lowest_point",
                    &CatenarySolution::lowest_point,
                    "(N, 3) lowest point of the tether, world frame [m].")
      .def_readonly("tension_outlet",
                    &CatenarySolution::tension_outlet,
                    "(N,) tension at the winch outlet O [N]; inf when taut.")
      .def_readonly("tension_uav",
                    &CatenarySolution::tension_uav,
                    "(N,) tension at the UAV attachment A [N]; inf when taut.")
      .def_readonly("horizontal_tension",
                    &CatenarySolution::horizontal_tension,
                    "(N,) horizontal tension H = w a [N]; inf when taut.")
      .def_readonly(
          "lying_length", &CatenarySolution::lying_length, "(N,) length lying on the ground [m].")
      .def_readonly("points",
                    &CatenarySolution::points,
                    "(N, samples, 3) points evenly spaced in arclength from O to A [m], or None.");
  c.def("solve",
        &Solve,
        py::arg("p_from"),
        py::arg("p_to"),
        py::arg("length"),
        py::kw_only(),
        py::arg("weight") = 0.654,
        py::arg("ground") = py::none(),
        py::arg("samples") = 0,
        "Solves the tethers hanging from p_from (winch outlet O) to p_to (UAV attachment A).\n\n"
        "p_from, p_to: (N, 3) or (3,) points [m], world frame, z up. length: tether length [m], a\n"
        "number or (N,). weight: weight per length [N/m], a number or (N,). ground: height of\n"
        "flat frictionless ground [m] the tether may lie on, a number or (N,) (NaN: none), or\n"
        "None. samples: 0, or >= 2 points per tether in Solution.points. Rows of one broadcast\n"
        "over the others. Raises InputError for a bad shape or value.");
}

}  // namespace marsupial::python
