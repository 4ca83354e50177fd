#pragma once

// The interception planner: Ipopt on the program interception_problem.h
// states, cold from a few starts or warm from its last plan.

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/arm_occupancy.h"
#include "lynxstack/ocp/interception_problem.h"

namespace lynxstack::ocp {

// Solves interception problems; keeps Ipopt's application between solves and
// the last solution, so a re-plan (the same block, a later t0, an updated
// prediction) warm-starts from it. One planner per thread: MUMPS, Ipopt's
// linear solver, is not thread-safe (docs/ARCHITECTURE.md, "Known pitfalls").
class InterceptionPlanner {
 public:
  explicit InterceptionPlanner(const LynxModel& model, const InterceptionOptions& options = {});
  ~InterceptionPlanner();
  InterceptionPlanner(const InterceptionPlanner&) = delete;
  InterceptionPlanner& operator=(const InterceptionPlanner&) = delete;

  // A cold solve from (q0, qd0) at t0 towards `block`. `others`: the other
  // blocks near it (predictions, same frame); the fingers come down on a
  // face whose open fingers clear them by 2 mm (kNoStart if no face does),
  // and a plan that would touch one is kInfeasible. Only the faces in
  // face_mask are tried (kNoStart if none of them has a start). With
  // other_arm, every sample keeps the own arm's points the settings'
  // other_arm_clearance_m from its forecast occupancy at the sample's time
  // (arm_occupancy.h), and a plan that comes within the points' radii of it
  // anywhere (checked at 5 ms) is kBlockedByOtherArm, as is a block none
  // of whose reachable grasps has a window clear of it (ColdStartGuess in
  // interception_nlp.h). Never throws.
  InterceptionResult Plan(const JointVector& q0, const JointVector& qd0, double t0_s,
                          const BlockMotion& block,
                          const std::vector<const BlockMotion*>& others = {},
                          unsigned face_mask = kAllFaces, const ArmOccupancy* other_arm = nullptr);
  // A warm re-solve from the last plan (shifted to the new t0) when there is
  // one, else a cold solve. With other_arm, after a last plan that needed
  // no rows: that plan's warm re-solve without them if it keeps clear, else
  // a cold solve with them over every face (interception.cc).
  InterceptionResult Replan(const JointVector& q0, const JointVector& qd0, double t0_s,
                            const BlockMotion& block,
                            const std::vector<const BlockMotion*>& others = {},
                            const ArmOccupancy* other_arm = nullptr);
  void Reset();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace lynxstack::ocp
