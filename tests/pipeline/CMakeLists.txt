marsupial_test(pipeline_load_world_test SOURCES load_world_test.cpp DEPS marsupial::pipeline)
marsupial_test(pipeline_builtin_scenario_test
  SOURCES builtin_scenario_test.cpp
  DEPS marsupial::pipeline)
marsupial_test(pipeline_run_test SOURCES run_test.cpp DEPS marsupial::pipeline LABEL unit)
