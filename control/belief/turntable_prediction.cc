#include "lynxstack/control/belief/turntable_prediction.h"

#include <cmath>

namespace lynxstack::control {

ocp::TurntableBlockMotion BlockMotionInBase(const estimators::TurntableEstimate& estimate,
                                            const estimators::BlockTrack& track,
                                            const Eigen::Isometry3d& X_BW) {
  // The same motion seen from the base: the centre moved, the phase and
  // the yaw turned by the base's heading beta in the world.
  const double beta = std::atan2(X_BW.linear()(1, 0), X_BW.linear()(0, 0));
  const Eigen::Vector3d c_B =
      X_BW * Eigen::Vector3d(estimate.center_m.x(), estimate.center_m.y(), estimate.height_m);
  TurntableMotion m_B = estimate.Motion(track);
  m_B.center_m = c_B.head<2>();
  m_B.phase_at_ref_rad = track.phase_rad + beta;
  m_B.yaw_at_ref_rad = track.yaw_rad + beta;
  m_B.height_m = c_B.z();
  return ocp::TurntableBlockMotion(m_B);
}

}  // namespace lynxstack::control
