find_package(nlohmann_json REQUIRED)

marsupial_test(cli_catenary_command_test
  SOURCES catenary_command_test.cpp
  DEPS marsupial::catenary nlohmann_json::nlohmann_json
  LABEL unit)
add_dependencies(cli_catenary_command_test marsupial)

marsupial_test(cli_map_command_test
  SOURCES map_command_test.cpp
  DEPS marsupial::maps nlohmann_json::nlohmann_json
  LABEL unit)
add_dependencies(cli_map_command_test marsupial)

marsupial_test(cli_evaluate_command_test
  SOURCES evaluate_command_test.cpp
  DEPS marsupial::mission nlohmann_json::nlohmann_json
  LABEL unit)
add_dependencies(cli_evaluate_command_test marsupial)

marsupial_test(cli_simulate_command_test
  SOURCES simulate_command_test.cpp
  DEPS marsupial::mission nlohmann_json::nlohmann_json Eigen3::Eigen
  LABEL unit)
add_dependencies(cli_simulate_command_test marsupial)
target_include_directories(cli_simulate_command_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/pipeline)

marsupial_test(cli_run_command_test
  SOURCES run_command_test.cpp
  DEPS nlohmann_json::nlohmann_json
  LABEL unit)
add_dependencies(cli_run_command_test marsupial)
target_include_directories(cli_run_command_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/pipeline)

marsupial_test(cli_plan_command_test
  SOURCES plan_command_test.cpp
  DEPS marsupial::maps nlohmann_json::nlohmann_json
  LABEL unit)
add_dependencies(cli_plan_command_test marsupial)

marsupial_test(cli_verify_command_test
  SOURCES verify_command_test.cpp
  DEPS marsupial::maps marsupial::mission
  LABEL unit)
add_dependencies(cli_verify_command_test marsupial)

marsupial_test(cli_world_consistency_test
  SOURCES world_consistency_test.cpp
  DEPS marsupial::maps marsupial::mission nlohmann_json::nlohmann_json
  LABEL unit)
add_dependencies(cli_world_consistency_test marsupial)

marsupial_test(cli_bad_input_test
  SOURCES bad_input_test.cpp
  DEPS marsupial::maps marsupial::mission
  LABEL unit)
add_dependencies(cli_bad_input_test marsupial)
# GCC 12 reports std::regex's internal std::function as maybe uninitialised under the sanitizers.
target_compile_options(cli_bad_input_test PRIVATE
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)

# About 40 s: eight runs of the real binary, each signalled mid-work.
marsupial_test(cli_signal_test
  SOURCES signal_test.cpp
  DEPS marsupial::mission nlohmann_json::nlohmann_json Eigen3::Eigen
  LABEL long)
add_dependencies(cli_signal_test marsupial)
