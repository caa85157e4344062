find_package(fmt REQUIRED)

# The stages of a run as library calls: the one world loader and Run (plan, simulate, evaluate).
marsupial_module(pipeline
  SOURCES
    src/builtin_scenario.cpp
    src/evaluate_run.cpp
    src/load_world.cpp
    src/run.cpp
  PUBLIC_DEPS marsupial::mission marsupial::maps marsupial::planner marsupial::sim marsupial::eval
  PRIVATE_DEPS fmt::fmt)
