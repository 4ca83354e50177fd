#include "lynxstack/estimators/turntable_fit_options.h"

#include "lynxstack/core/field_check.h"

namespace lynxstack::estimators {

bool TurntableFitOptions::IsValid(std::string* why) const {
  FieldCheck check(why);
  check.Greater("position_sigma_m", position_sigma_m, 0.0)
      .Finite("position_sigma_m", position_sigma_m)
      .Greater("yaw_sigma_rad", yaw_sigma_rad, 0.0)
      .Finite("yaw_sigma_rad", yaw_sigma_rad)
      .That(!fixed_center_m || fixed_center_m->allFinite(), "fixed_center_m: must be finite")
      .Greater("robust_scale_sigma", robust_scale_sigma, 0.0)
      .Greater("outlier_threshold_sigma", outlier_threshold_sigma, 0.0)
      .AtLeast("min_motion_m", min_motion_m, 0.0)
      .Finite("min_motion_m", min_motion_m)
      .AtLeast("min_motion_yaw_rad", min_motion_yaw_rad, 0.0)
      .Finite("min_motion_yaw_rad", min_motion_yaw_rad)
      .AtLeast("min_samples_per_block", min_samples_per_block, 3)
      .AtLeast("left_min_samples", left_min_samples, 1)
      .Greater("max_relative_omega_std", max_relative_omega_std, 0.0)
      .AtLeast("max_iterations", max_iterations, 1);
  return check.ok();
}

}  // namespace lynxstack::estimators
