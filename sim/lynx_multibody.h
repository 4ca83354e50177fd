#pragma once

// Internal to lynxstack::sim: one AL5D as a Bullet btMultiBody.
//
// Links (Bullet index): 0..4 the arm links of DH frames 1..5, 5 and 6 the
// left (+x_E) and right (-x_E) fingers, prismatic along x_E. Each link's
// Bullet frame has the orientation of its DH frame and its origin at the
// link's centre of mass, the centre of its collision box. Joint j+1 turns
// about z_j of DH frame j, through its origin, as the DH table says; a test
// checks the multibody's link frames against lynxstack::EndEffectorPose.
//
// Finger joint s (m) is each finger's travel towards the centre from fully
// open (inner faces at +/- open_half_width); the course's gripper command g
// (mm) asks for s = (30 - g) / 45 * 30 mm.

#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>
#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>
#include <btBulletDynamicsCommon.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/lynx_model.h"
#include "lynxstack/sim/joint_controller.h"

namespace lynxstack::sim::internal {

inline constexpr int kNumMultibodyLinks = kNumArmJoints + 2;
inline constexpr int kLeftFinger = kNumArmJoints;
inline constexpr int kRightFinger = kNumArmJoints + 1;

// Collision geometry of the arm, in each link's DH frame (m).
struct LinkBox {
  Eigen::Vector3d center;        // in the DH frame of the link
  Eigen::Vector3d half_extents;  // along that frame's axes
};

// The boxes approximating the base, links 1..5 and a finger (the left one;
// the right is its mirror in x_E).
struct ArmGeometry {
  LinkBox base;
  std::array<LinkBox, kNumArmJoints> links;
  LinkBox finger;  // at s = 0, left finger
  static ArmGeometry Al5d(const LynxModel& model);
};

class LynxMultibody {
 public:
  // Adds the arm to `world` with its base at X_WBase; collision filter group
  // and mask as given; user_index_base + link index (+1; the base is +0)
  // tags each collider. Friction for the links and the fingers.
  LynxMultibody(btMultiBodyDynamicsWorld* world, const LynxModel& model, Team team,
                int collision_group, int collision_mask, int user_index_base, double link_friction,
                double finger_friction, double finger_torsional_friction_m, double margin_m);
  ~LynxMultibody();
  LynxMultibody(const LynxMultibody&) = delete;
  LynxMultibody& operator=(const LynxMultibody&) = delete;

  void SetCommand(const JointCommand& command);
  const JointCommand& command() const { return command_; }

  // Computes the controllers' efforts for a step of dt_s and applies them:
  // the explicit PID laws, or with implicit control the laws taken at the
  // end of the step, coupled through M^-1 (SolveImplicitEfforts). The
  // acceleration the efforts do not cause (gravity, Coriolis, contacts) is
  // the last step's: (qd - qd_prev) / dt - M^-1 tau_prev.
  void ApplyControl(double dt_s);
  // Recomputes M^-1 from Bullet's articulated-body factorisation of the
  // last step (call after a step). For implicit control; M changes little
  // within a control period, so CourseSim calls this once per period.
  void UpdateInverseMass();
  void set_implicit_control(bool on) { implicit_control_ = on; }

  ArmState State() const;
  // Places the arm at q (rad) and finger travel s (m), at rest (tests).
  void SetConfiguration(const JointVector& q, double finger_travel_m);

  // World pose of a link's DH frame (link 0..4) or a finger's frame.
  Eigen::Isometry3d LinkFramePose(int link) const;
  // World pose of a collider (its box centre), link -1 is the base.
  Eigen::Isometry3d ColliderPose(int link) const;
  // Half extents of a collider's box (link -1 is the base).
  Eigen::Vector3d ColliderHalfExtents(int link) const;
  const ArmGeometry& geometry() const { return geometry_; }
  const std::vector<std::string>& collider_names() const { return names_; }

  // Finger travel (m) that the course's command g (mm) asks for.
  static double FingerTravelForCommand(double gripper_mm);
  static double CommandForFingerTravel(double travel_m);

 private:
  btMultiBodyDynamicsWorld* world_;
  LynxModel model_;
  ArmGeometry geometry_;
  std::unique_ptr<btMultiBody> body_;
  std::vector<std::unique_ptr<btCollisionShape>> shapes_;
  std::vector<std::unique_ptr<btMultiBodyLinkCollider>> colliders_;
  std::vector<std::unique_ptr<btMultiBodyConstraint>> limits_;
  std::vector<JointController> controllers_;
  std::array<Eigen::Vector3d, kNumMultibodyLinks> com_in_dh_;  // COM in DH frame
  std::vector<std::string> names_;  // "base", "link1".."link5", "finger_left", ...
  JointCommand command_;
  bool implicit_control_ = false;
  CoupledMatrix inverse_mass_ = CoupledMatrix::Zero(kNumMultibodyLinks, kNumMultibodyLinks);
  // The step before's start velocity and efforts, for the bias acceleration.
  bool have_previous_step_ = false;
  CoupledVector qd_previous_ = CoupledVector::Zero(kNumMultibodyLinks);
  CoupledVector tau_previous_ = CoupledVector::Zero(kNumMultibodyLinks);
};

}  // namespace lynxstack::sim::internal
