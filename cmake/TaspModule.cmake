# tasp_core_module(NAME <module> SOURCES ... DEPENDS <modules> [PRIVATE_LIBS ...])
# Defines the static library tasp_<module>, its alias tasp::<module>, and the
# public include directory core/<module>/include (headers as <tasp/<module>/...>).
function(tasp_core_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;DEPENDS;PRIVATE_LIBS" ${ARGN})
  add_library(tasp_${M_NAME} STATIC ${M_SOURCES})
  add_library(tasp::${M_NAME} ALIAS tasp_${M_NAME})
  target_include_directories(tasp_${M_NAME} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(tasp_${M_NAME} PRIVATE tasp_build_flags ${M_PRIVATE_LIBS})
  foreach(dep IN LISTS M_DEPENDS)
    target_link_libraries(tasp_${M_NAME} PUBLIC tasp::${dep})
  endforeach()
  set_target_properties(tasp_${M_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
endfunction()
