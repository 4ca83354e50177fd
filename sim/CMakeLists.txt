# lynxstack::sim: the course world in Bullet. The only module that includes
# Bullet, linked privately in double precision (bullet-float64; CMake's
# FindBullet would silently give the float build, DESIGN.md).
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_F64 REQUIRED IMPORTED_TARGET bullet-float64)

add_library(lynxstack_sim STATIC
  sim_config.cc
  joint_controller.cc
  camera.cc
  lynx_multibody.cc
  course_sim.cc
  recorders.cc
  arm_controller.cc
)
add_library(lynxstack::sim ALIAS lynxstack_sim)
set_target_properties(lynxstack_sim PROPERTIES EXPORT_NAME sim OUTPUT_NAME lynxstack_sim)
target_include_directories(lynxstack_sim PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lynxstack_sim
  PUBLIC lynxstack::core
  PRIVATE $<BUILD_INTERFACE:PkgConfig::BULLET_F64> nlohmann_json::nlohmann_json
    $<BUILD_INTERFACE:lynxstack_warnings>)
# A consumer of the installed static library links Bullet's double build.
target_link_libraries(lynxstack_sim INTERFACE
  $<INSTALL_INTERFACE:BulletDynamics-float64>
  $<INSTALL_INTERFACE:BulletCollision-float64>
  $<INSTALL_INTERFACE:LinearMath-float64>)

install(TARGETS lynxstack_sim EXPORT lynxstackTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
