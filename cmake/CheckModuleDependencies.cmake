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
set(allowed_skills "common;scene;collision;motion")
set(allowed_project "common;pddl;scene;skills")
# Batch files reuse the project loader's YAML reader (core/scene detail) and
# the planner option table (core/project); runs are processes, not calls.
set(allowed_batch "common;scene;project")
set(allowed_tamp "common;pddl;validate;symbolic;grounding;scene;collision;motion;skills;project")
# The verifier checks refinement's results, so it shares none of its code:
# from core/skills only the two data headers (envelopes and skill
# specifications), and none of the functions they declare.
set(allowed_verify "common;pddl;validate;scene;collision;project;skills")

# Per-module header allow-lists: when allowed_headers_<module>_<target> is
# set, <module> may include only these headers of core/<target>.
set(allowed_headers_verify_skills "tasp/skills/envelope.hpp;tasp/skills/skill_spec.hpp")
# Per-module forbidden calls (regular expressions on source lines): the
# functions of modules a module may see the data of but must not run.
set(forbidden_calls_verify
    "(^|[^A-Za-z0-9_])(bindArguments|endEffectorName|kindName)[ \t]*\\("
    "(skills|tamp)::[a-z][A-Za-z0-9_]*[ \t]*\\("
    "using[ \t]+namespace[ \t]+(tasp::)?(skills|tamp)")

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
        elseif(DEFINED allowed_headers_${module}_${target}
               AND NOT header IN_LIST allowed_headers_${module}_${target})
          string(REPLACE ";" ", " list "${allowed_headers_${module}_${target}}")
          string(APPEND violations "${rel}: includes <${header}>: core/${module} may include only ${list} of core/${target}\n")
        endif()
      endif()
    endforeach()
    set(forbidden_lines "")
    foreach(pattern IN LISTS forbidden_calls_${module})
      file(STRINGS "${src}" calls REGEX "${pattern}")
      list(APPEND forbidden_lines ${calls})
    endforeach()
    list(REMOVE_DUPLICATES forbidden_lines)
    foreach(call IN LISTS forbidden_lines)
      string(STRIP "${call}" call)
      file(RELATIVE_PATH rel "${SOURCE_DIR}" "${src}")
      string(APPEND violations "${rel}: `${call}`: core/${module} calls no function of the modules whose data it reads\n")
    endforeach()
  endforeach()
endforeach()

# app/cli (`tasp`) is headless: no Qt header in its sources, and of
# widgets/report_plots (the Qt library it loads as a module for `tasp batch
# report`'s plots) only the Qt-free report_plots.hpp, so Qt starts in that
# command alone.
set(allowed_headers_cli_report_plots "tasp/report_plots/report_plots.hpp")
file(GLOB cli_sources "${SOURCE_DIR}/app/cli/*.hpp" "${SOURCE_DIR}/app/cli/*.cpp")
foreach(src IN LISTS cli_sources)
  file(STRINGS "${src}" includes REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]")
  file(RELATIVE_PATH rel "${SOURCE_DIR}" "${src}")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"].*$" "\\1" header "${line}")
    if(header MATCHES "${forbidden_third_party_in_core}")
      string(APPEND violations "${rel}: includes <${header}>: no Qt or OpenSceneGraph in app/cli\n")
    elseif(header MATCHES "^tasp/(report_plots|widgets)/"
           AND NOT header IN_LIST allowed_headers_cli_report_plots)
      string(APPEND violations "${rel}: includes <${header}>: app/cli may include only tasp/report_plots/report_plots.hpp of the Qt libraries\n")
    endif()
  endforeach()
endforeach()

if(violations)
  message(FATAL_ERROR "Module dependency check failed:\n${violations}")
endif()
