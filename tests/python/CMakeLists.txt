# The Python module's tests: pytest per file, and the hand-written stubs against the module.
set(python_env PYTHONPATH=${PROJECT_BINARY_DIR}/python PYTHONDONTWRITEBYTECODE=1)
foreach(file catenary world scenario plan simulate)
  add_test(NAME python_${file}_test
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/test_${file}.py
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(python_${file}_test PROPERTIES LABELS unit TIMEOUT 300
                                                      ENVIRONMENT "${python_env}")
endforeach()
set_tests_properties(python_plan_test python_simulate_test PROPERTIES LABELS long)

add_test(NAME python_stubtest_test
         COMMAND ${Python3_EXECUTABLE} -m mypy.stubtest marsupial --mypy-config-file
                 ${CMAKE_CURRENT_SOURCE_DIR}/mypy.ini
                 --allowlist ${CMAKE_CURRENT_SOURCE_DIR}/stubtest_allowlist.txt
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_stubtest_test PROPERTIES LABELS unit TIMEOUT 300
                                                     ENVIRONMENT "${python_env}")

# The example and these tests type-check against the stubs.
add_test(NAME python_mypy_test
         COMMAND ${Python3_EXECUTABLE} -m mypy --strict --config-file ${CMAKE_CURRENT_SOURCE_DIR}/mypy.ini
                 ${PROJECT_SOURCE_DIR}/examples/python/plan_fly_plot.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/conftest.py ${CMAKE_CURRENT_SOURCE_DIR}/test_catenary.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_world.py ${CMAKE_CURRENT_SOURCE_DIR}/test_scenario.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/test_plan.py ${CMAKE_CURRENT_SOURCE_DIR}/test_simulate.py
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_mypy_test PROPERTIES LABELS unit TIMEOUT 300
                     ENVIRONMENT "${python_env};MYPYPATH=${PROJECT_BINARY_DIR}/python")

# examples/python: plans, flies and plots a run; the figure must be written.
set(figure ${CMAKE_CURRENT_BINARY_DIR}/plan_fly_plot.png)
add_test(NAME python_example_test
         COMMAND sh -c "rm -f '${figure}' && '${Python3_EXECUTABLE}' \
'${PROJECT_SOURCE_DIR}/examples/python/plan_fly_plot.py' '${figure}' && test -s '${figure}'"
         WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set_tests_properties(python_example_test PROPERTIES LABELS long TIMEOUT 300
                                                    ENVIRONMENT "${python_env};MPLBACKEND=Agg")
