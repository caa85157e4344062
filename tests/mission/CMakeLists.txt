foreach(name box3 goal_config map_config mission mission_io optimizer_config planner_config
             reference_queries robot_config scenario scenario_io sim_config start_config
             tether_config)
  marsupial_test(mission_${name}_test SOURCES ${name}_test.cpp DEPS marsupial::mission LABEL unit)
endforeach()

marsupial_test(mission_field_check_test SOURCES field_check_test.cpp DEPS marsupial::mission
               LABEL unit)
target_include_directories(mission_field_check_test PRIVATE ${PROJECT_SOURCE_DIR}/mission/src)
