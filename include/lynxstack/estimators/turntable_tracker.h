#pragma once

// Online turntable tracker: the turntable model (turntable_model.h) fitted
// on a sliding window of the latest samples, warm-started from the previous
// estimate, on Ceres. What the policies use.
//
// Update(samples) appends the new samples, drops those older than the
// window, gates each new sample against the current prediction (rejected
// beyond gate_sigma: an outlier, or a block leaving the table; a block
// rejected gate_reject_count times running is dropped from the model), and
// re-solves. Until a first estimate exists, the offline fit (FitTurntable)
// starts it from the window; blocks that show up, or become identifiable,
// later join the model (AdoptNewBlocks). Predict(block, t) gives the block's position,
// yaw and their covariance at any time, propagated from the parameters'
// Gauss-Newton covariance (J^T J)^-1 of the sigma-scaled residuals.
//
// A block lifted off drags the fit with it before the gate sees it leave
// (gripped, it slows with the fingers while one warm step a tick follows
// it). So when a track is dropped the rate, centre and height go back to
// what they were one window before that block's first rejected sample (an
// estimate none of whose samples saw the departure), and the snapshots
// since are forgotten. With other blocks tracked the solves go on from
// there; with none left, that estimate and its covariance are held, and
// blocks seen riding the table later are adopted under it.
//
// Never throws: statuses say what happened; on a failed solve the previous
// estimate is kept.

#include <Eigen/Core>
#include <deque>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "lynxstack/core/course_world.h"
#include "lynxstack/estimators/turntable_fit.h"
#include "lynxstack/estimators/turntable_model.h"

namespace lynxstack::estimators {

struct TrackerOptions {
  double window_s = 1.0;
  TurntableFitOptions fit;  // sigmas, fixed centre, yaw on/off
  int steps_per_solve = 1;  // accepted warm Gauss-Newton steps a solve takes
  // Re-solve on every solve_every-th Update (1: each). Between solves the
  // new samples are gated against the standing estimate and join the
  // window; the estimate, its covariance and Predict stand from the last
  // solve, and new blocks are adopted only at a solve (a solve is not
  // skipped after a track is dropped). At 3 the rate is as near its
  // Cramer-Rao bound as at 1 (bench_estimator_accuracy --tracker) for a
  // third of the cost an update (docs/BENCHMARKS.md).
  int solve_every = 3;
  double gate_sigma = 5.0;
  int gate_reject_count = 5;
  // No block rides the table farther than this from its axis (the table's
  // radius is 0.1 m): a first fit, or an adopted track, beyond it is not
  // taken. Under 5 mm of noise two statics at rest on a platform once
  // passed the motion test and fitted a circle 33 m wide at a rate of
  // zero, and the turntable's blocks were never adopted against it.
  double max_track_radius_m = 0.15;

  bool IsValid(std::string* why) const;
};

enum class TrackerStatus {
  kOk,            // solved; the estimate is current
  kWaiting,       // not enough data for a first estimate yet
  kSolverFailed,  // the solve failed; the previous estimate is kept
  kInvalidInput,  // options invalid, or a sample not finite (ignored)
};

const char* ToString(TrackerStatus status);

// A predicted block pose: position (m, world) and yaw (rad, mod pi/2) with
// the covariance of (x, y, z, yaw).
struct PredictedPose {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  double yaw_rad = 0.0;
  Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
};

struct TrackerStatistics {
  int samples_in_window = 0;
  int rejected_last_update = 0;
  // The last warm solve's Gauss-Newton steps, accepted and rejected (a
  // first fit is the offline fit's, not counted here).
  int accepted_steps = 0, rejected_steps = 0;
  // Update fitted, or re-solved and moved the estimate (or found it
  // converged); false when the estimate stood: no solve this update, a
  // failed one, or one whose every step was rejected.
  bool solved_last_update = false;
  std::vector<std::string> dropped_blocks;  // dropped as off the table
  // With no block tracked: the newest sample time of the estimate held
  // (the constructor's NaN otherwise).
  double rate_held_from_s = std::numeric_limits<double>::quiet_NaN();
};

class TurntableTracker {
 public:
  explicit TurntableTracker(const TrackerOptions& options = {});

  TrackerStatus Update(const std::vector<BlockSample>& samples);

  bool has_estimate() const { return has_estimate_; }
  const TurntableEstimate& estimate() const { return estimate_; }
  double omega_std_rad_per_s() const;
  // Covariance of the parameters in the order of cramer_rao.h.
  const Eigen::MatrixXd& covariance() const { return covariance_; }
  const TrackerStatistics& statistics() const { return stats_; }
  // The position noise it assumes: options.fit.position_sigma_m, or a
  // multiple of it when the first fit's outliers refuted that (Update).
  double position_sigma_m() const { return options_.fit.position_sigma_m; }
  // One line, as the fit's and the planners' BriefReport: "4 blocks
  // tracked: omega 0.5003 +/- 0.0012 rad/s, 30 samples in the window (0
  // rejected), 1 steps (0 rejected); dropped cube_dynamic2", or "no
  // estimate yet" (the steps are the last solve's).
  std::string BriefReport() const;

  // nullopt if there is no estimate or the block is not tracked.
  std::optional<PredictedPose> Predict(const std::string& block, double t_s) const;

 private:
  // Warm-started from the estimate: up to accepted_steps accepted
  // Gauss-Newton steps (rejected ones do not count, up to a few). False if
  // Ceres' solution is not usable; *moved whether a step was accepted or
  // the estimate was found converged.
  bool Solve(int accepted_steps, bool* moved);
  // Blocks in the window but not in the model that ride the table by the
  // offline fit's own test (estimators/on_table.h, with the fit options'
  // min_motion_m and min_motion_yaw_rad) and whose samples follow the
  // model at the current rate and centre join it; the next solve refines
  // their tracks.
  // Returns the number adopted.
  int AdoptNewBlocks();
  void ComputeCovariance();
  // The rate, centre and height with their covariance as estimated from
  // samples no newer than t_s (the oldest kept if none is that old).
  // Sets them (and, with no track left, holds them: rate_held_from_s) and
  // forgets the later snapshots.
  void RollBackTo(double t_s);
  // Adds the present estimate to history_ (if its covariance is finite).
  void Remember(double newest_t_s);

  // The global parameters and their covariance after a solve, by the
  // newest sample time: the last few windows' worth.
  struct RateSnapshot {
    double newest_t_s = 0.0;
    double omega_rad_per_s = 0.0;
    Eigen::Vector2d center_m = Eigen::Vector2d::Zero();
    double height_m = 0.0;
    // Of the global parameters (cramer_rao.h order: 4, or 2 with a fixed
    // centre); at most 4 x 4, so kept without a heap allocation per update.
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 4, 4> covariance;
  };

  TrackerOptions options_;
  std::vector<BlockSample> window_;  // in time order
  bool has_estimate_ = false;
  TurntableEstimate estimate_;
  Eigen::MatrixXd covariance_;
  std::vector<int> consecutive_rejects_;  // per track
  std::vector<double> rejects_since_s_;   // per track: the run's first sample time
  std::deque<RateSnapshot> history_;
  int updates_since_solve_ = 0;
  TrackerStatistics stats_;
};

}  // namespace lynxstack::estimators
