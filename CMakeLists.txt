cmake_minimum_required(VERSION 3.22)
project(marsupial VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(marsupial_is_top_level OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(marsupial_is_top_level ON)
endif()
option(MARSUPIAL_BUILD_TESTS "Build the tests" ${marsupial_is_top_level})
option(MARSUPIAL_BUILD_BENCH "Build the benchmarks" ${marsupial_is_top_level})
option(MARSUPIAL_BUILD_EXAMPLES "Build the examples" ${marsupial_is_top_level})
option(MARSUPIAL_BUILD_PYTHON "Build the Python module (pybind11, Debian's /usr/bin/python3)"
       ${marsupial_is_top_level})
option(MARSUPIAL_WERROR "Treat warnings as errors" OFF)
option(MARSUPIAL_BUILD_FUZZ "Build the libFuzzer targets of the file readers (clang)" OFF)
set(MARSUPIAL_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")

find_program(MARSUPIAL_CCACHE ccache)
if(MARSUPIAL_CCACHE)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${MARSUPIAL_CCACHE})
endif()

if(MARSUPIAL_SANITIZE)
  add_compile_options(-fsanitize=${MARSUPIAL_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${MARSUPIAL_SANITIZE})
  # Eigen picks a different allocator under AddressSanitizer; matrices allocated inside the
  # uninstrumented libceres are then freed by the wrong one. glibc's malloc is aligned enough.
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()

if(MARSUPIAL_BUILD_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz targets link the fuzzer itself.
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

include(GNUInstallDirs)
include(cmake/marsupial.cmake)

get_filename_component(marsupial_default_data_dir ${PROJECT_SOURCE_DIR}/../shared/data ABSOLUTE)
set(MARSUPIAL_SHARED_DATA_DIR ${marsupial_default_data_dir} CACHE PATH
    "Evaluation data (maps, scenarios, missions); what needs it skips when absent")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)

# Modules, bottom to top: catenary, mission -> maps -> planner, sim -> eval -> pipeline -> campaign
# -> cli.
foreach(module catenary mission maps planner sim eval pipeline campaign cli)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()

if(MARSUPIAL_BUILD_PYTHON)
  add_subdirectory(python)
endif()
include(cmake/package.cmake)

if(MARSUPIAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MARSUPIAL_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(MARSUPIAL_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MARSUPIAL_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
