#include "lynx_multibody.h"

#include <algorithm>
#include <cmath>

#include "bullet_convert.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"

namespace lynxstack::sim::internal {
namespace {

// The finger pads span z_E in [-35, +5] mm (centred on
// LynxModel::finger_com_z_E_m, 40 mm long): tips 5 mm past the gripper
// centre, so a top grasp at a block's centre (bottom 10 mm below it)
// keeps the tips 5 mm off the surface the block stands on, less the arm's
// gravity sag (up to 4.7 mm at red's static A: docs/ARCHITECTURE.md).
constexpr double kFingerTravelMaxM = 0.030;  // g = -15 mm
constexpr double kBaseMassKg = 1.0;          // fixed base: mass does not matter

Eigen::Vector3d BoxInertia(double mass, const Eigen::Vector3d& half) {
  const Eigen::Vector3d s = 2.0 * half;
  return mass / 12.0 *
         Eigen::Vector3d(s.y() * s.y() + s.z() * s.z(), s.x() * s.x() + s.z() * s.z(),
                         s.x() * s.x() + s.y() * s.y());
}

}  // namespace

ArmGeometry ArmGeometry::Al5d(const LynxModel& model) {
  const double a2 = model.upper_arm_length_m(), a3 = model.forearm_length_m();
  ArmGeometry g;
  // Each box is centred on its link's centre of mass (LynxModel::link_com_m).
  const auto& c = model.link_com_m;
  // The servo base around the base frame's origin.
  g.base = {{0.0, 0.0, 0.0}, {0.045, 0.045, 0.035}};
  // Frame 1 at the shoulder: x radial, y down, z the pitch axis.
  g.links[0] = {c[0], {0.025, 0.015, 0.025}};
  // Upper arm and forearm from the previous joint to this frame's origin.
  g.links[1] = {c[1], {a2 / 2 - 0.008, 0.012, 0.018}};
  g.links[2] = {c[2], {a3 / 2 - 0.008, 0.010, 0.015}};
  // Wrist: from the wrist centre 34 mm along the approach axis z4.
  g.links[3] = {c[3], {0.012, 0.012, 0.015}};
  // Gripper palm, in E: from 42 to 32 mm behind the gripper centre.
  g.links[4] = {c[4], {0.030, 0.012, 0.005}};
  const double pad_half_length = 0.020;
  g.finger = {
      {model.gripper.open_half_width_m + model.gripper.finger_thickness_m / 2, 0.0,
       model.finger_com_z_E_m},
      {model.gripper.finger_thickness_m / 2, model.gripper.finger_width_m / 2, pad_half_length}};
  return g;
}

double LynxMultibody::FingerTravelForCommand(double gripper_mm) {
  return (30.0 - gripper_mm) / 45.0 * 0.030;
}

double LynxMultibody::CommandForFingerTravel(double travel_m) {
  return 30.0 - travel_m / 0.030 * 45.0;
}

LynxMultibody::LynxMultibody(btMultiBodyDynamicsWorld* world, const LynxModel& model, Team team,
                             int collision_group, int collision_mask, int user_index_base,
                             double link_friction, double finger_friction,
                             double finger_torsional_friction_m, double margin_m)
    : world_(world), model_(model), geometry_(ArmGeometry::Al5d(model)) {
  const double base_mass = kBaseMassKg;
  body_ = std::make_unique<btMultiBody>(kNumMultibodyLinks, base_mass,
                                        ToBt(BoxInertia(base_mass, geometry_.base.half_extents)),
                                        /*fixedBase=*/true, /*canSleep=*/false);
  // The base's Bullet frame is the robot's base frame (its COM at the origin).
  body_->setBaseWorldTransform(ToBt(X_WBase(team)));

  const Eigen::Vector3d inertia = Eigen::Vector3d::Constant(model.link_inertia_kg_m2);
  Eigen::Vector3d com_parent = Eigen::Vector3d::Zero();
  for (int j = 0; j < kNumArmJoints; ++j) {
    const DhRow& row = model.dh[j];
    // X_{j,j+1} at q = 0 = Rz(offset) Tz(d) Tx(a) Rx(alpha).
    const Eigen::Matrix3d R = RotZ(row.theta_offset_rad) * RotX(row.alpha_rad);
    const Eigen::Vector3d com = geometry_.links[j].center;
    com_in_dh_[j] = com;
    // Joint axis z_j in this link's frame: R^T e_z (independent of q).
    const Eigen::Vector3d axis = R.transpose() * Eigen::Vector3d::UnitZ();
    // Pivot on the axis at Tz(d) from frame j's origin; this frame's origin
    // is a along its own x from there.
    const Eigen::Vector3d parent_com_to_pivot = Eigen::Vector3d(0.0, 0.0, row.d_m) - com_parent;
    const Eigen::Vector3d pivot_to_com = Eigen::Vector3d(row.a_m, 0.0, 0.0) + com;
    body_->setupRevolute(j, model.link_mass_kg, ToBt(inertia), j - 1, QuaternionOf(R.transpose()),
                         ToBt(axis), ToBt(parent_com_to_pivot), ToBt(pivot_to_com),
                         /*disableParentCollision=*/true);
    com_parent = com;
  }
  // Fingers on link 5 (frame E), sliding along -/+ x_E towards the centre.
  const Eigen::Vector3d finger_inertia =
      BoxInertia(model.gripper.finger_mass_kg, geometry_.finger.half_extents);
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    Eigen::Vector3d center = geometry_.finger.center;
    center.x() *= sign;
    com_in_dh_[kNumArmJoints + side] = center;
    body_->setupPrismatic(kNumArmJoints + side, model.gripper.finger_mass_kg, ToBt(finger_inertia),
                          kNumArmJoints - 1, btQuaternion::getIdentity(),
                          btVector3(-sign, 0.0, 0.0), ToBt(Eigen::Vector3d(-com_parent)),
                          ToBt(center), /*disableParentCollision=*/true);
  }
  body_->finalizeMultiDof();
  body_->setHasSelfCollision(false);
  body_->setLinearDamping(0.0);
  body_->setAngularDamping(0.0);
  body_->setUseGyroTerm(true);
  body_->setCanSleep(false);
  world_->addMultiBody(body_.get());

  // Colliders: a box per link, centred on the link's COM (the Bullet frame).
  const char* link_names[] = {"link1", "link2", "link3", "link4", "link5"};
  const auto add_collider = [&](int link, const Eigen::Vector3d& half, double friction,
                                const std::string& name) {
    auto shape = std::make_unique<btBoxShape>(ToBt(half));
    shape->setMargin(margin_m);
    auto collider = std::make_unique<btMultiBodyLinkCollider>(body_.get(), link);
    collider->setCollisionShape(shape.get());
    collider->setFriction(friction);
    collider->setRestitution(0.0);
    collider->setUserIndex(user_index_base + link + 1);
    world_->addCollisionObject(collider.get(), collision_group, collision_mask);
    if (link < 0) {
      body_->setBaseCollider(collider.get());
    } else {
      body_->getLink(link).m_collider = collider.get();
    }
    shapes_.push_back(std::move(shape));
    colliders_.push_back(std::move(collider));
    names_.push_back(name);
  };
  // The base collider is centred on the base frame, where its COM is.
  add_collider(-1, geometry_.base.half_extents, link_friction, "base");
  for (int j = 0; j < kNumArmJoints; ++j) {
    add_collider(j, geometry_.links[j].half_extents, link_friction, link_names[j]);
  }
  add_collider(kLeftFinger, geometry_.finger.half_extents, finger_friction, "finger_left");
  add_collider(kRightFinger, geometry_.finger.half_extents, finger_friction, "finger_right");
  // Bullet combines spinning friction as s0 mu1 + mu0 s1: with the blocks'
  // spinning friction zero and their friction 1, a pad's torsional limit is
  // finger_torsional_friction_m times the normal force.
  for (const int finger : {kLeftFinger, kRightFinger}) {
    body_->getLink(finger).m_collider->setSpinningFriction(finger_torsional_friction_m);
  }

  for (int j = 0; j < kNumArmJoints; ++j) {
    limits_.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(
        body_.get(), j, model.limits[j].lower_rad, model.limits[j].upper_rad));
  }
  for (const int finger : {kLeftFinger, kRightFinger}) {
    limits_.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(body_.get(), finger, 0.0,
                                                                        kFingerTravelMaxM));
  }
  for (auto& limit : limits_) world_->addMultiBodyConstraint(limit.get());

  for (int j = 0; j < kNumArmJoints; ++j) {
    const JointLimit& l = model.limits[j];
    controllers_.emplace_back(
        model.gains[j],
        JointControllerLimits{l.lower_rad, l.upper_rad, l.velocity_rad_per_s, l.effort_N_m});
  }
  for (int side = 0; side < 2; ++side) {
    controllers_.emplace_back(
        model.gripper.gains,
        JointControllerLimits{0.0, kFingerTravelMaxM, std::numeric_limits<double>::infinity(),
                              model.gripper.finger_force_limit_N});
  }
  SetConfiguration(JointVector::Zero(), 0.0);
}

LynxMultibody::~LynxMultibody() {
  for (auto& limit : limits_) world_->removeMultiBodyConstraint(limit.get());
  for (auto& collider : colliders_) world_->removeCollisionObject(collider.get());
  world_->removeMultiBody(body_.get());
}

void LynxMultibody::SetCommand(const JointCommand& command) {
  command_ = command;
  command_.q_ref = command.q_ref.cwiseMax(model_.lower_limits()).cwiseMin(model_.upper_limits());
  command_.gripper_mm =
      std::clamp(command.gripper_mm, model_.gripper.command_min_mm, model_.gripper.command_max_mm);
}

void LynxMultibody::ApplyControl(double dt_s) {
  body_->clearForcesAndTorques();
  std::array<JointLaw, kNumMultibodyLinks> laws;
  CoupledVector qd(kNumMultibodyLinks);
  const double s_ref = FingerTravelForCommand(command_.gripper_mm);
  for (int j = 0; j < kNumMultibodyLinks; ++j) {
    const bool finger = j >= kNumArmJoints;
    qd[j] = body_->getJointVel(j);
    laws[std::size_t(j)] = controllers_[std::size_t(j)].Linearize(
        finger ? s_ref : command_.q_ref[j], finger ? 0.0 : command_.qd_ref[j],
        body_->getJointPos(j), qd[j], dt_s);
  }
  CoupledVector tau(kNumMultibodyLinks);
  if (implicit_control_) {
    CoupledVector a0 = CoupledVector::Zero(kNumMultibodyLinks);
    if (have_previous_step_) a0 = (qd - qd_previous_) / dt_s - inverse_mass_ * tau_previous_;
    tau = SolveImplicitEfforts(laws.data(), inverse_mass_, a0, qd, dt_s);
  } else {
    for (int j = 0; j < kNumMultibodyLinks; ++j)
      tau[j] = laws[std::size_t(j)].ExplicitEffort(qd[j]);
  }
  for (int j = 0; j < kNumMultibodyLinks; ++j) body_->addJointTorque(j, tau[j]);
  qd_previous_ = qd;
  tau_previous_ = tau;
  have_previous_step_ = true;
}

void LynxMultibody::UpdateInverseMass() {
  // Unit joint force j -> joint accelerations: column j of M^-1 (the base is
  // fixed; its six entries come first in Bullet's layout).
  const int n = 6 + kNumMultibodyLinks;
  btAlignedObjectArray<btScalar> force, out, scratch_r;
  btAlignedObjectArray<btVector3> scratch_v;
  force.resize(n, 0.0);
  out.resize(n, 0.0);
  for (int j = 0; j < kNumMultibodyLinks; ++j) {
    force[6 + j] = 1.0;
    body_->calcAccelerationDeltasMultiDof(&force[0], &out[0], scratch_r, scratch_v);
    force[6 + j] = 0.0;
    for (int i = 0; i < kNumMultibodyLinks; ++i) inverse_mass_(i, j) = out[6 + i];
  }
}

ArmState LynxMultibody::State() const {
  ArmState s;
  for (int j = 0; j < kNumArmJoints; ++j) {
    s.q[j] = body_->getJointPos(j);
    s.qd[j] = body_->getJointVel(j);
  }
  const double travel = 0.5 * (body_->getJointPos(kLeftFinger) + body_->getJointPos(kRightFinger));
  const double rate = 0.5 * (body_->getJointVel(kLeftFinger) + body_->getJointVel(kRightFinger));
  s.gripper_mm = CommandForFingerTravel(travel);
  s.gripper_rate_mm_per_s = -rate / 0.030 * 45.0;  // dg/dt = -ds/dt * 45 mm / 30 mm
  return s;
}

void LynxMultibody::SetConfiguration(const JointVector& q, double finger_travel_m) {
  for (int j = 0; j < kNumArmJoints; ++j) {
    body_->setJointPos(j, q[j]);
    body_->setJointVel(j, 0.0);
  }
  for (const int finger : {kLeftFinger, kRightFinger}) {
    body_->setJointPos(finger, finger_travel_m);
    body_->setJointVel(finger, 0.0);
  }
  for (auto& c : controllers_) c.Reset();
  have_previous_step_ = false;
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  world_to_local.resize(kNumMultibodyLinks + 1);
  local_origin.resize(kNumMultibodyLinks + 1);
  body_->updateCollisionObjectWorldTransforms(world_to_local, local_origin);
  command_.q_ref = q;
  command_.qd_ref.setZero();
  command_.gripper_mm = CommandForFingerTravel(finger_travel_m);
}

Eigen::Isometry3d LynxMultibody::ColliderPose(int link) const {
  const btMultiBodyLinkCollider* c =
      link < 0 ? body_->getBaseCollider() : body_->getLink(link).m_collider;
  return ToEigen(c->getWorldTransform());
}

Eigen::Vector3d LynxMultibody::ColliderHalfExtents(int link) const {
  if (link < 0) return geometry_.base.half_extents;
  if (link >= kNumArmJoints) return geometry_.finger.half_extents;
  return geometry_.links[link].half_extents;
}

Eigen::Isometry3d LynxMultibody::LinkFramePose(int link) const {
  Eigen::Isometry3d X = ColliderPose(link);
  X.translation() -= X.linear() * com_in_dh_[link];
  return X;
}

}  // namespace lynxstack::sim::internal
