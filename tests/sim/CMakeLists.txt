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

marsupial_test(sim_contact_geometry_test
  SOURCES contact_geometry_test.cpp
  DEPS marsupial::sim
  LABEL unit)
target_include_directories(sim_contact_geometry_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)

marsupial_test(sim_exact_tether_test
  SOURCES exact_tether_test.cpp chain_contacts_test.cpp coulomb_block_test.cpp
  DEPS marsupial::sim
  LABEL unit)
target_include_directories(sim_exact_tether_test
  PRIVATE ${PROJECT_SOURCE_DIR}/sim/src ${PROJECT_SOURCE_DIR}/bench)

marsupial_test(sim_hanging_start_test
  SOURCES hanging_start_test.cpp
  DEPS marsupial::sim
  LABEL unit)

marsupial_test(sim_simulation_test
  SOURCES simulation_test.cpp
  DEPS marsupial::sim marsupial::eval
  LABEL unit)

marsupial_test(sim_exact_multi_rate_test
  SOURCES exact_multi_rate_test.cpp
  DEPS marsupial::sim marsupial::catenary
  LABEL unit)

# The paper's scenarios and the theatre mission (needs ../shared/data): the `long` test flies
# shortened missions on the ode backend; the `acceptance` test flies them whole (about an hour of
# CPU): `ctest --preset dev -L acceptance`.
marsupial_test(sim_missions_test
  SOURCES missions_test.cpp
  DEPS marsupial::sim marsupial::eval
  LABEL long
  TIMEOUT 1200)
add_test(NAME sim_missions_full_test COMMAND sim_missions_test)
set_tests_properties(sim_missions_full_test PROPERTIES
  LABELS acceptance
  TIMEOUT 10800
  ENVIRONMENT MARSUPIAL_FULL_MISSIONS=1
  SKIP_REGULAR_EXPRESSION "${MARSUPIAL_GTEST_SKIPPED}")
# The same missions shortened on every backend, for the sanitizer build (label sanitize), in
# four parts that ctest can run side by side.
foreach(part IN ITEMS paper_ode paper_exact theatre_ode theatre_exact)
  string(REPLACE "_" ";" words "${part}")
  list(GET words 0 suite)
  list(GET words 1 backend)
  set(filter "PaperScenarios/*_${backend}")
  if(suite STREQUAL "theatre")
    set(filter "Theatre/*_${backend}")
  endif()
  add_test(NAME sim_missions_short_${part}_test
           COMMAND sim_missions_test --gtest_filter=${filter})
  set_tests_properties(sim_missions_short_${part}_test PROPERTIES
    LABELS sanitize
    TIMEOUT 3600
    ENVIRONMENT MARSUPIAL_SHORT_MISSIONS=1
    SKIP_REGULAR_EXPRESSION "${MARSUPIAL_GTEST_SKIPPED}")
endforeach()

marsupial_test(sim_watchdogs_test
  SOURCES watchdogs_test.cpp
  DEPS marsupial::sim
  LABEL unit)
target_include_directories(sim_watchdogs_test PRIVATE ${PROJECT_SOURCE_DIR}/sim/src)
