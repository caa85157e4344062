find_package(yaml-cpp REQUIRED)

marsupial_module(mission
  SOURCES
    src/atomic_file.cpp
    src/input_error.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS yaml-cpp)
