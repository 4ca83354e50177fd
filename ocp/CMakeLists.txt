# lynxstack::ocp: trajectory optimisation on Ipopt (pkg-config ipopt adds
# -DHAVE_CSTDDEF; its headers are in coin/), with NLopt's SLSQP as the
# benchmark's peer. Both linked privately.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)

lynxstack_add_module(NAME ocp
  SOURCES
    quintic_segment.cc
    planning.cc
    arm_occupancy.cc
    trajectory_nlp.cc
    ipopt_runner.cc
    interception_problem.cc
    interception_nlp.cc
    interception.cc
    finger_clearance.cc
    point_to_point_problem.cc
    point_to_point_nlp.cc
    point_to_point.cc
    slsqp_interception.cc
    interception_benchmark.cc
    other_arm_benchmark.cc
  PUBLIC lynxstack::core
  PRIVATE PkgConfig::IPOPT PkgConfig::NLOPT
  INSTALL_LINK PkgConfig::IPOPT PkgConfig::NLOPT)
