# lynxstack::core: kinematics of the Lynx AL5D, the course world, the block
# randomiser and the referee. Depends on Eigen (public) and nlohmann-json
# (private, for the state-file reader).
add_library(lynxstack_core STATIC
  geometry.cc
  lynx_model.cc
  forward_kinematics.cc
  inverse_kinematics.cc
  cube_grasps.cc
  course_world.cc
  block_randomizer.cc
  referee.cc
  state_file.cc
  random_stream.cc
  version.cc
)
add_library(lynxstack::core ALIAS lynxstack_core)
set_target_properties(lynxstack_core PROPERTIES EXPORT_NAME core OUTPUT_NAME lynxstack_core)
target_include_directories(lynxstack_core PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lynxstack_core
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json $<BUILD_INTERFACE:lynxstack_warnings>)
target_compile_definitions(lynxstack_core PRIVATE
  LYNXSTACK_VERSION_STRING="${PROJECT_VERSION}")

install(TARGETS lynxstack_core EXPORT lynxstackTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
