marsupial_test(planner_tether_search_test SOURCES tether_search_test.cpp DEPS marsupial::planner
               LABEL unit)

marsupial_test(planner_sampling_search_test SOURCES sampling_search_test.cpp
               DEPS marsupial::planner LABEL unit)
target_include_directories(planner_sampling_search_test PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

find_package(Ceres REQUIRED)
marsupial_test(planner_cost_functors_test SOURCES cost_functors_test.cpp
               DEPS marsupial::planner Ceres::ceres LABEL unit)
target_include_directories(planner_cost_functors_test PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

marsupial_test(planner_trajectory_optimizer_test SOURCES trajectory_optimizer_test.cpp
               DEPS marsupial::planner LABEL unit)
target_include_directories(planner_trajectory_optimizer_test PRIVATE
                           ${PROJECT_SOURCE_DIR}/planner/src)

marsupial_test(planner_plan_test SOURCES plan_test.cpp DEPS marsupial::planner LABEL unit)

# Runs the marsupial executable three times; also in the sanitizer build (label sanitize).
marsupial_test(planner_determinism_test
  SOURCES determinism_test.cpp
  DEPS marsupial::planner marsupial::pipeline marsupial::eval
  LABEL long)
set_tests_properties(planner_determinism_test PROPERTIES LABELS "long;sanitize")
if(TARGET marsupial)
  add_dependencies(planner_determinism_test marsupial)
endif()


marsupial_test(planner_verify_test SOURCES verify_test.cpp DEPS marsupial::planner LABEL unit)

marsupial_test(planner_feasibility_test SOURCES feasibility_test.cpp DEPS marsupial::planner
               LABEL unit)

marsupial_test(planner_law_timing_test SOURCES law_timing_test.cpp DEPS marsupial::planner
               LABEL unit)
target_include_directories(planner_law_timing_test PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

marsupial_test(planner_robust_tether_test SOURCES robust_tether_test.cpp DEPS marsupial::planner
               LABEL unit)

marsupial_test(planner_tether_load_test SOURCES tether_load_test.cpp
               DEPS marsupial::planner marsupial::sim LABEL unit)

# Plans four queries of the shared data twice (robust lengths on and off) and sweeps them.
marsupial_test(planner_robust_tether_sweep_test SOURCES robust_tether_sweep_test.cpp
               DEPS marsupial::planner marsupial::pipeline LABEL long)

marsupial_test(planner_length_repair_test SOURCES length_repair_test.cpp DEPS marsupial::planner
               LABEL unit)
target_include_directories(planner_length_repair_test PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)

marsupial_test(planner_corner_stops_test SOURCES corner_stops_test.cpp DEPS marsupial::planner
               LABEL unit)
target_include_directories(planner_corner_stops_test PRIVATE ${PROJECT_SOURCE_DIR}/planner/src)
