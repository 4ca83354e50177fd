# lynxstack::sim: the course world in Bullet. The only module that includes
# Bullet, linked privately in double precision (bullet-float64; CMake's
# FindBullet would silently give the float build, docs/ARCHITECTURE.md, "Known pitfalls").
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_F64 REQUIRED IMPORTED_TARGET bullet-float64)

lynxstack_add_module(NAME sim
  SOURCES
    sim_config.cc
    joint_controller.cc
    camera.cc
    lynx_multibody.cc
    bullet_world.cc
    box_cylinder_collision.cc
    course_sim.cc
    recorders.cc
    arm_controller.cc
  PUBLIC lynxstack::core
  PRIVATE PkgConfig::BULLET_F64 nlohmann_json::nlohmann_json
  INSTALL_LINK PkgConfig::BULLET_F64)
