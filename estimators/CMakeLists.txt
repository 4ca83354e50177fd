# lynxstack::estimators: turntable estimation on Ceres (offline fit, online
# tracker, sensing-log reader). Ceres is linked privately (Debian ships it as
# a static library).
find_package(Ceres REQUIRED)

add_library(lynxstack_estimators STATIC
  turntable_model.cc
  turntable_fit.cc
  synthetic_log.cc
  cramer_rao.cc
  sensing_log.cc
  turntable_tracker.cc
)
add_library(lynxstack::estimators ALIAS lynxstack_estimators)
set_target_properties(lynxstack_estimators PROPERTIES EXPORT_NAME estimators
  OUTPUT_NAME lynxstack_estimators)
target_include_directories(lynxstack_estimators PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lynxstack_estimators
  PUBLIC lynxstack::core
  PRIVATE $<BUILD_INTERFACE:Ceres::ceres> $<BUILD_INTERFACE:lynxstack_warnings>)
target_link_libraries(lynxstack_estimators INTERFACE $<INSTALL_INTERFACE:Ceres::ceres>)

install(TARGETS lynxstack_estimators EXPORT lynxstackTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
