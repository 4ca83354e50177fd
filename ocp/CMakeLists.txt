# lynxstack::ocp: trajectory optimisation on Ipopt (pkg-config ipopt adds
# -DHAVE_CSTDDEF; its headers are in coin/). Ipopt is linked privately.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
# NLopt's SLSQP is the benchmark's peer (interception_benchmark.h).
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

add_library(lynxstack_ocp STATIC
  block_motion.cc
  quintic_segment.cc
  interception_nlp.cc
  interception.cc
  slsqp_interception.cc
  interception_benchmark.cc
)
add_library(lynxstack::ocp ALIAS lynxstack_ocp)
set_target_properties(lynxstack_ocp PROPERTIES EXPORT_NAME ocp OUTPUT_NAME lynxstack_ocp)
target_include_directories(lynxstack_ocp PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(lynxstack_ocp
  PUBLIC lynxstack::core
  PRIVATE $<BUILD_INTERFACE:PkgConfig::IPOPT> $<BUILD_INTERFACE:PkgConfig::NLOPT>
    $<BUILD_INTERFACE:lynxstack_warnings>)
target_link_libraries(lynxstack_ocp INTERFACE $<INSTALL_INTERFACE:ipopt> $<INSTALL_INTERFACE:nlopt>)

install(TARGETS lynxstack_ocp EXPORT lynxstackTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
