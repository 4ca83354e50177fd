#pragma once

// Offline fit of the turntable model (turntable_model.h) to a whole log of
// timestamped block poses, on Ceres.
//
// Residuals are scaled by the measurement sigmas, so the cost is a
// chi-square and ceres::Covariance gives the parameters' covariance in
// physical units: position residuals (p_model - p_obs) / sigma_p on x, y, z,
// yaw residuals WrapQuarterTurn(yaw_model - yaw_obs) / sigma_yaw.
//
// Steps: (1) keep the blocks that move (the others are not on the table);
// (2) a closed-form start: omega from the blocks' yaw rates (or chords), the
// centre from the chords' normals, radii, phases and yaws by circular means;
// (3) a Cauchy-robust solve; (4) samples beyond outlier_threshold_sigma are
// outliers, and a block whose samples are all outliers from some time on
// left the table then (picked up, knocked off); (5) a plain
// least-squares solve on what is left, and its covariance, scaled by the
// reduced chi-square when the sigmas are not trusted.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/core/course_world.h"
#include "lynxstack/estimators/turntable_fit_options.h"
#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::estimators {

enum class FitStatus {
  kOk,
  kTooFewSamples,    // not enough samples on moving blocks
  kNoMovingBlocks,   // nothing in the log is on a turning table
  kNotIdentifiable,  // the arc is too short to pin the rate down
  kSolverFailed,
  kInvalidInput,  // options not valid, or samples not finite
};

const char* ToString(FitStatus status);

struct BlockFitReport {
  std::string name;
  bool on_table = false;  // false: it did not move, so it was left out
  int samples = 0;        // samples of this block in the input
  int samples_used = 0;
  int outliers = 0;  // rejected as outliers (not counting after leaving)
  bool left_table = false;
  double left_at_s = 0.0;
  double radius_m = 0.0;
  double radius_std_m = 0.0;
  double phase_rad = 0.0;
  double yaw_rad = 0.0;
};

struct TurntableFitResult {
  FitStatus status = FitStatus::kInvalidInput;
  std::string message;
  std::vector<std::string> warnings;
  TurntableEstimate estimate;
  double omega_std_rad_per_s = 0.0;
  Eigen::Vector2d center_std_m = Eigen::Vector2d::Zero();
  double height_std_m = 0.0;
  // Covariance of (omega, c_x, c_y, h), physical units.
  Eigen::Matrix4d global_covariance = Eigen::Matrix4d::Zero();
  std::vector<BlockFitReport> blocks;
  int samples_used = 0;
  int outliers = 0;
  double position_residual_rms_m = 0.0;
  double yaw_residual_rms_rad = 0.0;
  double reduced_chi_square = 0.0;
  int iterations = 0;
  double solve_time_s = 0.0;  // wall time of the call

  bool ok() const { return status == FitStatus::kOk; }
  // One line, as the planners' SolverSummary::BriefReport: "ok: omega
  // 0.5003 +/- 0.0012 rad/s, 5 blocks, 1200 samples (3 outliers), chi2/dof
  // 1.02, 6 iterations, 12.3 ms", and the message when not ok().
  std::string BriefReport() const;
};

// Never throws; bad input gives a status and a message.
TurntableFitResult FitTurntable(const std::vector<BlockSample>& samples,
                                const TurntableFitOptions& options = {});

}  // namespace lynxstack::estimators
