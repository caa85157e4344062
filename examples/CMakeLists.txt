# Numbered examples, one idea each; .ci/run runs every one of them.
function(marsupial_example name)
  cmake_parse_arguments(arg "" "" "DEPS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${arg_DEPS})
  marsupial_warnings(${name})
endfunction()

marsupial_example(01_hang_tether DEPS marsupial::catenary)
marsupial_example(03_read_mission DEPS marsupial::mission)
target_compile_definitions(03_read_mission PRIVATE MARSUPIAL_SHARED_DATA_DIR="${MARSUPIAL_SHARED_DATA_DIR}")
marsupial_example(02_map_distance DEPS marsupial::maps marsupial::catenary)
marsupial_example(06_evaluate_run DEPS marsupial::eval)
marsupial_example(04_simulate_mission DEPS marsupial::sim)
