find_package(fcl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)

tasp_core_module(NAME collision
  SOURCES src/collision_world.cpp src/allowed_collisions.cpp
  DEPENDS common scene
  PRIVATE_LIBS fcl Eigen3::Eigen)
