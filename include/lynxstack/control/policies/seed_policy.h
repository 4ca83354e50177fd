#pragma once

// The seed report's controller (MEAM 520, Fall 2020; docs/COURSE.md says
// what the report describes), reproduced as the baseline every claim is
// measured against. What it does, section by section of the report:
//  1.1 decide the next block (the ideal dynamic block, else the ideal
//      static block), pick it, stack it; any failed step re-decides.
//  1.1.2 fast moves by direct set-points (the course's command()) held
//      until the arm is there; careful ones (static grasps, stacking) by the
//      course's set_pos() interpolation, about 0.6 rad/s.
//  1.2.1 static blocks ranked by where their white face can end: up when
//      the goal is empty, else turned to the gripper's +y (on top after the
//      stacking grip), else its -y; top grasps at each quarter turn of joint
//      5 checked by IK; side grasps only when nothing else is left.
//  1.2.2 hover 40 mm above, interpolate down, close to -5, back up, check
//      the block's height.
//  1.3.1 turntable domains D1 > D2 > DS > D3 by angle and radius about the
//      table's centre, the block nearest the centre within the best one.
//  1.3.2 to the ready pose q = (1, 0, 0, 0, 0), then the predicted pose a
//      constant t_future ahead (the rate read from the block's observed
//      turning) through a hover and a grasp way-point, by direct set-points,
//      re-solved by IK every tick.
//  1.3.3 close to -5, raise 30 mm, check the height.
//  1.4 one stack at the goal's centre (fixed, not the measured top: its
//      3.1.1), the first block gripper down, the others in the horizontal
//      stacking grip, 5 mm above the stack, then 0.5 mm above, release; the
//      block assumed centred in the gripper.
// It plays on the course's plain PID set-points (no lead, no feed-forward);
// what the report tuned by hand in Gazebo (the domains, t_future, the
// set-point tolerances) is tuned here in the simulator (SeedPolicyOptions;
// docs/RESULTS.md says on which seeds).

#include <map>
#include <memory>
#include <string>

#include "lynxstack/control/policies/skill_policy.h"
#include "lynxstack/control/skills/seed_skills.h"

namespace lynxstack::control {

// The skills' tunings, and the policy's own: which blocks, the turntable's
// domains, the rate's baseline.
struct SeedPolicyOptions : SeedSkillOptions {
  BlockSet blocks = BlockSet::kAll;
  // Turntable domains (1.3.1), as angles about the table's centre in the
  // robot's base frame (0 along its x axis; the base is at 225 degrees) and
  // radii from the centre. D1: theta in [lb1, ub1] or r <= r_max;
  // D2: theta in [lb2, ub1]; D3 the rest.
  double theta_lb1_rad = 3.3;
  double theta_ub1_rad = 4.4;
  double theta_lb2_rad = 2.6;
  double r_max_m = 0.025;
  double rate_baseline_s = 0.3;  // the rate from the yaw turned over this long
};

class SeedPolicy final : public SkillPolicy {
 public:
  explicit SeedPolicy(Team team, const SeedPolicyOptions& options = {});
  PolicyKind kind() const override { return PolicyKind::kSeed; }

 private:
  void Observed(const SkillContext& ctx) override;
  std::unique_ptr<Skill> Decide(SkillContext& ctx) override;
  void Finished(Skill& skill, SkillStatus status, SkillContext& ctx) override;
  // The rate (rad/s) of a block's turning, from its yaw over the baseline.
  double ObservedRate(const std::string& block) const;
  void RecordYaws(const SkillContext& ctx);

  SeedPolicyOptions options_;
  bool holding_ = false;
  std::string held_block_;
  std::map<std::string, double> failed_at_s_;
  struct YawSample {
    double t_s;
    double yaw_rad;
  };
  std::map<std::string, std::vector<YawSample>> yaws_;  // recent, per block
};

}  // namespace lynxstack::control
