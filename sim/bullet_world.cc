#include "bullet_world.h"

#include <BulletCollision/BroadphaseCollision/btAxisSweep3.h>
#include <BulletCollision/CollisionShapes/btCollisionShape.h>
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>

namespace lynxstack::sim::internal {

std::unique_ptr<btBroadphaseInterface> MakeCourseBroadphase() {
  // 16-bit quantisation: 12 m / 65535 = 0.18 mm in x and y, 0.09 mm in z.
  // The course has about 40 collision objects; 256 handles leave room.
  constexpr unsigned short kMaxHandles = 256;
  return std::make_unique<btAxisSweep3>(btVector3(-6.0, -6.0, -3.0), btVector3(6.0, 6.0, 3.0),
                                        kMaxHandles);
}

void CourseDynamicsWorld::updateAabbs() {
  const bool full = m_collisionObjects.size() != objects_at_full_update_;
  for (int i = 0; i < m_collisionObjects.size(); ++i) {
    btCollisionObject* object = m_collisionObjects[i];
    if (!full && (object->isStaticObject() || !object->isActive())) continue;
    const btCollisionShape* shape = object->getCollisionShape();
    btVector3 lo, hi;
    shape->getAabb(object->getWorldTransform(), lo, hi);
    // As Bullet's updateSingleAabb: a dynamic rigid body's box also covers
    // its predicted pose (Bullet's continuous collision uses it).
    if (getDispatchInfo().m_useContinuous &&
        object->getInternalType() == btCollisionObject::CO_RIGID_BODY &&
        !object->isStaticOrKinematicObject()) {
      btVector3 lo2, hi2;
      shape->getAabb(object->getInterpolationWorldTransform(), lo2, hi2);
      lo.setMin(lo2);
      hi.setMax(hi2);
    }
    const btScalar pad = shape->getContactBreakingThreshold(gContactBreakingThreshold);
    const btVector3 padding(pad, pad, pad);
    m_broadphasePairCache->setAabb(object->getBroadphaseHandle(), lo - padding, hi + padding,
                                   m_dispatcher1);
  }
  objects_at_full_update_ = m_collisionObjects.size();
}

void IslandSolver::solveMultiBodyGroup(btCollisionObject** bodies, int num_bodies,
                                       btPersistentManifold** manifolds, int num_manifolds,
                                       btTypedConstraint** constraints, int num_constraints,
                                       btMultiBodyConstraint** multibody_constraints,
                                       int num_multibody_constraints,
                                       const btContactSolverInfo& info, btIDebugDraw* debug_drawer,
                                       btDispatcher* dispatcher) {
  ++islands_solved_;
  bool uncoupled = num_constraints == 0 && num_multibody_constraints == 0;
  for (int m = 0; uncoupled && m < num_manifolds; ++m) {
    uncoupled = manifolds[m]->getNumContacts() == 0 ||
                manifolds[m]->getBody0()->isStaticOrKinematicObject() ||
                manifolds[m]->getBody1()->isStaticOrKinematicObject();
  }
  btContactSolverInfo island_info = info;
  if (uncoupled) {
    ++uncoupled_islands_solved_;
    island_info.m_leastSquaresResidualThreshold = uncoupled_residual_m2_per_s2_;
  }
  solving_uncoupled_ = uncoupled;
  btMultiBodyConstraintSolver::solveMultiBodyGroup(
      bodies, num_bodies, manifolds, num_manifolds, constraints, num_constraints,
      multibody_constraints, num_multibody_constraints, island_info, debug_drawer, dispatcher);
  solving_uncoupled_ = false;
}

btScalar IslandSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                            int num_bodies, btPersistentManifold** manifolds,
                                            int num_manifolds, btTypedConstraint** constraints,
                                            int num_constraints, const btContactSolverInfo& info,
                                            btIDebugDraw* debug_drawer) {
  ++sweeps_;
  if (solving_uncoupled_) ++uncoupled_sweeps_;
  return btMultiBodyConstraintSolver::solveSingleIteration(iteration, bodies, num_bodies, manifolds,
                                                           num_manifolds, constraints,
                                                           num_constraints, info, debug_drawer);
}

}  // namespace lynxstack::sim::internal
