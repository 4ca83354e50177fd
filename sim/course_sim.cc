#include "lynxstack/sim/course_sim.h"

#include <BulletCollision/CollisionShapes/btCylinderShape.h>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "box_cylinder_collision.h"
#include "bullet_convert.h"
#include "bullet_world.h"
#include "camera.h"
#include "lynx_multibody.h"
#include "lynxstack/core/block_randomizer.h"
#include "lynxstack/core/course_setpoints.h"
#include "lynxstack/core/geometry.h"

namespace lynxstack::sim {

using internal::LynxMultibody;
using internal::ToBt;
using internal::ToEigen;

const char* ToString(SimEventKind kind) {
  switch (kind) {
    case SimEventKind::kGrasp:
      return "grasp";
    case SimEventKind::kRelease:
      return "release";
    case SimEventKind::kArmContact:
      return "arm_contact";
    case SimEventKind::kOutOfPlay:
      return "out_of_play";
    case SimEventKind::kKnock:
      return "knock";
  }
  return "unknown";
}

namespace {

// Collision filter groups.
constexpr int kGroupStatic = 1;
constexpr int kGroupTurntable = 2;
constexpr int kGroupBlock = 4;
constexpr int kGroupRed = 8;
constexpr int kGroupBlue = 16;
constexpr int kGroupAll = kGroupStatic | kGroupTurntable | kGroupBlock | kGroupRed | kGroupBlue;

// Collider user indices: what a contact is between.
constexpr int kTagStatic = 1;
constexpr int kTagTurntable = 50;
constexpr int kTagBlockBase = 100;  // + block index
constexpr int kTagRedBase = 200;    // + Bullet link index + 1 (the base is +0)
constexpr int kTagBlueBase = 300;

constexpr double kCollidedWindowS = 0.3;  // the course's is_collided window
constexpr double kOutOfPlayZ = -0.5;
constexpr double kContactDistanceM = 1e-4;  // a manifold point this close touches
constexpr double kTurntableHeightM = 0.05;  // a pedestal from the floor plane
constexpr double kGroundHalfThicknessM = 0.05;

int TeamIndex(Team t) { return t == Team::kRed ? 0 : 1; }

std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

struct ColliderTag {
  enum Kind { kOther, kBlock, kArm } kind = kOther;
  int index = 0;  // block index, or Bullet link index (-1 base)
  int team = 0;   // 0 red, 1 blue
};

ColliderTag Classify(int user_index) {
  ColliderTag tag;
  if (user_index >= kTagBlueBase) {
    tag = {ColliderTag::kArm, user_index - kTagBlueBase - 1, 1};
  } else if (user_index >= kTagRedBase) {
    tag = {ColliderTag::kArm, user_index - kTagRedBase - 1, 0};
  } else if (user_index >= kTagBlockBase) {
    tag = {ColliderTag::kBlock, user_index - kTagBlockBase, 0};
  }
  return tag;
}

}  // namespace

struct CourseSim::Impl {
  SimConfig config;
  LynxModel model = LynxModel::Al5d();

  // Bullet, in construction order; destroyed in reverse.
  std::unique_ptr<btDefaultCollisionConfiguration> collision_config;
  internal::BoxCylinderCreateFunc box_cylinder{/*swapped=*/false};
  internal::BoxCylinderCreateFunc cylinder_box{/*swapped=*/true};
  std::unique_ptr<btCollisionDispatcher> dispatcher;
  std::unique_ptr<btBroadphaseInterface> broadphase;
  std::unique_ptr<internal::IslandSolver> solver;
  std::unique_ptr<internal::CourseDynamicsWorld> world;
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> statics;
  std::unique_ptr<btRigidBody> turntable;
  std::vector<std::unique_ptr<btRigidBody>> blocks;
  std::vector<std::string> block_names;
  std::array<std::unique_ptr<LynxMultibody>, 2> arms;

  std::int64_t step_count = 0;
  std::int64_t settle_steps = 0;
  std::int64_t steps_per_control = 0;

  std::array<internal::Camera, 2> cameras;
  std::array<double, 2> last_contact_s = {-1e9, -1e9};
  // Per arm and block: bit 0 the left finger touches it, bit 1 the right.
  std::array<std::vector<int>, 2> finger_contacts;
  std::array<std::vector<bool>, 2> grasped;
  std::vector<std::array<double, 2>> last_touch;  // per block: each arm's last touch
  std::vector<bool> out_of_play;
  bool arms_touching = false;
  bool knocked = false;
  std::vector<SimEvent> events;
  // The course's set_pos: way-points applied one per control tick.
  std::array<std::vector<JointCommand>, 2> waypoints;
  std::array<std::size_t, 2> next_waypoint = {0, 0};

  explicit Impl(const SimConfig& c)
      : config(c),
        cameras{internal::Camera(c.sensing, SplitMix64(c.seed ^ 0x5E45u)),
                internal::Camera(c.sensing, SplitMix64(c.seed ^ 0xB1CEu))} {}

  ~Impl() {
    arms[0].reset();
    arms[1].reset();
    for (auto& b : blocks) world->removeRigidBody(b.get());
    if (turntable) world->removeRigidBody(turntable.get());
    for (auto& s : statics) world->removeRigidBody(s.get());
  }

  double world_time() const { return double(step_count) * config.physics.time_step_s; }
  double match_time() const {
    return double(step_count - settle_steps) * config.physics.time_step_s;
  }

  btRigidBody* AddStatic(std::unique_ptr<btCollisionShape> shape, const Eigen::Isometry3d& X,
                         double friction, int group, int tag) {
    btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, shape.get());
    info.m_startWorldTransform = ToBt(X);
    info.m_friction = friction;
    info.m_restitution = 0.0;
    auto body = std::make_unique<btRigidBody>(info);
    body->setUserIndex(tag);
    world->addRigidBody(body.get(), group, kGroupAll & ~(kGroupStatic | kGroupTurntable));
    shapes.push_back(std::move(shape));
    btRigidBody* raw = body.get();
    statics.push_back(std::move(body));
    return raw;
  }

  void Build() {
    const PhysicsConfig& p = config.physics;
    collision_config = std::make_unique<btDefaultCollisionConfiguration>();
    dispatcher = std::make_unique<btCollisionDispatcher>(collision_config.get());
    // Blocks and links on the turntable: corner contacts on its top face.
    dispatcher->registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE,
                                            &box_cylinder);
    dispatcher->registerCollisionCreateFunc(CYLINDER_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
                                            &cylinder_box);
    broadphase = internal::MakeCourseBroadphase();
    solver = std::make_unique<internal::IslandSolver>(p.uncoupled_residual_m2_per_s2);
    world = std::make_unique<internal::CourseDynamicsWorld>(dispatcher.get(), broadphase.get(),
                                                            solver.get(), collision_config.get());
    world->setGravity(btVector3(0, 0, -p.gravity_m_per_s2));
    btContactSolverInfo& solver_info = world->getSolverInfo();
    solver_info.m_numIterations = p.solver_iterations;
    // docs/ARCHITECTURE.md, "Known pitfalls": stacks creep and topple without two friction
    // directions and friction-direction caching.
    solver_info.m_solverMode |=
        SOLVER_USE_2_FRICTION_DIRECTIONS | SOLVER_ENABLE_FRICTION_DIRECTION_CACHING;
    // Each island on its own; uncoupled ones stop when converged
    // (internal::IslandSolver).
    solver_info.m_minimumSolverBatchSize = 1;

    // Floor far below: blocks that fall are out of play. A 10 x 10 m slab,
    // not an infinite plane, whose bounding box would pair it with every
    // body in the broadphase (its cost: docs/BENCHMARKS.md).
    {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() = Eigen::Vector3d(0, 0, course::kGroundZM - kGroundHalfThicknessM);
      AddStatic(std::make_unique<btBoxShape>(btVector3(5.0, 5.0, kGroundHalfThicknessM)), X,
                p.surface_friction, kGroupStatic, kTagStatic);
    }
    // Platforms: 100 x 100 x 10 mm plates, top faces at their heights.
    for (const Platform& platform : CoursePlatforms()) {
      auto box = std::make_unique<btBoxShape>(btVector3(0.5 * course::kPlatformSizeM,
                                                        0.5 * course::kPlatformSizeM,
                                                        0.5 * course::kPlatformThicknessM));
      box->setMargin(p.collision_margin_m);
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.translation() =
          platform.top_center_W - Eigen::Vector3d(0, 0, 0.5 * course::kPlatformThicknessM);
      AddStatic(std::move(box), X, p.surface_friction, kGroupStatic, kTagStatic);
    }
    // Turntable: a cylinder, 100 mm in radius, its top at 50 mm. A box over
    // its flat top touches it at its corners, as a block on a platform does
    // (box_cylinder_collision.h); elsewhere GJK. (A 32-sided prism, before,
    // cost 2.4 times the cylinder's GJK: its support point visits every
    // vertex.)
    {
      auto cylinder = std::make_unique<btCylinderShapeZ>(
          btVector3(course::kTurntableRadiusM, course::kTurntableRadiusM, 0.5 * kTurntableHeightM));
      cylinder->setMargin(p.collision_margin_m);
      btRigidBody::btRigidBodyConstructionInfo info(0.0, nullptr, cylinder.get());
      info.m_startWorldTransform = ToBt(TurntablePose(0.0));
      info.m_friction = p.surface_friction;
      info.m_restitution = 0.0;
      turntable = std::make_unique<btRigidBody>(info);
      turntable->setCollisionFlags(turntable->getCollisionFlags() |
                                   btCollisionObject::CF_KINEMATIC_OBJECT);
      turntable->setActivationState(DISABLE_DEACTIVATION);
      turntable->setUserIndex(kTagTurntable);
      world->addRigidBody(turntable.get(), kGroupTurntable,
                          kGroupAll & ~(kGroupStatic | kGroupTurntable));
      shapes.push_back(std::move(cylinder));
    }
    // Blocks at their spawn poses.
    const std::vector<BlockState> spawned =
        config.initial_blocks.empty() ? RandomizeBlocks(config.seed) : config.initial_blocks;
    for (std::size_t i = 0; i < spawned.size(); ++i) {
      const double h = 0.5 * course::kBlockEdgeM;
      auto box = std::make_unique<btBoxShape>(btVector3(h, h, h));
      box->setMargin(p.collision_margin_m);
      btVector3 inertia;
      box->calculateLocalInertia(course::kBlockMassKg, inertia);
      btRigidBody::btRigidBodyConstructionInfo info(course::kBlockMassKg, nullptr, box.get(),
                                                    inertia);
      info.m_startWorldTransform = ToBt(spawned[i].X_WB);
      info.m_friction = p.block_friction;
      info.m_restitution = 0.0;
      auto body = std::make_unique<btRigidBody>(info);
      if (p.allow_sleeping) {
        body->setSleepingThresholds(p.sleep_linear_speed_m_per_s, p.sleep_angular_speed_rad_per_s);
      } else {
        body->setActivationState(DISABLE_DEACTIVATION);
      }
      // Every contact of a block (with the table, a platform, a block, a
      // finger) is then anchored, and soft: PhysicsConfig.
      if (p.friction_anchors) {
        body->setCollisionFlags(body->getCollisionFlags() |
                                btCollisionObject::CF_HAS_FRICTION_ANCHOR);
      }
      if (p.block_contact_stiffness_N_per_m > 0.0) {
        body->setContactStiffnessAndDamping(p.block_contact_stiffness_N_per_m,
                                            p.block_contact_damping_N_s_per_m);
      }
      body->setUserIndex(kTagBlockBase + int(i));
      world->addRigidBody(body.get(), kGroupBlock, kGroupAll);
      shapes.push_back(std::move(box));
      blocks.push_back(std::move(body));
      block_names.push_back(spawned[i].name);
    }
    const std::size_t n = blocks.size();
    for (int a = 0; a < 2; ++a) {
      finger_contacts[a].assign(n, 0);
      grasped[a].assign(n, false);
    }
    out_of_play.assign(n, false);
    last_touch.assign(
        n, {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()});

    arms[0] = std::make_unique<LynxMultibody>(
        world.get(), model, Team::kRed, kGroupRed, kGroupAll & ~kGroupRed, kTagRedBase,
        p.link_friction, p.finger_friction, p.finger_torsional_friction_m, p.collision_margin_m);
    arms[1] = std::make_unique<LynxMultibody>(
        world.get(), model, Team::kBlue, kGroupBlue, kGroupAll & ~kGroupBlue, kTagBlueBase,
        p.link_friction, p.finger_friction, p.finger_torsional_friction_m, p.collision_margin_m);
    for (auto& arm : arms) arm->set_implicit_control(p.implicit_joint_control);
    steps_per_control = std::llround(config.control_period_s / p.time_step_s);
    settle_steps = std::llround(config.settle_time_s / p.time_step_s);
  }

  Eigen::Isometry3d TurntablePose(double t_world) const {
    return MakePose(RotZ(config.turntable.AngleAt(t_world)),
                    Eigen::Vector3d(0, 0, 0.5 * kTurntableHeightM));
  }

  std::vector<BlockState> TrueBlocks() const {
    std::vector<BlockState> out;
    out.reserve(blocks.size());
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      out.push_back({block_names[i], ToEigen(blocks[i]->getWorldTransform())});
    }
    return out;
  }

  void PhysicsStep() {
    const double dt = config.physics.time_step_s;
    // The kinematic turntable's pose at the end of the step; Bullet derives
    // its velocity for the step from the pose change (saveKinematicState).
    turntable->setWorldTransform(ToBt(TurntablePose(world_time() + dt)));
    for (auto& arm : arms) arm->ApplyControl(dt);
    world->stepSimulation(dt, 0, dt);
    ++step_count;
    // Bullet's articulated-body factorisation is that of the step just
    // taken; refreshed once a control period (until the first, M^-1 = 0 and
    // the laws are explicit).
    if (config.physics.implicit_joint_control && step_count % steps_per_control == 1) {
      for (auto& arm : arms) arm->UpdateInverseMass();
    }
    ScanContacts();
    const double t = match_time();
    if (t >= -1e-12) {
      for (auto& camera : cameras) {
        if (camera.FrameDue(t)) camera.Capture(t, TrueBlocks());
      }
    }
  }

  // SimConfig::knock, once its time has come.
  void Knock() {
    knocked = true;
    const double top_z = course::kTurntableTopZM + 0.5 * course::kBlockEdgeM;
    int best = -1;
    double best_r = -1.0;
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      const btVector3 p = blocks[i]->getWorldTransform().getOrigin();
      const double r = std::hypot(p.x(), p.y());
      const bool held = grasped[0][i] || grasped[1][i];
      if (held || r > course::kTurntableRadiusM || std::abs(p.z() - top_z) > 0.005) continue;
      if (r > best_r) best = int(i), best_r = r;
    }
    if (best < 0) return;
    btRigidBody& b = *blocks[std::size_t(best)];
    const btVector3 p = b.getWorldTransform().getOrigin();
    // Away from the axis; at the axis itself, along +x.
    const btVector3 out =
        best_r > 1e-9 ? btVector3(p.x(), p.y(), 0) / btScalar(best_r) : btVector3(1, 0, 0);
    const KnockConfig& k = config.knock;
    b.setLinearVelocity(b.getLinearVelocity() + out * btScalar(k.speed_m_per_s) +
                        btVector3(0, 0, btScalar(k.upward_m_per_s)));
    b.activate(true);
    events.push_back({match_time(), SimEventKind::kKnock, "", block_names[std::size_t(best)]});
  }

  void ScanContacts() {
    const double t = match_time();
    for (int a = 0; a < 2; ++a) std::fill(finger_contacts[a].begin(), finger_contacts[a].end(), 0);
    bool touching = false;
    const int num_manifolds = dispatcher->getNumManifolds();
    for (int m = 0; m < num_manifolds; ++m) {
      const btPersistentManifold* manifold = dispatcher->getManifoldByIndexInternal(m);
      bool contact = false;
      for (int k = 0; k < manifold->getNumContacts(); ++k) {
        contact |= manifold->getContactPoint(k).getDistance() <= kContactDistanceM;
      }
      if (!contact) continue;
      const ColliderTag a = Classify(manifold->getBody0()->getUserIndex());
      const ColliderTag b = Classify(manifold->getBody1()->getUserIndex());
      for (const auto& [self, other] : {std::pair{a, b}, std::pair{b, a}}) {
        if (self.kind != ColliderTag::kArm) continue;
        last_contact_s[self.team] = t;
        if (other.kind == ColliderTag::kArm && other.team != self.team) touching = true;
        if (other.kind == ColliderTag::kBlock) {
          last_touch[other.index][std::size_t(self.team)] = t;
          if (self.index == internal::kLeftFinger) finger_contacts[self.team][other.index] |= 1;
          if (self.index == internal::kRightFinger) finger_contacts[self.team][other.index] |= 2;
        }
      }
    }
    if (touching && !arms_touching) events.push_back({t, SimEventKind::kArmContact, "", ""});
    arms_touching = touching;
    for (int a = 0; a < 2; ++a) {
      for (std::size_t i = 0; i < blocks.size(); ++i) {
        const bool now = finger_contacts[a][i] == 3;
        if (now != grasped[a][i]) {
          events.push_back({t, now ? SimEventKind::kGrasp : SimEventKind::kRelease,
                            a == 0 ? "red" : "blue", block_names[i]});
          grasped[a][i] = now;
        }
      }
    }
    for (std::size_t i = 0; i < blocks.size(); ++i) {
      if (!out_of_play[i] && blocks[i]->getWorldTransform().getOrigin().z() < kOutOfPlayZ) {
        out_of_play[i] = true;
        events.push_back({t, SimEventKind::kOutOfPlay, "", block_names[i]});
      }
    }
  }
};

CourseSim::CourseSim(const SimConfig& config) {
  std::string why;
  if (!config.IsValid(&why)) throw std::invalid_argument("invalid simulation config: " + why);
  impl_ = std::make_unique<Impl>(config);
  impl_->Build();
  // Settle: the blocks fall from their spawn poses; the arms hold q = 0.
  for (std::int64_t k = 0; k < impl_->settle_steps; ++k) impl_->PhysicsStep();
  impl_->events.clear();  // nothing that happened while settling is news
}

CourseSim::~CourseSim() = default;

const SimConfig& CourseSim::config() const { return impl_->config; }
double CourseSim::time_s() const { return impl_->match_time(); }
bool CourseSim::match_over() const {
  return impl_->match_time() >= impl_->config.match_duration_s - 1e-9;
}

bool CourseSim::SetCommand(Team team, const JointCommand& command) {
  if (!command.q_ref.allFinite() || !command.qd_ref.allFinite() ||
      !std::isfinite(command.gripper_mm)) {
    return false;
  }
  const int a = TeamIndex(team);
  impl_->waypoints[a].clear();
  impl_->arms[a]->SetCommand(command);
  return true;
}

bool CourseSim::SetPositionInterpolated(Team team, const JointVector& q_target, double gripper_mm) {
  if (!q_target.allFinite() || !std::isfinite(gripper_mm)) return false;
  const int a = TeamIndex(team);
  const LynxModel& model = impl_->model;
  const JointVector goal = q_target.cwiseMax(model.lower_limits()).cwiseMin(model.upper_limits());
  impl_->waypoints[a] = CourseWaypoints(impl_->arms[a]->State().q, goal, gripper_mm);
  impl_->next_waypoint[a] = 0;
  return true;
}

bool CourseSim::Interpolating(Team team) const {
  const int a = TeamIndex(team);
  return impl_->next_waypoint[a] < impl_->waypoints[a].size();
}

const JointCommand& CourseSim::command(Team team) const {
  return impl_->arms[TeamIndex(team)]->command();
}

void CourseSim::Step() {
  if (!impl_->knocked && impl_->match_time() >= impl_->config.knock.t_s - 1e-9) impl_->Knock();
  for (int a = 0; a < 2; ++a) {
    if (impl_->next_waypoint[a] < impl_->waypoints[a].size()) {
      impl_->arms[a]->SetCommand(impl_->waypoints[a][impl_->next_waypoint[a]++]);
    }
  }
  for (std::int64_t k = 0; k < impl_->steps_per_control; ++k) impl_->PhysicsStep();
}

Observation CourseSim::Observe(Team team) {
  Observation o;
  o.t_s = impl_->match_time();
  o.team = team;
  o.own = TrueArmState(team);
  o.opponent = TrueArmState(team == Team::kRed ? Team::kBlue : Team::kRed);
  o.blocks = impl_->cameras[TeamIndex(team)].Deliver(o.t_s);
  o.collided = IsCollided(team);
  return o;
}

ArmState CourseSim::TrueArmState(Team team) const { return impl_->arms[TeamIndex(team)]->State(); }

std::vector<BlockState> CourseSim::TrueBlockStates() const { return impl_->TrueBlocks(); }

std::vector<Eigen::Matrix<double, 6, 1>> CourseSim::TrueBlockTwists() const {
  std::vector<Eigen::Matrix<double, 6, 1>> out;
  for (const auto& b : impl_->blocks) {
    Eigen::Matrix<double, 6, 1> v;
    v << ToEigen(b->getLinearVelocity()), ToEigen(b->getAngularVelocity());
    out.push_back(v);
  }
  return out;
}

std::vector<bool> CourseSim::BlocksAsleep() const {
  std::vector<bool> out;
  for (const auto& b : impl_->blocks) out.push_back(b->getActivationState() == ISLAND_SLEEPING);
  return out;
}

std::vector<BodyPose> CourseSim::BodyPoses() const {
  std::vector<BodyPose> out;
  const Eigen::Vector3d block_half = Eigen::Vector3d::Constant(0.5 * course::kBlockEdgeM);
  for (const BlockState& b : impl_->TrueBlocks()) out.push_back({b.name, b.X_WB, block_half});
  for (int a = 0; a < 2; ++a) {
    const LynxMultibody& arm = *impl_->arms[a];
    const std::string prefix = a == 0 ? "red/" : "blue/";
    for (int link = -1; link < internal::kNumMultibodyLinks; ++link) {
      out.push_back({prefix + arm.collider_names()[std::size_t(link + 1)], arm.ColliderPose(link),
                     arm.ColliderHalfExtents(link)});
    }
  }
  return out;
}

std::vector<std::array<double, 2>> CourseSim::LastArmTouches() const { return impl_->last_touch; }

bool CourseSim::IsCollided(Team team) const {
  return impl_->match_time() - impl_->last_contact_s[TeamIndex(team)] < kCollidedWindowS;
}

const std::vector<SimEvent>& CourseSim::events() const { return impl_->events; }

double CourseSim::TurntableRate() const {
  return impl_->config.turntable.RateAt(impl_->world_time());
}

double CourseSim::TurntableAngle() const {
  return impl_->config.turntable.AngleAt(impl_->world_time());
}

MatchScore CourseSim::Score(const RefereeOptions& options) const {
  return ScoreMatch(impl_->TrueBlocks(), options);
}

}  // namespace lynxstack::sim
