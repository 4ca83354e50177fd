#pragma once

// What the course's ArmController read back, in its names and units: an
// arm's state rounded to 3 decimals as get_state() gave it, and the latest
// sensed pose (and twist) of every block seen, as get_object_state() gave
// them. Computed from a team's observations only, so the simulator's
// ArmController and a team script's stand-in read the same values.

#include <Eigen/Core>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_setpoints.h"

namespace lynxstack {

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

}  // namespace lynxstack
