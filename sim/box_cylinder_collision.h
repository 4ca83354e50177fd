#pragma once

// Contacts between a box and a z-axis cylinder (a block, or an arm link, on
// the turntable), as Bullet's box-box detector makes them between a block
// and a platform: where the box is over the cylinder's flat top face, each
// of its corners within the contact breaking threshold of the face's plane
// is a contact point, normal +z of the cylinder, at the depth of the corner
// below the plane. A block resting flat gets its four bottom corners every
// step. Anywhere else (a corner past the flat top's rim, or the box more
// than 2 mm into the face) Bullet's GJK convex-convex algorithm makes the
// contacts, into the same manifold.
//
// Why: GJK on a resting face-to-face contact found one arbitrary point of
// the face a step (the manifold kept four) and cost 11.5 thousand
// instructions a pair and step, 12 % of a match with the arms idle; the
// corners, with the manifold's bookkeeping, cost 3.5 thousand.

#include <BulletCollision/CollisionDispatch/btCollisionCreateFunc.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>

namespace lynxstack::sim::internal {

// Register with btCollisionDispatcher::registerCollisionCreateFunc for
// (BOX_SHAPE_PROXYTYPE, CYLINDER_SHAPE_PROXYTYPE) and, with `swapped`, for
// (CYLINDER_SHAPE_PROXYTYPE, BOX_SHAPE_PROXYTYPE). Must outlive the
// dispatcher's algorithms.
struct BoxCylinderCreateFunc : public btCollisionAlgorithmCreateFunc {
  explicit BoxCylinderCreateFunc(bool swapped) { m_swapped = swapped; }
  btCollisionAlgorithm* CreateCollisionAlgorithm(btCollisionAlgorithmConstructionInfo& info,
                                                 const btCollisionObjectWrapper* body0,
                                                 const btCollisionObjectWrapper* body1) override;

  btGjkEpaPenetrationDepthSolver penetration_solver;  // for the GJK fallback
};

}  // namespace lynxstack::sim::internal
