# Helpers shared by every module, test and benchmark.

# Warnings for one of marsupial's own targets.
function(marsupial_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(MARSUPIAL_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
endfunction()

# A module library marsupial::<name> with public headers under <name>/include.
function(marsupial_module name)
  cmake_parse_arguments(arg "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(marsupial_${name} ${arg_SOURCES})
  add_library(marsupial::${name} ALIAS marsupial_${name})
  # Position-independent wherever the Python module is built (every preset but asan and fuzz), so
  # that an extension module can link the static libraries.
  set_target_properties(marsupial_${name} PROPERTIES
    POSITION_INDEPENDENT_CODE ${MARSUPIAL_BUILD_PYTHON}
    EXPORT_NAME ${name})
  target_include_directories(marsupial_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(marsupial_${name} PUBLIC ${arg_PUBLIC_DEPS} PRIVATE ${arg_PRIVATE_DEPS})
  marsupial_warnings(marsupial_${name})
  install(TARGETS marsupial_${name} EXPORT marsupialTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
          COMPONENT development)
endfunction()

# GoogleTest's summary when some tests were skipped and none failed (a failure's list follows the
# skipped one): ctest then reports the test as skipped, not passed, and a failure stays a failure.
set(MARSUPIAL_GTEST_SKIPPED
    "\\[  SKIPPED \\] [0-9]+ tests?, listed below:\n(\\[  SKIPPED \\] [^\n]*\n)*$")

# A GoogleTest executable registered with ctest under the given label (unit or long).
function(marsupial_test name)
  cmake_parse_arguments(arg "" "LABEL;TIMEOUT" "SOURCES;DEPS" ${ARGN})
  if(NOT arg_LABEL)
    set(arg_LABEL unit)
  endif()
  if(NOT arg_TIMEOUT)
    set(arg_TIMEOUT 300)
  endif()
  add_executable(${name} ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE ${arg_DEPS} GTest::gtest GTest::gtest_main GTest::gmock)
  target_compile_definitions(${name}
    PRIVATE MARSUPIAL_SHARED_DATA_DIR="${MARSUPIAL_SHARED_DATA_DIR}"
            MARSUPIAL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
            MARSUPIAL_BINARY_DIR="${PROJECT_BINARY_DIR}")
  marsupial_warnings(${name})
  add_test(NAME ${name} COMMAND ${name})
  # A test that calls GTEST_SKIP (missing ../shared/data, a missing backend) is reported as
  # skipped, not passed.
  set_tests_properties(${name} PROPERTIES LABELS ${arg_LABEL} TIMEOUT ${arg_TIMEOUT}
                                          SKIP_REGULAR_EXPRESSION "${MARSUPIAL_GTEST_SKIPPED}")
endfunction()
