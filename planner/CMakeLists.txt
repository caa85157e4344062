find_package(ompl REQUIRED)
find_package(Ceres REQUIRED)

# OMPL and Ceres stay inside src/: the public headers speak Eigen and marsupial types only.
marsupial_module(planner
  SOURCES
    src/corner_stops.cpp
    src/drivable_field.cpp
    src/feasibility.cpp
    src/field_bounds.cpp
    src/law_timing.cpp
    src/length_repair.cpp
    src/plan.cpp
    src/robust_tether.cpp
    src/sampling_search.cpp
    src/tether_load.cpp
    src/tether_search.cpp
    src/trajectory_optimizer.cpp
    src/verify.cpp
  PUBLIC_DEPS marsupial::maps marsupial::catenary marsupial::mission
  PRIVATE_DEPS ${OMPL_LIBRARIES} Ceres::ceres)
target_include_directories(marsupial_planner SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
