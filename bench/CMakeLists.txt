find_package(benchmark REQUIRED)

# A Google Benchmark program; never registered as a test.
function(marsupial_bench name)
  cmake_parse_arguments(arg "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_DEPS} benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE MARSUPIAL_SHARED_DATA_DIR="${MARSUPIAL_SHARED_DATA_DIR}")
  marsupial_warnings(${name})
endfunction()

marsupial_bench(catenary_bench SOURCES catenary_bench.cpp DEPS marsupial::catenary)
marsupial_bench(maps_bench SOURCES maps_bench.cpp DEPS marsupial::maps)
marsupial_bench(exact_chain_bench SOURCES exact_chain_bench.cpp DEPS marsupial::sim marsupial::catenary)
marsupial_bench(sim_bench SOURCES sim_bench.cpp DEPS marsupial::sim marsupial::catenary)
marsupial_bench(planner_bench SOURCES planner_bench.cpp DEPS marsupial::planner)
