# lynxstack::core, the ground every module stands on: kinematics of the
# Lynx AL5D, the course world, the block randomiser and the referee, state
# files, and the vocabulary of a control tick that the simulator and the
# controllers share (arm_io.h: observations in, joint commands out; the
# course's set-point rules and read-backs). Eigen is public; nlohmann-json
# (the state-file reader) private and header-only.
lynxstack_add_module(NAME core
  SOURCES
    demand.cc
    field_check.cc
    geometry.cc
    lynx_model.cc
    forward_kinematics.cc
    inverse_kinematics.cc
    cube_grasps.cc
    course_world.cc
    block_randomizer.cc
    referee.cc
    state_file.cc
    turntable_motion.cc
    course_setpoints.cc
    course_state.cc
    random_stream.cc
    stop_request.cc
    version.cc
  PUBLIC Eigen3::Eigen
  PRIVATE nlohmann_json::nlohmann_json)
target_compile_definitions(lynxstack_core PRIVATE LYNXSTACK_VERSION_STRING="${PROJECT_VERSION}")
