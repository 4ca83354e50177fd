#pragma once

// The course's robot interface, ArmController('red'|'blue') of
// al5d_gazebo/scripts/arm_controller.py, over the simulated world, with the
// course's names and units: 6-vectors [q1..q5 (rad), gripper g (mm)], poses
// as 4x4 world-frame transforms with translation in mm, twists in m/s and
// rad/s.
//
// One ArmController per team is that team's only reader of its sensing:
// get_object_state() returns the latest sensed pose of each block (with
// SensingConfig::Exact() that is what the course gave: the exact poses at
// every tick), never the simulator's ground truth.

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "lynxstack/core/course_setpoints.h"
#include "lynxstack/core/course_state.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::sim {

class ArmController {
 public:
  ArmController(CourseSim& sim, Team team) : sim_(sim), team_(team) {}

  // Set-points now, no interpolation (the course's clamp to the limits
  // applies). Returns false, changing nothing, for a non-finite command.
  bool command(const CourseVector& q6);
  // Clamp, then interpolate from the measured state (CourseSim).
  bool set_pos(const CourseVector& q6);
  // Positions and velocities rounded to 3 decimals, as the course did.
  std::pair<CourseVector, CourseVector> get_state() const;
  std::pair<CourseVector, CourseVector> get_opponent_state() const;
  // Reads the sensing delivered since the last call and returns the latest
  // pose of every block seen so far.
  CourseObjectState get_object_state();
  bool is_collided() const { return sim_.IsCollided(team_); }

  Team team() const { return team_; }

 private:
  CourseSim& sim_;
  Team team_;
  CourseObjects objects_;
};

}  // namespace lynxstack::sim
