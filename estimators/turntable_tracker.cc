#include "lynxstack/estimators/turntable_tracker.h"

#include <ceres/ceres.h>

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <utility>

#include "lynxstack/core/field_check.h"
#include "lynxstack/estimators/cramer_rao.h"
#include "on_table.h"
#include "track_cost.h"

namespace lynxstack::estimators {
namespace {

// A sample's errors against a track's prediction, in sigmas: the 3-D
// position error's norm and the wrapped yaw error (0 without yaw).
std::pair<double, double> ErrorInSigmas(const TurntableEstimate& e, const BlockTrack& track,
                                        const BlockSample& s, const TurntableFitOptions& o) {
  const double ep =
      (e.Position(track, s.capture_time_s) - s.X_WB.translation()).norm() / o.position_sigma_m;
  const double ey =
      o.use_yaw
          ? std::abs(WrapQuarterTurn(e.Yaw(track, s.capture_time_s) - CubeYaw(s.X_WB.linear()))) /
                o.yaw_sigma_rad
          : 0.0;
  return {ep, ey};
}

}  // namespace

const char* ToString(TrackerStatus status) {
  switch (status) {
    case TrackerStatus::kOk:
      return "ok";
    case TrackerStatus::kWaiting:
      return "waiting";
    case TrackerStatus::kSolverFailed:
      return "solver_failed";
    case TrackerStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

bool TrackerOptions::IsValid(std::string* why) const {
  std::string fit_why;
  const bool fit_ok = fit.IsValid(&fit_why);
  FieldCheck check(why);
  check.Greater("window_s", window_s, 0.0)
      .Finite("window_s", window_s)
      .AtLeast("steps_per_solve", steps_per_solve, 1)
      .AtLeast("solve_every", solve_every, 1)
      .Greater("gate_sigma", gate_sigma, 0.0)
      .AtLeast("gate_reject_count", gate_reject_count, 1)
      .Greater("max_track_radius_m", max_track_radius_m, 0.0)
      .Nested("fit", fit_ok, fit_why);
  return check.ok();
}

TurntableTracker::TurntableTracker(const TrackerOptions& options) : options_(options) {}

double TurntableTracker::omega_std_rad_per_s() const {
  return covariance_.size() > 0 ? std::sqrt(std::max(0.0, covariance_(0, 0))) : 0.0;
}

TrackerStatus TurntableTracker::Update(const std::vector<BlockSample>& samples) {
  std::string why;
  if (!options_.IsValid(&why)) return TrackerStatus::kInvalidInput;
  stats_.rejected_last_update = 0;
  stats_.solved_last_update = false;
  bool bad_sample = false;
  bool dropped = false;
  double newest = window_.empty() ? -1e300 : window_.back().capture_time_s;
  for (const BlockSample& s : samples) {
    if (!std::isfinite(s.capture_time_s) || !s.X_WB.matrix().allFinite()) {
      bad_sample = true;
      continue;
    }
    if (has_estimate_) {
      const BlockTrack* track = estimate_.Find(s.name);
      if (track != nullptr) {
        const std::size_t i = std::size_t(track - estimate_.tracks.data());
        const auto [ep, ey] = ErrorInSigmas(estimate_, *track, s, options_.fit);
        // The gate widens with the prediction's own uncertainty.
        const std::optional<PredictedPose> pred = Predict(s.name, s.capture_time_s);
        const double widen = pred ? std::sqrt(pred->covariance.topLeftCorner<3, 3>().trace()) /
                                        options_.fit.position_sigma_m
                                  : 0.0;
        if (ep > options_.gate_sigma + widen || ey > options_.gate_sigma) {
          ++stats_.rejected_last_update;
          if (consecutive_rejects_[i] == 0) rejects_since_s_[i] = s.capture_time_s;
          if (++consecutive_rejects_[i] >= options_.gate_reject_count) {
            const double onset_s = rejects_since_s_[i];
            stats_.dropped_blocks.push_back(s.name);
            estimate_.tracks.erase(estimate_.tracks.begin() + long(i));
            consecutive_rejects_.erase(consecutive_rejects_.begin() + long(i));
            rejects_since_s_.erase(rejects_since_s_.begin() + long(i));
            // Its samples leave the window too.
            window_.erase(std::remove_if(window_.begin(), window_.end(),
                                         [&s](const BlockSample& w) { return w.name == s.name; }),
                          window_.end());
            RollBackTo(onset_s - options_.window_s);
            dropped = true;
          }
          continue;
        }
        consecutive_rejects_[i] = 0;
      }
    }
    window_.push_back(s);
    newest = std::max(newest, s.capture_time_s);
  }
  window_.erase(window_.begin(),
                std::find_if(window_.begin(), window_.end(), [&](const BlockSample& w) {
                  return w.capture_time_s >= newest - options_.window_s;
                }));
  // Keep the window in time order (samples may arrive out of order; they
  // rarely do, and the check is a pass where the sort allocated a buffer).
  const auto earlier = [](const BlockSample& a, const BlockSample& b) {
    return a.capture_time_s < b.capture_time_s;
  };
  if (!std::is_sorted(window_.begin(), window_.end(), earlier)) {
    std::stable_sort(window_.begin(), window_.end(), earlier);
  }
  stats_.samples_in_window = int(window_.size());

  if (!has_estimate_) {
    const auto within_reach = [&](const TurntableFitResult& f) {
      for (const BlockTrack& track : f.estimate.tracks) {
        if (!(track.radius_m <= options_.max_track_radius_m)) return false;
      }
      return true;
    };
    TurntableFitResult fit = FitTurntable(window_, options_.fit);
    if (fit.ok() && !within_reach(fit)) fit.status = FitStatus::kNotIdentifiable;
    // The data may refute the assumed noise: most samples outliers of the
    // fit (a camera worse than assumed: at 5 mm per axis against an assumed
    // 1 mm, every sample is beyond the 5-sigma threshold). Then the position
    // sigma is doubled, up to 8 times, and the first that fits with under a
    // tenth of outliers is the tracker's from then on (its gate and
    // covariance with it). A fit that holds at the assumed sigma is never
    // retried, so on data that match it nothing changes.
    if (fit.status == FitStatus::kSolverFailed &&
        2 * fit.outliers > fit.outliers + fit.samples_used) {
      for (const double scale : {2.0, 4.0, 8.0}) {
        TurntableFitOptions wider = options_.fit;
        wider.position_sigma_m *= scale;
        const TurntableFitResult retry = FitTurntable(window_, wider);
        if (retry.ok() && within_reach(retry) &&
            10 * retry.outliers < retry.samples_used + retry.outliers) {
          options_.fit = wider;
          fit = retry;
          break;
        }
      }
    }
    if (!fit.ok()) return bad_sample ? TrackerStatus::kInvalidInput : TrackerStatus::kWaiting;
    estimate_ = fit.estimate;
    consecutive_rejects_.assign(estimate_.tracks.size(), 0);
    rejects_since_s_.assign(estimate_.tracks.size(), 0.0);
    has_estimate_ = true;
    stats_.solved_last_update = true;
    updates_since_solve_ = 0;
    ComputeCovariance();
    Remember(newest);
    return bad_sample ? TrackerStatus::kInvalidInput : TrackerStatus::kOk;
  }
  // With no tracked block left in the window (all lifted off or dropped,
  // or hidden for a window), there is nothing to solve: the rate and centre
  // stand, with their covariance, as last estimated (the table turns on),
  // and blocks seen riding it are adopted under them.
  if (++updates_since_solve_ < options_.solve_every && !dropped) {
    return bad_sample ? TrackerStatus::kInvalidInput : TrackerStatus::kOk;
  }
  updates_since_solve_ = 0;
  const bool tracked_in_window =
      std::any_of(window_.begin(), window_.end(),
                  [this](const BlockSample& w) { return estimate_.Find(w.name) != nullptr; });
  // After a drop the estimate was rolled back to before the departing
  // block's reject run (RollBackTo), which may be far from what the window
  // now says (near the tracker's start, its first short-window fit): that
  // solve runs to convergence, not a step (bench_estimator_accuracy
  // --tracker: one log in 200 with a lifted block ended 20 bounds off).
  constexpr int kStepsAfterDrop = 10;
  bool moved = false;
  if (tracked_in_window && !Solve(dropped ? std::max(kStepsAfterDrop, options_.steps_per_solve)
                                          : options_.steps_per_solve,
                                  &moved))
    return TrackerStatus::kSolverFailed;
  stats_.solved_last_update = moved;
  const int adopted = AdoptNewBlocks();
  if (tracked_in_window || adopted > 0)
    stats_.rate_held_from_s = std::numeric_limits<double>::quiet_NaN();
  // An estimate that stood (every step rejected) keeps its covariance and
  // is not remembered again; after a drop it is the rolled-back estimate,
  // one track fewer, whose covariance is computed all the same (with no
  // track left RollBackTo set the held one).
  if (moved || adopted > 0 || (dropped && tracked_in_window)) ComputeCovariance();
  if (moved || adopted > 0) Remember(newest);
  return bad_sample ? TrackerStatus::kInvalidInput : TrackerStatus::kOk;
}

void TurntableTracker::Remember(double newest_t_s) {
  const long globals = options_.fit.fixed_center_m ? 2 : 4;
  if (covariance_.rows() < globals || !covariance_.allFinite()) return;
  history_.push_back({newest_t_s, estimate_.omega_rad_per_s, estimate_.center_m, estimate_.height_m,
                      covariance_.topLeftCorner(globals, globals)});
  // RollBackTo looks back a window before a reject run that began at
  // most a window ago: three windows of snapshots cover it.
  while (history_.size() > 1 && history_.front().newest_t_s < newest_t_s - 3 * options_.window_s) {
    history_.pop_front();
  }
}

void TurntableTracker::RollBackTo(double t_s) {
  if (history_.empty()) return;  // nothing better than what is there
  auto it = std::find_if(history_.rbegin(), history_.rend(),
                         [t_s](const RateSnapshot& r) { return r.newest_t_s <= t_s; });
  if (it == history_.rend()) it = std::prev(history_.rend());  // the oldest
  const RateSnapshot& held = *it;
  estimate_.omega_rad_per_s = held.omega_rad_per_s;
  estimate_.center_m = held.center_m;
  estimate_.height_m = held.height_m;
  if (estimate_.tracks.empty()) {
    // Nothing to solve until a block is adopted: the held covariance is
    // the estimate's. (With tracks left, the solve that follows
    // recomputes it for them.)
    covariance_ = held.covariance;
    stats_.rate_held_from_s = held.newest_t_s;
  }
  // The snapshots after it saw the departing block: a later roll-back must
  // not land on one (a block dragging the rate before its drop would be
  // held again by the next block's drop).
  history_.erase(it.base(), history_.end());
}

int TurntableTracker::AdoptNewBlocks() {
  int adopted = 0;
  // Samples of blocks not in the model, by block.
  std::map<std::string, std::vector<const BlockSample*>> untracked;
  for (const BlockSample& s : window_) {
    if (estimate_.Find(s.name) == nullptr) untracked[s.name].push_back(&s);
  }
  for (const auto& [name, samples] : untracked) {
    if (int(samples.size()) < options_.fit.min_samples_per_block) continue;
    // Its radius about the current centre, by the median: a block beyond
    // the table's reach is no track, whatever its motion, and is refused
    // before the on-table test (the blocks on the platforms are in the
    // window at every solve, and testing them was most of a match's
    // tracker time).
    std::vector<double> radii;
    for (const BlockSample* s : samples) {
      radii.push_back((s->X_WB.translation().head<2>() - estimate_.center_m).norm());
    }
    std::nth_element(radii.begin(), radii.begin() + long(radii.size() / 2), radii.end());
    const double radius_m = radii[radii.size() / 2];
    if (!(radius_m <= options_.max_track_radius_m)) continue;
    std::vector<double> t_s, yaw_rad;
    std::vector<Eigen::Vector3d> p_W;
    for (const BlockSample* s : samples) {
      t_s.push_back(s->capture_time_s);
      p_W.push_back(s->X_WB.translation());
      yaw_rad.push_back(CubeYaw(s->X_WB.linear()));
    }
    if (!internal::IsOnTable(t_s, p_W, yaw_rad, options_.fit)) continue;
    // Its track under the current rate and centre: phase and yaw at t_ref
    // by circular means.
    double ps = 0, pc = 0, ys = 0, yc = 0;
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const Eigen::Vector2d d = p_W[k].head<2>() - estimate_.center_m;
      const double dt = t_s[k] - estimate_.t_ref_s;
      const double phase = std::atan2(d.y(), d.x()) - estimate_.omega_rad_per_s * dt;
      const double yaw = yaw_rad[k] - estimate_.omega_rad_per_s * dt;
      ps += std::sin(phase);
      pc += std::cos(phase);
      ys += std::sin(4 * yaw);
      yc += std::cos(4 * yaw);
    }
    double yaw0 = std::atan2(ys, yc) / 4;
    if (yaw0 < 0) yaw0 += M_PI / 2;
    const BlockTrack track{name, radius_m, std::atan2(ps, pc), yaw0};
    // Only if its samples ride the table as the model says (a block lifted
    // off moves, but not on a circle at the table's rate): 90 % within the
    // gate.
    int fit = 0;
    for (const BlockSample* s : samples) {
      const auto [ep, ey] = ErrorInSigmas(estimate_, track, *s, options_.fit);
      fit += ep <= options_.gate_sigma && ey <= options_.gate_sigma ? 1 : 0;
    }
    if (fit < 0.9 * double(samples.size())) continue;
    estimate_.tracks.push_back(track);
    consecutive_rejects_.push_back(0);
    rejects_since_s_.push_back(0.0);
    ++adopted;
  }
  return adopted;
}

bool TurntableTracker::Solve(int accepted_steps, bool* moved) {
  // Re-reference the phases to the window's mean time.
  double t_sum = 0.0;
  for (const BlockSample& s : window_) t_sum += s.capture_time_s;
  const double t_ref = window_.empty() ? estimate_.t_ref_s : t_sum / double(window_.size());
  const double shift = estimate_.omega_rad_per_s * (t_ref - estimate_.t_ref_s);
  double global[4] = {estimate_.omega_rad_per_s, estimate_.center_m.x(), estimate_.center_m.y(),
                      estimate_.height_m};
  std::vector<std::array<double, 3>> blocks;
  for (const BlockTrack& t : estimate_.tracks) {
    blocks.push_back({t.radius_m, t.phase_rad + shift, t.yaw_rad + shift});
  }
  // Blocks not yet in the model are left out of this solve (AdoptNewBlocks
  // adds them after it). One residual block per track (track_cost.h): the
  // same Cauchy objective as one block per sample, at a fraction of Ceres'
  // bookkeeping.
  std::vector<std::vector<internal::TrackSample>> per_track(estimate_.tracks.size());
  int residuals = 0;
  for (const BlockSample& s : window_) {
    const BlockTrack* track = estimate_.Find(s.name);
    if (track == nullptr) continue;
    per_track[std::size_t(track - estimate_.tracks.data())].push_back(
        {s.capture_time_s - t_ref, s.X_WB.translation(), CubeYaw(s.X_WB.linear())});
    ++residuals;
  }
  ceres::Problem::Options po;
  po.disable_all_safety_checks = true;  // the inputs were checked in Update
  ceres::Problem problem(po);
  for (std::size_t i = 0; i < per_track.size(); ++i) {
    if (per_track[i].empty()) continue;
    problem.AddResidualBlock(
        new internal::TrackCost(std::move(per_track[i]), 1.0 / options_.fit.position_sigma_m,
                                1.0 / options_.fit.yaw_sigma_rad, options_.fit.use_yaw,
                                options_.fit.robust_scale_sigma),
        nullptr, global, blocks[i].data());
  }
  if (residuals < 3) return false;
  if (options_.fit.fixed_center_m) {
    global[1] = options_.fit.fixed_center_m->x();
    global[2] = options_.fit.fixed_center_m->y();
    problem.SetManifold(global, new ceres::SubsetManifold(4, {1, 2}));
  }
  if (!options_.fit.use_yaw) {
    for (auto& b : blocks) {
      if (problem.HasParameterBlock(b.data()))
        problem.SetManifold(b.data(), new ceres::SubsetManifold(3, {2}));
    }
  }
  // Counts the solve's accepted steps and ends it at accepted_steps of
  // them (or at convergence). Ceres' own iteration limit counts rejected steps too: with one
  // iteration, a rejected first step (the Cauchy loss makes a full
  // Gauss-Newton step overshoot now and then) left the estimate where it
  // was, the next solve began with the same trust region and was rejected
  // again, and the tracker stood still for seconds while the data moved
  // away (bench_estimator_accuracy --tracker, one log in 200 with 10 %
  // outliers at 21 bounds' error).
  // (Iteration 0 is Ceres' evaluation at the start, reported successful.)
  struct AcceptedSteps : ceres::IterationCallback {
    int wanted = 1, taken = 0, rejected = 0;
    ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
      if (s.iteration > 0) ++(s.step_is_successful ? taken : rejected);
      return taken >= wanted ? ceres::SOLVER_TERMINATE_SUCCESSFULLY : ceres::SOLVER_CONTINUE;
    }
  } accepted;
  accepted.wanted = accepted_steps;
  ceres::Solver::Options so;
  so.callbacks.push_back(&accepted);
  // 19 parameters against hundreds of residuals; each residual block holds
  // one track's (r, phi, psi), so the Schur complement eliminates those and
  // solves for the 4 global parameters (measured faster than the dense
  // normal equations, docs/BENCHMARKS.md).
  so.linear_solver_type = ceres::DENSE_SCHUR;
  // A rejected step shrinks the trust region; up to this many rejected
  // steps in all are allowed before the solve gives up with the estimate
  // it had.
  constexpr int kRejectedStepsAllowed = 8;
  so.max_num_iterations = accepted_steps + kRejectedStepsAllowed;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);
  stats_.accepted_steps = accepted.taken;
  stats_.rejected_steps = accepted.rejected;
  if (!summary.IsSolutionUsable()) return false;
  *moved = accepted.taken > 0 || summary.termination_type == ceres::CONVERGENCE;
  // Every step rejected: the estimate stands as it was, at its own t_ref
  // (the parameters above are re-referenced to the window's).
  if (!*moved) return true;
  estimate_.omega_rad_per_s = global[0];
  estimate_.center_m = {global[1], global[2]};
  estimate_.height_m = global[3];
  estimate_.t_ref_s = t_ref;
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    BlockTrack& t = estimate_.tracks[i];
    t.radius_m = blocks[i][0];
    t.phase_rad = std::remainder(blocks[i][1], 2 * M_PI);
    t.yaw_rad = std::fmod(blocks[i][2], M_PI / 2);
    if (t.yaw_rad < 0) t.yaw_rad += M_PI / 2;
  }
  return true;
}

void TurntableTracker::ComputeCovariance() {
  const Eigen::MatrixXd F = FisherInformation(estimate_, window_, options_.fit);
  const Eigen::LDLT<Eigen::MatrixXd> ldlt(F);
  if (ldlt.info() == Eigen::Success && ldlt.vectorD().minCoeff() > 0) {
    covariance_ = ldlt.solve(Eigen::MatrixXd::Identity(F.rows(), F.cols()));
  } else {
    covariance_ = Eigen::MatrixXd::Constant(F.rows(), F.cols(), 0.0);
    covariance_.diagonal().setConstant(std::numeric_limits<double>::infinity());
  }
}

std::string TurntableTracker::BriefReport() const {
  if (!has_estimate_) return "no estimate yet";
  char line[160];
  std::snprintf(line, sizeof line,
                "%zu blocks tracked: omega %.6g +/- %.2g rad/s, %d samples in the window (%d "
                "rejected), %d steps (%d rejected)",
                estimate_.tracks.size(), estimate_.omega_rad_per_s, omega_std_rad_per_s(),
                stats_.samples_in_window, stats_.rejected_last_update,
                stats_.accepted_steps + stats_.rejected_steps, stats_.rejected_steps);
  std::string out = line;
  if (std::isfinite(stats_.rate_held_from_s)) {
    std::snprintf(line, sizeof line, "; rate held from t = %.2f s", stats_.rate_held_from_s);
    out += line;
  }
  for (std::size_t k = 0; k < stats_.dropped_blocks.size(); ++k) {
    out += (k == 0 ? "; dropped " : ", ") + stats_.dropped_blocks[k];
  }
  return out;
}

std::optional<PredictedPose> TurntableTracker::Predict(const std::string& block, double t_s) const {
  if (!has_estimate_ || !std::isfinite(t_s)) return std::nullopt;
  const BlockTrack* track = estimate_.Find(block);
  if (track == nullptr) return std::nullopt;
  PredictedPose out;
  out.p_W = estimate_.Position(*track, t_s);
  out.yaw_rad = estimate_.Yaw(*track, t_s);
  if (covariance_.rows() > 0 && !covariance_.allFinite()) {
    // The information was singular (ComputeCovariance): nothing is known.
    out.covariance.diagonal().setConstant(std::numeric_limits<double>::infinity());
  } else if (covariance_.rows() > 0) {
    out.covariance = PropagateCovariance(estimate_, std::size_t(track - estimate_.tracks.data()),
                                         t_s, options_.fit, covariance_);
  }
  return out;
}

}  // namespace lynxstack::estimators
