#pragma once

// Bullet's multibody world and constraint solver with two changes, so that
// its simulation islands are the groups of bodies that can touch, and each
// island is solved with the iterations its coupling needs.
//
// Bullet's islands are the connected components of the broadphase's pairs,
// not of contacts. Bullet pads every bounding box by its global contact
// breaking threshold (2 cm, sized for metre-scale bodies) and its dynamic
// AABB tree fattens moving boxes by a further 5 cm: on 20 mm blocks that
// paired every block with its neighbours and with the arms, and the whole
// course was one island, solved at the iterations a 9-block tower needs.

#include <BulletCollision/BroadphaseCollision/btBroadphaseInterface.h>
#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>
#include <BulletDynamics/Featherstone/btMultiBodyDynamicsWorld.h>

#include <memory>

namespace lynxstack::sim::internal {

// A sweep-and-prune broadphase over the course's volume (12 x 12 x 6 m
// about the origin, quantised to 0.2 mm, rounding outwards): its pairs are
// exactly the overlapping boxes, with no fattening.
std::unique_ptr<btBroadphaseInterface> MakeCourseBroadphase();

// Pads each collision object's box by its own contact breaking threshold,
// the distance within which Bullet generates its contact points
// (btCollisionShape::getContactBreakingThreshold; 0.35 mm for a block):
// two objects pair exactly when a contact between them could be made.
// Static objects' boxes are computed once (again whenever objects are added
// or removed); sleeping bodies do not move.
class CourseDynamicsWorld : public btMultiBodyDynamicsWorld {
 public:
  using btMultiBodyDynamicsWorld::btMultiBodyDynamicsWorld;
  void updateAabbs() override;

 private:
  int objects_at_full_update_ = -1;
};

// Solves every island on its own (the world's m_minimumSolverBatchSize must
// be 1), with the world's m_numIterations at most. An island with no joint
// constraint in which no two dynamic bodies touch, every contact being with
// a static or kinematic body, is a set of independent bodies, each a small
// problem of its own contact points, on which the sweeps converge in a few
// iterations: it stops once a sweep's velocity corrections, summed in
// squares over its rows, fall below `uncoupled_residual_m2_per_s2` (Bullet's
// least-squares residual). Every other island (a stack, an arm with what it
// touches) runs all its iterations: there the sweeps converge slowly, and a
// small correction does not mean a small error.
class IslandSolver : public btMultiBodyConstraintSolver {
 public:
  explicit IslandSolver(double uncoupled_residual_m2_per_s2)
      : uncoupled_residual_m2_per_s2_(uncoupled_residual_m2_per_s2) {}

  void solveMultiBodyGroup(btCollisionObject** bodies, int num_bodies,
                           btPersistentManifold** manifolds, int num_manifolds,
                           btTypedConstraint** constraints, int num_constraints,
                           btMultiBodyConstraint** multibody_constraints,
                           int num_multibody_constraints, const btContactSolverInfo& info,
                           btIDebugDraw* debug_drawer, btDispatcher* dispatcher) override;

  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int num_bodies,
                                btPersistentManifold** manifolds, int num_manifolds,
                                btTypedConstraint** constraints, int num_constraints,
                                const btContactSolverInfo& info,
                                btIDebugDraw* debug_drawer) override;

  // Islands solved so far, and the Gauss-Seidel sweeps they took; of them,
  // the uncoupled ones.
  long islands_solved() const { return islands_solved_; }
  long sweeps() const { return sweeps_; }
  long uncoupled_islands_solved() const { return uncoupled_islands_solved_; }
  long uncoupled_sweeps() const { return uncoupled_sweeps_; }

 private:
  double uncoupled_residual_m2_per_s2_;
  bool solving_uncoupled_ = false;
  long islands_solved_ = 0, sweeps_ = 0;
  long uncoupled_islands_solved_ = 0, uncoupled_sweeps_ = 0;
};

}  // namespace lynxstack::sim::internal
