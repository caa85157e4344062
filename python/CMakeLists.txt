# The Python module `marsupial`: a package folder with the compiled core `_core` (pybind11) and
# hand-written type stubs, importable from ${CMAKE_CURRENT_BINARY_DIR} (PYTHONPATH) or an install.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python the module is built for")
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
find_package(yaml-cpp REQUIRED)

pybind11_add_module(marsupial_python MODULE
  src/arrays.cpp
  src/catenary_bindings.cpp
  src/module.cpp
  src/plan_bindings.cpp
  src/python_stop.cpp
  src/scenario_bindings.cpp
  src/simulate_bindings.cpp
  src/world_bindings.cpp)
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/marsupial)
set_target_properties(marsupial_python PROPERTIES OUTPUT_NAME _core
                                                  LIBRARY_OUTPUT_DIRECTORY ${package_dir})
target_link_libraries(marsupial_python PRIVATE marsupial::pipeline marsupial::eval marsupial::planner
                                               marsupial::sim marsupial::maps marsupial::mission
                                               marsupial::catenary yaml-cpp)
marsupial_warnings(marsupial_python)

# The pure-Python part and the stubs, copied beside the core at every build.
set(package_files __init__.py __init__.pyi catenary.py catenary.pyi py.typed)
set(copied "")
foreach(file ${package_files})
  add_custom_command(OUTPUT ${package_dir}/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/marsupial/${file}
                             ${package_dir}/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/marsupial/${file}
                     VERBATIM)
  list(APPEND copied ${package_dir}/${file})
endforeach()
add_custom_target(marsupial_python_files ALL DEPENDS ${copied})
add_dependencies(marsupial_python marsupial_python_files)

set(MARSUPIAL_PYTHON_INSTALL_DIR
    ${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where the Python package is installed, relative to the prefix")
install(TARGETS marsupial_python LIBRARY DESTINATION ${MARSUPIAL_PYTHON_INSTALL_DIR}/marsupial
        COMPONENT python)
foreach(file ${package_files})
  install(FILES ${CMAKE_CURRENT_SOURCE_DIR}/marsupial/${file}
          DESTINATION ${MARSUPIAL_PYTHON_INSTALL_DIR}/marsupial COMPONENT python)
endforeach()
