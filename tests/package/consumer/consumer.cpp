// A consumer of the installed package: hangs a tether and builds a simulator model on flat ground.
#include <cmath>
#include <iostream>

#include "marsupial/catenary/solver.hpp"
#include "marsupial/maps/world.hpp"
#include "marsupial/mission/scenario.hpp"
#include "marsupial/sim/model.hpp"

int main() {
  using namespace marsupial;  // NOLINT(google-build-using-namespace): a short program
  const catenary::Catenary c = catenary::SolveCatenary({.p_WO = Eigen::Vector3d(0.0, 0.0, 0.0),
                                                        .p_WA = Eigen::Vector3d(3.0, 0.0, 4.0),
                                                        .length = 6.0});
  Scenario scenario;
  scenario.Validate();
  const maps::World world =
      maps::MakeFlatWorld({.min = {-1.0, -1.0, 0.0}, .max = {1.0, 1.0, 1.0}}, 0.1);
  const sim::Model model = sim::MakeModel(scenario.robot, scenario.tether, scenario.sim, &world);
  std::cout << catenary::ToString(c.status) << " sag " << c.sag << " m, "
            << model.layout.element_lengths.size() << " tether elements, field distance "
            << world.field.Distance(Eigen::Vector3d(0.0, 0.0, 0.5)) << " m\n";
  return c.status == catenary::CatenaryStatus::kSlack && c.sag > 0.0 && std::isfinite(c.sag) ? 0
                                                                                             : 1;
}
