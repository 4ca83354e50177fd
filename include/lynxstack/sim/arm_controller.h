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
#include <map>
#include <string>
#include <vector>

#include "lynxstack/sim/course_setpoints.h"
#include "lynxstack/sim/course_sim.h"

namespace lynxstack::sim {

struct CourseObjectState {
  std::vector<std::string> names;
  std::vector<Eigen::Matrix4d> poses_mm;  // world frame, translation in mm
  // Finite differences of successive sensed poses (linear m/s, angular
  // rad/s about world axes); zero until a block has been seen twice.
  std::vector<Eigen::Matrix<double, 6, 1>> twists;
};

// What get_object_state() returns, kept from a team's sensing: Update() with
// the samples each observation delivers; State() the latest of every block
// seen so far.
class CourseObjects {
 public:
  void Update(const std::vector<BlockSample>& samples);
  CourseObjectState State() const;

 private:
  struct Seen {
    BlockSample latest;
    BlockSample previous;
    bool has_previous = false;
  };
  std::map<std::string, Seen> seen_;
};

// The course's arm state in its units, rounded to 3 decimals as it was:
// (positions, velocities), the gripper in mm and mm/s.
std::pair<CourseVector, CourseVector> CourseRounded(const ArmState& s);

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
