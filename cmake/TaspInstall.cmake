# Installation and packaging (issue 6).
#
#   component runtime -> tasp-studio_<v>-1_<arch>.deb: tasp, tasp-studio,
#     tasp-example-skill, the shipped projects with their robot models and
#     licences (share/tasp-studio/projects), desktop entry, icon, MIME type,
#     man pages, copyright and changelog.
#   component dev -> tasp-dev_<v>-1_<arch>.deb: the core's static libraries,
#     headers and CMake package (find_package(tasp) -> tasp::<module>).
#
#   cmake -B build/package -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr
#   cmake --build build/package && (cd build/package && cpack -G DEB)
# (tests/packaging/run.sh does this and tests what it built.)
include(CMakePackageConfigHelpers)

set(TASP_PACKAGE_MAINTAINER
    "TASP Studio maintainers <maintainers@users.noreply.project.example>"
    CACHE STRING "Maintainer of the .deb packages (Name <address>)")
set(TASP_SHARE_DIR ${CMAKE_INSTALL_DATADIR}/tasp-studio)
set(TASP_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/tasp)
set(TASP_PACKAGING_OUT ${CMAKE_BINARY_DIR}/packaging)

# --- the CMake package ------------------------------------------------------
install(EXPORT taspTargets NAMESPACE tasp:: DESTINATION ${TASP_CMAKE_DIR} COMPONENT dev)
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/taspConfig.cmake.in
  ${TASP_PACKAGING_OUT}/taspConfig.cmake
  INSTALL_DESTINATION ${TASP_CMAKE_DIR}
  PATH_VARS TASP_SHARE_DIR)
# 0.x: a new minor version may change the API.
write_basic_package_version_file(${TASP_PACKAGING_OUT}/taspConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${TASP_PACKAGING_OUT}/taspConfig.cmake ${TASP_PACKAGING_OUT}/taspConfigVersion.cmake
        DESTINATION ${TASP_CMAKE_DIR} COMPONENT dev)

# --- shipped projects (their scenes name package://tasp_models/...: the
# models folder is a package, found next to the installed programs) --------
install(DIRECTORY ${CMAKE_SOURCE_DIR}/projects/ DESTINATION ${TASP_SHARE_DIR}/projects
        COMPONENT runtime)

# --- desktop integration ----------------------------------------------------
install(FILES ${CMAKE_SOURCE_DIR}/packaging/tasp-studio.desktop
        DESTINATION ${CMAKE_INSTALL_DATADIR}/applications COMPONENT runtime)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/tasp-studio.svg
        DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps COMPONENT runtime)
install(FILES ${CMAKE_SOURCE_DIR}/packaging/tasp-studio-mime.xml
        DESTINATION ${CMAKE_INSTALL_DATADIR}/mime/packages RENAME tasp-studio.xml
        COMPONENT runtime)

# --- man pages and the Debian changelog (version filled in), compressed as Debian wants (gzip -9n)
find_program(GZIP_PROGRAM gzip REQUIRED)
set(TASP_CHANGELOG_DATE "Sun, 13 Dec 2026 09:30:00 +0000")  # of the entry in changelog.Debian.in
configure_file(${CMAKE_SOURCE_DIR}/packaging/changelog.Debian.in
               ${TASP_PACKAGING_OUT}/changelog.Debian @ONLY)
foreach(page IN ITEMS tasp.1 tasp-studio.1 tasp-example-skill.1)
  configure_file(${CMAKE_SOURCE_DIR}/packaging/${page} ${TASP_PACKAGING_OUT}/${page} @ONLY)
endforeach()
set(TASP_GZ_FILES)
foreach(name IN ITEMS tasp.1 tasp-studio.1 tasp-example-skill.1 changelog.Debian)
  set(src ${TASP_PACKAGING_OUT}/${name})
  add_custom_command(OUTPUT ${TASP_PACKAGING_OUT}/${name}.gz
    COMMAND sh -c "\"$0\" -9n < \"$1\" > \"$2\"" ${GZIP_PROGRAM} ${src}
            ${TASP_PACKAGING_OUT}/${name}.gz
    DEPENDS ${src}
    COMMENT "gzip -9n ${name}"
    VERBATIM)
  list(APPEND TASP_GZ_FILES ${TASP_PACKAGING_OUT}/${name}.gz)
endforeach()
add_custom_target(tasp_packaging_files ALL DEPENDS ${TASP_GZ_FILES})
install(FILES ${TASP_PACKAGING_OUT}/tasp.1.gz ${TASP_PACKAGING_OUT}/tasp-studio.1.gz
              ${TASP_PACKAGING_OUT}/tasp-example-skill.1.gz
        DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)

# --- copyright: ours, then every bundled model's licence text verbatim -------
file(READ ${CMAKE_SOURCE_DIR}/packaging/copyright TASP_COPYRIGHT)
file(GLOB_RECURSE TASP_MODEL_LICENCES RELATIVE ${CMAKE_SOURCE_DIR}/projects/models
     ${CMAKE_SOURCE_DIR}/projects/models/*LICENSE*
     ${CMAKE_SOURCE_DIR}/projects/models/*license.txt)
list(APPEND TASP_MODEL_LICENCES furniture/drake_cupboard/SOURCE.txt)  # Drake's text is in it
list(SORT TASP_MODEL_LICENCES)
foreach(rel IN LISTS TASP_MODEL_LICENCES)
  if(rel STREQUAL "franka_panda/panda_description/LICENSE" OR
     rel STREQUAL "ros/panda_description/LICENSE")
    continue()  # Apache-2.0: /usr/share/common-licenses/Apache-2.0 (named in the header)
  endif()
  file(READ ${CMAKE_SOURCE_DIR}/projects/models/${rel} text)
  string(APPEND TASP_COPYRIGHT
         "\n\n==== /usr/${TASP_SHARE_DIR}/projects/models/${rel} ====\n\n${text}")
endforeach()
file(WRITE ${TASP_PACKAGING_OUT}/copyright "${TASP_COPYRIGHT}")
foreach(pkg IN ITEMS tasp-studio tasp-dev)
  if(pkg STREQUAL "tasp-studio")
    set(component runtime)
  else()
    set(component dev)
  endif()
  install(FILES ${TASP_PACKAGING_OUT}/copyright ${TASP_PACKAGING_OUT}/changelog.Debian.gz
          DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/${pkg} COMPONENT ${component})
endforeach()

# --- CPack: two .deb files ----------------------------------------------------
set(CPACK_PACKAGE_NAME tasp-studio)
set(CPACK_PACKAGE_VENDOR "TASP Studio maintainers")
set(CPACK_PACKAGE_CONTACT "${TASP_PACKAGE_MAINTAINER}")
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEB_COMPONENT_INSTALL ON)
set(CPACK_COMPONENTS_ALL runtime dev)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_RELEASE 1)
set(CPACK_DEBIAN_PACKAGE_MAINTAINER "${TASP_PACKAGE_MAINTAINER}")
set(CPACK_DEBIAN_PACKAGE_PRIORITY optional)

# The component descriptions below start with their synopsis line; CPack
# indents the rest and turns empty lines into " .". CPACK_PACKAGE_DESCRIPTION_SUMMARY
# stays unset, or CPack would put it in front as a second synopsis.
set(CPACK_DEBIAN_RUNTIME_PACKAGE_NAME tasp-studio)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SECTION science)
# Library dependencies are computed by dpkg-shlibdeps from the binaries.
# Named by hand: only what the binaries load at run time without linking it
# (Qt's platform plugins, libqt6gui6 merely recommends them).
set(CPACK_DEBIAN_RUNTIME_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_RUNTIME_PACKAGE_DEPENDS "qt6-qpa-plugins")
set(CPACK_COMPONENT_RUNTIME_DESCRIPTION
"task and skill planning for robots (studio and command line)
TASP Studio plans robot tasks hierarchically with black-box skills (Task
and Skill Planning): a PDDL task plan is refined action by action into
motions and skills on real robot models; obstructions found in failed
refinements become facts, and the task is solved again with them.

This package holds the desktop studio (tasp-studio), the command-line
planner (tasp), an example external skill, and the shipped projects with
their robot models under /usr/share/tasp-studio/projects.")

set(CPACK_DEBIAN_DEV_PACKAGE_NAME tasp-dev)
set(CPACK_DEBIAN_DEV_PACKAGE_SECTION libdevel)
# The static libraries need these at link time (find_dependency in
# taspConfig.cmake); no tool can compute them from binaries.
set(CPACK_DEBIAN_DEV_PACKAGE_DEPENDS
    "cmake (>= 3.25), pkgconf | pkg-config, libyaml-cpp-dev, nlohmann-json3-dev, liburdfdom-dev, libtinyxml2-dev, libassimp-dev, libeigen3-dev, libfcl-dev, libccd-dev, libqhull-dev, libompl-dev, libboost-serialization-dev, libboost-filesystem-dev, libboost-system-dev")
set(CPACK_COMPONENT_DEV_DESCRIPTION
"task and skill planning for robots (C++ libraries and headers)
TASP Studio plans robot tasks hierarchically with black-box skills (Task
and Skill Planning).

This package holds the planner core as static libraries with their headers
and a CMake package: find_package(tasp) gives the tasp:: targets
(tasp::tamp for the whole planner). The shipped projects are in the
tasp-studio package.")
include(CPack)
