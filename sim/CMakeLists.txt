find_package(PkgConfig REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)

marsupial_module(sim
  SOURCES
    src/body_contact.cpp
    src/contact_geometry.cpp
    src/controllers.cpp
    src/exact/chain_contacts.cpp
    src/exact/contact_block_step.cpp
    src/exact/coulomb_block.cpp
    src/exact/exact_chain.cpp
    src/exact/exact_tether.cpp
    src/hanging_start.cpp
    src/live_command.cpp
    src/model.cpp
    src/ode_tether.cpp
    src/simulation.cpp
    src/tether_physics.cpp
    src/ugv_contact.cpp
    src/watchdogs.cpp
  PUBLIC_DEPS Eigen3::Eigen marsupial::catenary marsupial::mission marsupial::maps
  PRIVATE_DEPS PkgConfig::ODE fmt::fmt nlohmann_json::nlohmann_json)
