marsupial_module(catenary
  SOURCES
    src/curve.cpp
    src/distance.cpp
    src/solver.cpp
  PUBLIC_DEPS Eigen3::Eigen)
