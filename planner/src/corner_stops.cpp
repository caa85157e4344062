#include "corner_stops.hpp"

namespace marsupial::planner {

Trajectory StopAtCorners(const Trajectory& path,
                         const std::vector<std::size_t>& corners,
                         double dwell_s) {
  Trajectory out;
  out.points.reserve(path.points.size() + corners.size());
  out.dt.reserve(path.dt.size() + corners.size());
  std::size_t next = 0;
  for (std::size_t i = 0; i < path.points.size(); ++i) {
    if (i > 0) out.dt.push_back(path.dt[i - 1]);
    out.points.push_back(path.points[i]);
    if (next < corners.size() && corners[next] == i) {
      ++next;
      if (i == 0 || i + 1 == path.points.size()) continue;
      out.points.push_back(path.points[i]);
      out.dt.push_back(dwell_s);
    }
  }
  return out;
}

}  // namespace marsupial::planner
