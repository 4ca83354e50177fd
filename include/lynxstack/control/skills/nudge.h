#pragma once

// Turntable blocks that sit too close together for any face to be grasped
// (a cluster): which one to push, along which face normal, and how far, so
// that blocks become graspable.
//
// A block b is graspable when one of its two finger axes (its yaw, or a
// quarter turn more) has the open fingers clear every other block on the
// table by a margin: the interception planner's test at the grasp
// (ocp/finger_clearance.h, the blocks' true squares). The push is made by the closed gripper, its
// fingers' axis x_E along the push direction u (a face normal of b), the
// outer face of one finger flat against b's face; it starts `standoff_m`
// short of the face, moves the block `distance_m` along u, in the table's
// turning frame.
//
// All of it is judged at one instant, in the world frame: the table turns
// the blocks on it rigidly, so what is clear now stays clear. A push is
// considered when
//   - the closed fingers clear every other block by the planner's margin,
//     from where they come down to where the push ends;
//   - every block it moves (AfterPush: the blocks it meets are pushed along
//     in front of it) ends within max_radius_m of the table's axis;
// and chosen by the blocks it makes graspable (with grasp_margin_m: the
// planner's 2 mm and the push's error), then the fewest blocks carried,
// then the shorter push.
//
// Why blocks are carried: in a cluster no face of which is clear, each
// block's two finger axes are blocked, and where a finger would come down
// the closed fingers cannot either; so a push of a block with the fingers
// on a free side drives it into a neighbour. Of 248 such clusters of three
// and four blocks sampled, none had a push of one block alone that freed a
// face; of the 25 in the test's sample (tests/control/nudge_test.cc), 24
// have one that carries others.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::control {

struct NudgeOptions {
  double closed_mm = 0.0;  // gripper command: the pads 3 mm from the centre
  double standoff_m = 0.006;
  std::vector<double> distances_m = {0.015, 0.025};
  double max_radius_m = 0.075;  // the table's radius is 0.1 m
  double grasp_margin_m = 0.005;
};

struct Nudge {
  std::string block;
  // The push's heading (a face normal of the block), world frame, at t_s;
  // it turns with the table.
  double heading_W_rad = 0.0;
  double t_s = 0.0;
  double distance_m = 0.0;  // how far the block moves
  int graspable_before = 0;
  int graspable_after = 0;
  int carried = 0;  // blocks it is expected to push along in front of it
};

// A block on the table at one instant: its centre and a face normal's
// heading (world frame).
struct TableBlock {
  std::string name;
  Eigen::Vector2d p_W;
  double yaw_rad = 0.0;
};

// Whether blocks[i] has a finger axis whose fingers, open to
// half_opening_m, clear every other block by margin_m
// (ocp::FingerClearanceToCube).
bool HasClearFace(const GripperModel& gripper, double half_opening_m,
                  const std::vector<TableBlock>& blocks, std::size_t i, double margin_m);

// The blocks after blocks[i] is pushed d along u (a unit vector): it moves
// by d, each block it meets (where a further step would make their squares
// overlap: a block it slides along is not met) by what is left of d from
// there, and so on down the chain, each by the most any pusher leaves it;
// turns in the contacts are neglected. `carried`: how many moved in front
// of it.
std::vector<TableBlock> AfterPush(const std::vector<TableBlock>& blocks, std::size_t i,
                                  const Eigen::Vector2d& u, double d, int* carried = nullptr);

// The tracked blocks of `estimate` that are graspable at t with the fingers
// open to half_opening_m (margin: the planner's). `untracked`: blocks seen
// on the table that the tracker does not follow yet (its first half
// second, a block knocked about), where they are at t: neighbours too.
std::vector<std::string> GraspableBlocks(const GripperModel& gripper, double half_opening_m,
                                         const estimators::TurntableEstimate& estimate, double t_s,
                                         const std::vector<TableBlock>& untracked = {});

// The best push of one of `pushable` (tracked blocks) at t, or nullopt if
// none makes a block graspable (`untracked` as for GraspableBlocks; they
// may be carried, not pushed).
std::optional<Nudge> ChooseNudge(const GripperModel& gripper, double grasp_half_opening_m,
                                 const estimators::TurntableEstimate& estimate, double t_s,
                                 const std::vector<std::string>& pushable,
                                 const std::vector<TableBlock>& untracked = {},
                                 const NudgeOptions& options = {});

// Where the gripper centre is (horizontally, world frame) when the closed
// fingers touch the face of a block centred at p, pushing along u.
Eigen::Vector2d PushContactPoint(const GripperModel& gripper, const NudgeOptions& options,
                                 const Eigen::Vector2d& p, const Eigen::Vector2d& u);

}  // namespace lynxstack::control
