find_package(fcl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Qhull REQUIRED)

tasp_core_module(NAME collision
  SOURCES src/collision_world.cpp src/allowed_collisions.cpp src/convex_hull.cpp src/mesh_proxy.cpp
          src/bisection_order.cpp
  DEPENDS common scene
  PRIVATE_LIBS fcl Eigen3::Eigen Qhull::qhull_r)
