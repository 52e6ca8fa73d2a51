# tasp_core_module(NAME <module> SOURCES ... DEPENDS <modules> [PRIVATE_LIBS ...])
# Defines the static library tasp_<module>, its alias tasp::<module>, and the
# public include directory core/<module>/include (headers as <tasp/<module>/...>).
# The library and its headers are installed (component `dev`) and exported as
# tasp::<module> in the `taspTargets` export set (cmake/TaspInstall.cmake).
function(tasp_core_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;DEPENDS;PRIVATE_LIBS" ${ARGN})
  add_library(tasp_${M_NAME} STATIC ${M_SOURCES})
  add_library(tasp::${M_NAME} ALIAS tasp_${M_NAME})
  target_include_directories(tasp_${M_NAME} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  # The warning flags are ours alone: a static library's private links still
  # appear in its exported interface ($<LINK_ONLY:...>), so the flags target
  # is named for the build tree only and the installed package never needs it.
  target_link_libraries(tasp_${M_NAME} PRIVATE $<BUILD_INTERFACE:tasp_build_flags>
                        ${M_PRIVATE_LIBS})
  foreach(dep IN LISTS M_DEPENDS)
    target_link_libraries(tasp_${M_NAME} PUBLIC tasp::${dep})
  endforeach()
  set_target_properties(tasp_${M_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON
                        EXPORT_NAME ${M_NAME})
  install(TARGETS tasp_${M_NAME} EXPORT taspTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev)
endfunction()
