foreach(name atomic_file box eval_config goal_config input_error map_config mission mission_io
             optimizer_config planner_config reference_queries robot_config scenario scenario_io
             sim_config start_config tether_config time_law)
  marsupial_test(mission_${name}_test SOURCES ${name}_test.cpp DEPS marsupial::mission LABEL unit)
endforeach()

# Tests of the module's private helpers.
foreach(name field_check yaml_document)
  marsupial_test(mission_${name}_test SOURCES ${name}_test.cpp DEPS marsupial::mission LABEL unit)
  target_include_directories(mission_${name}_test PRIVATE ${PROJECT_SOURCE_DIR}/mission/src)
endforeach()
