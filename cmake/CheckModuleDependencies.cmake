# Checks that each core module includes only the modules it may depend on.
cmake_minimum_required(VERSION 3.25)
# The table mirrors docs/ARCHITECTURE.md; keep both in step. Run as
#   cmake -DSOURCE_DIR=<repo> -P cmake/CheckModuleDependencies.cmake
# Exit status is non-zero (and the build fails) on any violation.

set(allowed_common "")
set(allowed_pddl "common")
set(allowed_validate "common;pddl")
set(allowed_symbolic "common")
set(allowed_grounding "common;pddl;symbolic")
set(allowed_scene "common")
set(allowed_collision "common;scene")
set(allowed_motion "common;scene;collision")

set(forbidden_third_party_in_core "^(Q[A-Za-z]+|QtCore|QtGui|QtWidgets|osg[A-Za-z]*)(/|>|$)")
# Heavy or third-party headers stay out of public headers (include/ outside
# detail/), so users of a module neither compile them nor see their types.
set(forbidden_in_public_headers "^(Eigen|fcl|ompl|assimp|urdf_[a-z]+|tinyxml2|yaml-cpp|nlohmann|boost)(/|\\.h|>|$)")

file(GLOB module_dirs LIST_DIRECTORIES true "${SOURCE_DIR}/core/*")
set(violations "")
foreach(dir IN LISTS module_dirs)
  if(NOT IS_DIRECTORY "${dir}")
    continue()
  endif()
  get_filename_component(module "${dir}" NAME)
  if(NOT DEFINED allowed_${module})
    string(APPEND violations "core/${module}: module is not in the dependency table of cmake/CheckModuleDependencies.cmake\n")
    continue()
  endif()
  file(GLOB_RECURSE sources "${dir}/*.hpp" "${dir}/*.cpp" "${dir}/*.h")
  foreach(src IN LISTS sources)
    file(STRINGS "${src}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
    foreach(line IN LISTS includes)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*$" "\\1" header "${line}")
      file(RELATIVE_PATH rel "${SOURCE_DIR}" "${src}")
      if(header MATCHES "${forbidden_third_party_in_core}")
        string(APPEND violations "${rel}: includes <${header}>: no Qt or OpenSceneGraph under core/\n")
      endif()
      if(rel MATCHES "^core/[a-z_]+/include/" AND NOT rel MATCHES "/detail/"
         AND header MATCHES "${forbidden_in_public_headers}")
        string(APPEND violations "${rel}: includes <${header}>: third-party headers stay out of public headers\n")
      endif()
      if(header MATCHES "^tasp/([a-z_]+)/")
        set(target "${CMAKE_MATCH_1}")
        if(NOT target STREQUAL module AND NOT target IN_LIST allowed_${module})
          string(APPEND violations "${rel}: includes <${header}>: core/${module} may not depend on core/${target}\n")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "Module dependency check failed:\n${violations}")
endif()
