#include "box_cylinder_collision.h"

#include <btBulletDynamicsCommon.h>
#include <gtest/gtest.h>

#include <memory>
#include <vector>

namespace lynxstack::sim::internal {
namespace {

constexpr double kRadiusM = 0.100, kHalfHeightM = 0.025, kBlockHalfEdgeM = 0.010,
                 kShapeMarginM = 0.0005;

// A static cylinder (the turntable: top at z = 0.05 m) and one 20 mm block,
// with the box-cylinder contacts registered. cylinder_first decides which
// of the two is body 0 of their pair (Bullet orders a pair by creation).
struct TableWorld {
  btDefaultCollisionConfiguration config;
  BoxCylinderCreateFunc box_cylinder{false}, cylinder_box{true};
  btCollisionDispatcher dispatcher{&config};
  btDbvtBroadphase broadphase;
  btSequentialImpulseConstraintSolver solver;
  btDiscreteDynamicsWorld world{&dispatcher, &broadphase, &solver, &config};
  btCylinderShapeZ cylinder_shape{btVector3(kRadiusM, kRadiusM, kHalfHeightM)};
  btBoxShape box_shape{btVector3(kBlockHalfEdgeM, kBlockHalfEdgeM, kBlockHalfEdgeM)};
  std::unique_ptr<btRigidBody> table, block;

  TableWorld(const btTransform& X_WB, bool cylinder_first) {
    dispatcher.registerCollisionCreateFunc(BOX_SHAPE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE,
                                           &box_cylinder);
    dispatcher.registerCollisionCreateFunc(CYLINDER_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE,
                                           &cylinder_box);
    world.setGravity(btVector3(0, 0, -9.81));
    cylinder_shape.setMargin(kShapeMarginM);
    box_shape.setMargin(kShapeMarginM);
    btRigidBody::btRigidBodyConstructionInfo table_info(0.0, nullptr, &cylinder_shape);
    table_info.m_startWorldTransform.setIdentity();
    table_info.m_startWorldTransform.setOrigin(btVector3(0, 0, kHalfHeightM));
    btVector3 inertia;
    box_shape.calculateLocalInertia(0.0073, inertia);
    btRigidBody::btRigidBodyConstructionInfo block_info(0.0073, nullptr, &box_shape, inertia);
    block_info.m_startWorldTransform = X_WB;
    table = std::make_unique<btRigidBody>(table_info);
    block = std::make_unique<btRigidBody>(block_info);
    block->setActivationState(DISABLE_DEACTIVATION);
    if (cylinder_first) world.addRigidBody(table.get());
    world.addRigidBody(block.get());
    if (!cylinder_first) world.addRigidBody(table.get());
  }
  ~TableWorld() {
    world.removeRigidBody(block.get());
    world.removeRigidBody(table.get());
  }
  void Run(double seconds) {
    for (int k = 0; k < int(seconds / 0.004); ++k) world.stepSimulation(0.004, 0, 0.004);
  }
  const btPersistentManifold* Manifold() {
    return dispatcher.getNumManifolds() > 0 ? dispatcher.getManifoldByIndexInternal(0) : nullptr;
  }
};

btTransform Pose(double yaw, const btVector3& p) {
  return btTransform(btQuaternion(btVector3(0, 0, 1), yaw), p);
}

// A block resting on the top face, in either pair order: four contact
// points, at its four bottom corners, normal along z, on the face's plane;
// the block at rest at 60 mm, turned by less than a milliradian.
TEST(BoxCylinderCollision, RestingBlockHasItsFourBottomCorners) {
  for (const bool cylinder_first : {true, false}) {
    SCOPED_TRACE(cylinder_first ? "cylinder is body 0" : "box is body 0");
    TableWorld w(Pose(0.4, btVector3(0.05, 0.02, 0.0605)), cylinder_first);
    w.Run(1.0);
    const btTransform& X_WB = w.block->getWorldTransform();
    EXPECT_NEAR(X_WB.getOrigin().z(), 0.060, 1e-4);
    EXPECT_NEAR(X_WB.getRotation().getAngle(), 0.4, 1e-3);  // it turned 0.2 mrad landing
    const btPersistentManifold* m = w.Manifold();
    ASSERT_NE(m, nullptr);
    ASSERT_EQ(m->getNumContacts(), 4);
    const bool table_is_0 = m->getBody0() == w.table.get();
    for (int k = 0; k < 4; ++k) {
      const btManifoldPoint& p = m->getContactPoint(k);
      const btVector3 on_block = table_is_0 ? p.getPositionWorldOnB() : p.getPositionWorldOnA();
      const btVector3 on_table = table_is_0 ? p.getPositionWorldOnA() : p.getPositionWorldOnB();
      const btVector3 corner_B = X_WB.inverse() * on_block;
      EXPECT_NEAR(std::abs(corner_B.x()), kBlockHalfEdgeM, 1e-6);
      EXPECT_NEAR(std::abs(corner_B.y()), kBlockHalfEdgeM, 1e-6);
      EXPECT_NEAR(corner_B.z(), -kBlockHalfEdgeM, 1e-6);
      EXPECT_NEAR(on_table.z(), 0.050, 1e-9);
      EXPECT_NEAR(std::abs(p.m_normalWorldOnB.z()), 1.0, 1e-12);
      EXPECT_LT(p.getDistance(), 1e-4);
    }
  }
}

// Over the rim the corners are not the contact: GJK decides. A block with
// its centre 5 mm inside the rim (half of it overhanging) stays on the
// table; one with its centre 5 mm outside tips over the rim and falls.
TEST(BoxCylinderCollision, OverTheRimGjkDecides) {
  for (const bool cylinder_first : {true, false}) {
    SCOPED_TRACE(cylinder_first ? "cylinder is body 0" : "box is body 0");
    TableWorld inside(Pose(0.0, btVector3(kRadiusM - 0.005, 0.0, 0.0605)), cylinder_first);
    inside.Run(2.0);
    EXPECT_NEAR(inside.block->getWorldTransform().getOrigin().z(), 0.060, 5e-4);
    TableWorld outside(Pose(0.0, btVector3(kRadiusM + 0.005, 0.0, 0.0605)), cylinder_first);
    outside.Run(2.0);
    EXPECT_LT(outside.block->getWorldTransform().getOrigin().z(), 0.0);
  }
}

}  // namespace
}  // namespace lynxstack::sim::internal
