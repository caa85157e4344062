find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)

marsupial_test(sim_ode_tether_test
  SOURCES ode_tether_test.cpp
  DEPS marsupial::sim PkgConfig::ODE
  LABEL unit)
target_include_directories(sim_ode_tether_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)

marsupial_test(sim_exact_chain_test
  SOURCES exact_chain_test.cpp
  DEPS marsupial::sim PkgConfig::ODE
  LABEL unit)

marsupial_test(sim_simulation_test
  SOURCES simulation_test.cpp
  DEPS marsupial::sim
  LABEL unit)

# Whole missions of the paper and the theatre (needs ../shared/data; minutes of CPU):
# `ctest --preset dev -L acceptance`.
marsupial_test(sim_missions_test
  SOURCES missions_test.cpp
  DEPS marsupial::sim
  LABEL acceptance
  TIMEOUT 3000)
