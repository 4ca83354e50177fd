#include "lynxstack/control/turntable_prediction.h"

#include <cmath>

namespace lynxstack::control {

ocp::TurntableBlockMotion BlockMotionInBase(const estimators::TurntableEstimate& estimate,
                                            const estimators::BlockTrack& track,
                                            const Eigen::Isometry3d& X_BW) {
  const double beta = std::atan2(X_BW.linear()(1, 0), X_BW.linear()(0, 0));
  const Eigen::Vector3d c_B =
      X_BW * Eigen::Vector3d(estimate.center_m.x(), estimate.center_m.y(), estimate.height_m);
  return ocp::TurntableBlockMotion(c_B.head<2>(), estimate.omega_rad_per_s, track.radius_m,
                                   track.phase_rad + beta, track.yaw_rad + beta, c_B.z(),
                                   estimate.t_ref_s);
}

}  // namespace lynxstack::control
