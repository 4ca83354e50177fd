#include "box_cylinder_collision.h"

#include <BulletCollision/CollisionDispatch/btActivatingCollisionAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btCollisionDispatcher.h>
#include <BulletCollision/CollisionDispatch/btCollisionObjectWrapper.h>
#include <BulletCollision/CollisionDispatch/btConvexConvexAlgorithm.h>
#include <BulletCollision/CollisionDispatch/btManifoldResult.h>
#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>

namespace lynxstack::sim::internal {
namespace {

// Deeper than this into the top face, the corners are not trusted to be
// the contact (a fast fall that overshot): GJK and EPA decide.
constexpr btScalar kMaxFaceDepthM = 0.002;

class BoxCylinderAlgorithm : public btActivatingCollisionAlgorithm {
 public:
  BoxCylinderAlgorithm(const btCollisionAlgorithmConstructionInfo& info,
                       const btCollisionObjectWrapper* body0, const btCollisionObjectWrapper* body1,
                       bool swapped, btConvexPenetrationDepthSolver* penetration_solver)
      : btActivatingCollisionAlgorithm(info, body0, body1), swapped_(swapped) {
    manifold_ =
        m_dispatcher->getNewManifold(body0->getCollisionObject(), body1->getCollisionObject());
    void* memory = m_dispatcher->allocateCollisionAlgorithm(sizeof(btConvexConvexAlgorithm));
    fallback_ =
        new (memory) btConvexConvexAlgorithm(manifold_, info, body0, body1, penetration_solver,
                                             /*numPerturbationIterations=*/0,
                                             /*minimumPointsPerturbationThreshold=*/3);
  }

  ~BoxCylinderAlgorithm() override {
    fallback_->~btConvexConvexAlgorithm();
    m_dispatcher->freeCollisionAlgorithm(fallback_);
    m_dispatcher->releaseManifold(manifold_);
  }

  void processCollision(const btCollisionObjectWrapper* body0,
                        const btCollisionObjectWrapper* body1,
                        const btDispatcherInfo& dispatch_info, btManifoldResult* result) override {
    result->setPersistentManifold(manifold_);
    if (!AddTopFaceContacts(swapped_ ? body1 : body0, swapped_ ? body0 : body1, result)) {
      fallback_->processCollision(body0, body1, dispatch_info, result);
    }
    result->refreshContactPoints();
  }

  btScalar calculateTimeOfImpact(btCollisionObject*, btCollisionObject*, const btDispatcherInfo&,
                                 btManifoldResult*) override {
    return 1.0;  // no continuous collision in the course
  }

  void getAllContactManifolds(btManifoldArray& manifolds) override {
    manifolds.push_back(manifold_);
  }

 private:
  // The corner contacts, if the box is over the flat top face; false (and
  // nothing added) if not.
  bool AddTopFaceContacts(const btCollisionObjectWrapper* box_wrap,
                          const btCollisionObjectWrapper* cylinder_wrap,
                          btManifoldResult* result) const {
    const auto* cylinder = static_cast<const btCylinderShape*>(cylinder_wrap->getCollisionShape());
    if (cylinder->getUpAxis() != 2) return false;
    const auto* box = static_cast<const btBoxShape*>(box_wrap->getCollisionShape());
    const btTransform& X_WC = cylinder_wrap->getWorldTransform();
    const btTransform X_CB = X_WC.inverseTimes(box_wrap->getWorldTransform());
    const btVector3 h = box->getHalfExtentsWithMargin();
    const btVector3 c = cylinder->getHalfExtentsWithMargin();
    // The top face is flat out to the radius less the margin, which rounds
    // the rim.
    const btScalar flat_radius = c.x() - cylinder->getMargin();
    const btScalar top_z = c.z();
    btVector3 corners_C[8];
    btScalar lowest_z = BT_LARGE_FLOAT;
    for (int k = 0; k < 8; ++k) {
      const btVector3 corner_B((k & 1 ? 1 : -1) * h.x(), (k & 2 ? 1 : -1) * h.y(),
                               (k & 4 ? 1 : -1) * h.z());
      corners_C[k] = X_CB * corner_B;
      const btScalar x = corners_C[k].x(), y = corners_C[k].y();
      if (x * x + y * y > flat_radius * flat_radius) return false;
      lowest_z = btMin(lowest_z, corners_C[k].z());
    }
    if (lowest_z < top_z - kMaxFaceDepthM) return false;
    // Bullet's convention: the normal is on body 1, pointing at body 0; the
    // point is on body 1.
    const btVector3 up_W = X_WC.getBasis().getColumn(2);
    const btScalar threshold = manifold_->getContactBreakingThreshold();
    for (const btVector3& corner_C : corners_C) {
      const btScalar depth = corner_C.z() - top_z;
      if (depth >= threshold) continue;
      if (swapped_) {
        result->addContactPoint(-up_W, X_WC * corner_C, depth);
      } else {
        result->addContactPoint(up_W, X_WC * btVector3(corner_C.x(), corner_C.y(), top_z), depth);
      }
    }
    return true;
  }

  bool swapped_;  // body 0 is the cylinder
  btPersistentManifold* manifold_ = nullptr;
  btConvexConvexAlgorithm* fallback_ = nullptr;
};

// The dispatcher's pool holds algorithms up to the largest of Bullet's
// defaults, btConvexConvexAlgorithm among them.
static_assert(sizeof(BoxCylinderAlgorithm) <= sizeof(btConvexConvexAlgorithm));

}  // namespace

btCollisionAlgorithm* BoxCylinderCreateFunc::CreateCollisionAlgorithm(
    btCollisionAlgorithmConstructionInfo& info, const btCollisionObjectWrapper* body0,
    const btCollisionObjectWrapper* body1) {
  void* memory = info.m_dispatcher1->allocateCollisionAlgorithm(sizeof(BoxCylinderAlgorithm));
  return new (memory) BoxCylinderAlgorithm(info, body0, body1, m_swapped, &penetration_solver);
}

}  // namespace lynxstack::sim::internal
