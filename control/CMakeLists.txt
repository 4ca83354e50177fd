# lynxstack::control: the match controller, on the ground's vocabulary
# (observations in, joint commands out), the estimators and the planners.
# It never sees the simulator: the match (match/) brings them together.
lynxstack_add_module(NAME control
  SOURCES
    statistics.cc
    joint_path.cc
    servo.cc
    arm_dynamics.cc
    arm_history.cc
    arm_motion.cc
    block_memory.cc
    clearance.cc
    grasp_geometry.cc
    pick_skill.cc
    place_skill.cc
    intercept_skill.cc
    nudge.cc
    nudge_skill.cc
    retreat_skill.cc
    move_skill.cc
    turntable_prediction.cc
    placement.cc
    parking.cc
    tower.cc
    skill_policy.cc
    opponent.cc
    match_plan.cc
    optimal_policy.cc
    seed_skills.cc
    seed_policy.cc
    fault_opponents.cc
    policy.cc
    command_guard.cc
  PUBLIC lynxstack::core lynxstack::estimators lynxstack::ocp
  PRIVATE nlohmann_json::nlohmann_json)
