#include "bullet_world.h"

#include <BulletCollision/BroadphaseCollision/btOverlappingPairCache.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace lynxstack::sim::internal {
namespace {

constexpr double kHalfEdgeM = 0.010;  // a course block
constexpr double kMarginM = 0.0005;

// A static plate (top at z = 0) and 20 mm boxes placed on it, in the
// course's world and solver.
struct PlateWorld {
  btDefaultCollisionConfiguration config;
  btCollisionDispatcher dispatcher{&config};
  std::unique_ptr<btBroadphaseInterface> broadphase = MakeCourseBroadphase();
  IslandSolver solver{1e-8};
  CourseDynamicsWorld world{&dispatcher, broadphase.get(), &solver, &config};
  std::vector<std::unique_ptr<btCollisionShape>> shapes;
  std::vector<std::unique_ptr<btRigidBody>> bodies;

  PlateWorld() {
    world.setGravity(btVector3(0, 0, -9.81));
    world.getSolverInfo().m_numIterations = 25;
    world.getSolverInfo().m_minimumSolverBatchSize = 1;
    Add(0.0, btVector3(0.05, 0.05, 0.005), btVector3(0, 0, -0.005));
  }
  ~PlateWorld() {
    for (auto& b : bodies) world.removeRigidBody(b.get());
  }
  btRigidBody* Add(double mass, const btVector3& half, const btVector3& centre) {
    auto shape = std::make_unique<btBoxShape>(half);
    shape->setMargin(kMarginM);
    btVector3 inertia(0, 0, 0);
    if (mass > 0) shape->calculateLocalInertia(mass, inertia);
    btRigidBody::btRigidBodyConstructionInfo info(mass, nullptr, shape.get(), inertia);
    info.m_startWorldTransform.setIdentity();
    info.m_startWorldTransform.setOrigin(centre);
    bodies.push_back(std::make_unique<btRigidBody>(info));
    if (mass > 0) bodies.back()->setActivationState(DISABLE_DEACTIVATION);
    world.addRigidBody(bodies.back().get());
    shapes.push_back(std::move(shape));
    return bodies.back().get();
  }
  btRigidBody* AddBlock(double x, double z) {
    return Add(0.0073, btVector3(kHalfEdgeM, kHalfEdgeM, kHalfEdgeM), btVector3(x, 0, z));
  }
  bool Paired(btRigidBody* a, btRigidBody* b) {
    return world.getPairCache()->findPair(a->getBroadphaseHandle(), b->getBroadphaseHandle()) !=
           nullptr;
  }
};

// Two objects are paired exactly when they are within their contact
// breaking thresholds (a block's: 0.35 mm, plus up to 0.18 mm of the
// broadphase's quantisation): blocks 1.5 mm apart are not (with Bullet's
// own padding of 2 cm a box and 5 cm of tree fattening, they were), blocks
// 0.1 mm apart are, and so is each block with the plate it rests on.
TEST(CourseDynamicsWorld, PairsOnlyObjectsThatCanTouch) {
  PlateWorld w;
  const double z = kHalfEdgeM;
  btRigidBody* a = w.AddBlock(0.0, z);
  btRigidBody* b = w.AddBlock(0.0215, z);   // 1.5 mm gap
  btRigidBody* c = w.AddBlock(-0.0201, z);  // 0.1 mm gap
  w.world.stepSimulation(0.004, 0, 0.004);
  btRigidBody* plate = w.bodies[0].get();
  EXPECT_TRUE(w.Paired(a, plate));
  EXPECT_TRUE(w.Paired(b, plate));
  EXPECT_TRUE(w.Paired(c, plate));
  EXPECT_FALSE(w.Paired(a, b));
  EXPECT_TRUE(w.Paired(a, c));
  EXPECT_FALSE(w.Paired(b, c));
  EXPECT_LT(a->getBroadphaseHandle()->m_aabbMax.x() - a->getBroadphaseHandle()->m_aabbMin.x(),
            2 * kHalfEdgeM + 0.002);
}

// Bodies that touch only static ones are uncoupled islands, which stop
// sweeping once converged; a two-block stack is one coupled island, which
// runs all 25 sweeps. Either way a block dropped 5 mm comes to rest on
// what is under it, the contacts found in time by the tight boxes.
TEST(IslandSolver, UncoupledAndCoupledIslands) {
  PlateWorld w;
  btRigidBody* lone_a = w.AddBlock(-0.03, kHalfEdgeM + 0.005);
  btRigidBody* lone_b = w.AddBlock(0.03, kHalfEdgeM + 0.005);
  btRigidBody* bottom = w.AddBlock(0.0, kHalfEdgeM);
  btRigidBody* top = w.AddBlock(0.0, 3 * kHalfEdgeM + 0.005);
  for (int k = 0; k < 250; ++k) w.world.stepSimulation(0.004, 0, 0.004);
  for (const btRigidBody* body : {lone_a, lone_b, bottom}) {
    EXPECT_NEAR(body->getWorldTransform().getOrigin().z(), kHalfEdgeM, 1e-4);
  }
  EXPECT_NEAR(top->getWorldTransform().getOrigin().z(), 3 * kHalfEdgeM, 2e-4);
  const long islands = w.solver.islands_solved(), uncoupled = w.solver.uncoupled_islands_solved();
  // After the drop (about 30 steps), 3 islands a step: the two lone blocks
  // uncoupled, the stack coupled.
  EXPECT_GT(islands, 3 * 200);
  EXPECT_GT(uncoupled, 2 * 200);
  EXPECT_LT(uncoupled, islands - 200);
  // One more step at rest: one more coupled island (the stack, 25 sweeps)
  // and two uncoupled ones, converged in a few.
  const long coupled_before = islands - uncoupled;
  const long sweeps = w.solver.sweeps(), uncoupled_sweeps = w.solver.uncoupled_sweeps();
  w.world.stepSimulation(0.004, 0, 0.004);
  EXPECT_EQ(w.solver.islands_solved() - w.solver.uncoupled_islands_solved(), coupled_before + 1);
  EXPECT_EQ(w.solver.uncoupled_islands_solved(), uncoupled + 2);
  const long new_uncoupled_sweeps = w.solver.uncoupled_sweeps() - uncoupled_sweeps;
  EXPECT_EQ(w.solver.sweeps() - sweeps - new_uncoupled_sweeps, 25);
  EXPECT_GE(new_uncoupled_sweeps, 2);
  EXPECT_LE(new_uncoupled_sweeps, 2 * 8);
}

}  // namespace
}  // namespace lynxstack::sim::internal
