find_package(Eigen3 REQUIRED NO_MODULE)
find_package(ompl REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization filesystem system)

tasp_core_module(NAME motion
  SOURCES src/joint_planner.cpp src/ik.cpp src/ik_kernel.cpp src/cartesian_path.cpp
          src/shortcut.cpp src/navigation.cpp src/navigation_grid.cpp
          src/navigation_distance.cpp src/navigation_search.cpp src/navigation_lattice.cpp
          src/navigation_verify.cpp src/timing.cpp
  DEPENDS common scene collision
  PRIVATE_LIBS Eigen3::Eigen ${OMPL_LIBRARIES} Boost::serialization Boost::filesystem Boost::system)
target_include_directories(tasp_motion SYSTEM PRIVATE ${OMPL_INCLUDE_DIRS})
