find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(fmt REQUIRED)

# The subcommands as a library, so tests can call them in-process.
marsupial_module(cli
  SOURCES
    src/campaign_command.cpp
    src/catenary_command.cpp
    src/command.cpp
    src/evaluate_command.cpp
    src/map_command.cpp
    src/plan_command.cpp
    src/run_command.cpp
    src/sim_flags.cpp
    src/simulate_command.cpp
    src/verify_command.cpp
  PUBLIC_DEPS CLI11::CLI11 marsupial::mission marsupial::catenary marsupial::maps marsupial::sim
    marsupial::planner marsupial::eval marsupial::pipeline
    marsupial::campaign
  PRIVATE_DEPS nlohmann_json::nlohmann_json fmt::fmt)

add_executable(marsupial src/main.cpp)
target_compile_definitions(marsupial PRIVATE MARSUPIAL_VERSION="${PROJECT_VERSION}")
target_link_libraries(marsupial PRIVATE marsupial::cli)
marsupial_warnings(marsupial)
