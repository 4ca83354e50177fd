# lynxstack::control: the match controller, on the ground's vocabulary
# (observations in, joint commands out), the estimators and the planners.
# It never sees the simulator: the match (match/) brings them together.
# Laid out by its pipeline, each folder above those it includes
# (tests/layers checks it):
#   belief/    what it believes: the blocks, the other arm, the turntable's
#              prediction, the tower
#   motion/    how the arm moves: joint paths, the servo, clearance, the
#              gripper's geometry, the command guard
#   skills/    what it does, one step of a plan at a time: pick, intercept,
#              place, nudge, move, retreat (and the seed report's own), and
#              what they count
#   policies/  who decides: the interface, seed, optimal, the hostile ones
lynxstack_add_module(NAME control
  SOURCES
    belief/arm_history.cc
    belief/block_memory.cc
    belief/opponent.cc
    belief/arm_forecast.cc
    belief/arm_forecast_period.cc
    belief/rest_clock.cc
    belief/table_visits.cc
    belief/gripper_down.cc
    belief/forecast_evaluation.cc
    belief/turntable_prediction.cc
    belief/tower.cc
    motion/joint_path.cc
    motion/arm_dynamics.cc
    motion/servo.cc
    motion/clearance.cc
    motion/arm_motion.cc
    motion/grasp_geometry.cc
    motion/command_guard.cc
    skills/statistics.cc
    skills/skill.cc
    skills/placement.cc
    skills/pick_skill.cc
    skills/around_other_arm.cc
    skills/place_skill.cc
    skills/intercept_skill.cc
    skills/nudge.cc
    skills/nudge_skill.cc
    skills/retreat_skill.cc
    skills/move_skill.cc
    skills/seed_skills.cc
    policies/policy.cc
    policies/skill_policy.cc
    policies/match_plan.cc
    policies/parking.cc
    policies/pick_clearance.cc
    policies/tower_builder.cc
    policies/rebuild.cc
    policies/race.cc
    policies/optimal_policy.cc
    policies/optimal_decisions.cc
    policies/seed_policy.cc
    policies/hostile_policies.cc
  PUBLIC lynxstack::core lynxstack::estimators lynxstack::ocp)
