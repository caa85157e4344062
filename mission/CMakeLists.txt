find_package(yaml-cpp REQUIRED)

marsupial_module(mission
  SOURCES
    src/atomic_file.cpp
    src/box.cpp
    src/eval_config.cpp
    src/field_check.cpp
    src/goal_config.cpp
    src/input_error.cpp
    src/map_config.cpp
    src/mission.cpp
    src/mission_io.cpp
    src/optimizer_config.cpp
    src/planner_config.cpp
    src/reference_queries.cpp
    src/robot_config.cpp
    src/scenario.cpp
    src/scenario_io.cpp
    src/sim_config.cpp
    src/start_config.cpp
    src/tether_config.cpp
    src/time_law.cpp
    src/watchdog_config.cpp
    src/yaml_document.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
