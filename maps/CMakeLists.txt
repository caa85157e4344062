find_package(octomap REQUIRED)
find_package(fcl REQUIRED)

marsupial_module(maps
  SOURCES
    src/builtin_worlds.cpp
    src/clearance.cpp
    src/distance_field.cpp
    src/drivable_ground.cpp
    src/occupancy_map.cpp
    src/octree_file.cpp
    src/ugv_body.cpp
    src/voxel_index.cpp
    src/without_ground.cpp
    src/world.cpp
  PUBLIC_DEPS Eigen3::Eigen marsupial::mission
  PRIVATE_DEPS octomap fcl)
