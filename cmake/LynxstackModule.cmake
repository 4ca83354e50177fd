# lynxstack_add_module(NAME <name> SOURCES <files...>
#                      [PUBLIC <targets...>] [PRIVATE <targets...>]
#                      [INSTALL_LINK <names...>])
# A static library lynxstack_<name>, alias lynxstack::<name>, exported and
# installed as lynxstack::<name>. PRIVATE dependencies are used only while
# building (they stay out of the public interface); INSTALL_LINK names what
# a consumer of the installed static library must link in their place.
function(lynxstack_add_module)
  cmake_parse_arguments(M "" "NAME" "SOURCES;PUBLIC;PRIVATE;INSTALL_LINK" ${ARGN})
  set(target lynxstack_${M_NAME})
  add_library(${target} STATIC ${M_SOURCES})
  add_library(lynxstack::${M_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${M_NAME} OUTPUT_NAME ${target})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(${target} PUBLIC ${M_PUBLIC})
  foreach(dep IN LISTS M_PRIVATE)
    target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:${dep}>)
  endforeach()
  target_link_libraries(${target} PRIVATE $<BUILD_INTERFACE:lynxstack_warnings>)
  foreach(lib IN LISTS M_INSTALL_LINK)
    target_link_libraries(${target} INTERFACE $<INSTALL_INTERFACE:${lib}>)
  endforeach()
  install(TARGETS ${target} EXPORT lynxstackTargets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
    INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
