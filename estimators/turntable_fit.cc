#include "lynxstack/estimators/turntable_fit.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <numeric>

#include "on_table.h"
#include "sample_stats.h"
#include "turntable_costs.h"

namespace lynxstack::estimators {
namespace {

using internal::CircularMean;
using internal::IsOnTable;
using internal::Median;
using internal::PositionCost;
using internal::Slope;
using internal::UnwrapQuarterTurns;
using internal::YawCost;

struct BlockData {
  std::string name;
  std::vector<double> t;
  std::vector<Eigen::Vector3d> p;
  std::vector<double> yaw;
  std::vector<bool> use;  // not an outlier, not after leaving
  BlockFitReport report;
};

// Chords of a block's path, about half a second (or a third of its span)
// long: midpoint and mean velocity.
struct Chord {
  Eigen::Vector2d mid;
  Eigen::Vector2d velocity;
};

std::vector<Chord> Chords(const BlockData& b) {
  std::vector<Chord> chords;
  const double span = b.t.back() - b.t.front();
  const double baseline = std::min(0.5, span / 3.0);
  std::size_t j = 0;
  for (std::size_t k = 0; k < b.t.size(); ++k) {
    j = std::max(j, k + 1);
    while (j < b.t.size() && b.t[j] - b.t[k] < baseline) ++j;
    if (j >= b.t.size()) break;
    const double dt = b.t[j] - b.t[k];
    chords.push_back({0.5 * (b.p[j] + b.p[k]).head<2>(), (b.p[j] - b.p[k]).head<2>() / dt});
  }
  return chords;
}

}  // namespace

const char* ToString(FitStatus status) {
  switch (status) {
    case FitStatus::kOk:
      return "ok";
    case FitStatus::kTooFewSamples:
      return "too_few_samples";
    case FitStatus::kNoMovingBlocks:
      return "no_moving_blocks";
    case FitStatus::kNotIdentifiable:
      return "not_identifiable";
    case FitStatus::kSolverFailed:
      return "solver_failed";
    case FitStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

std::string TurntableFitResult::BriefReport() const {
  int on_table = 0;
  for (const BlockFitReport& b : blocks) on_table += b.on_table ? 1 : 0;
  char line[200];
  std::snprintf(line, sizeof line,
                ": omega %.6g +/- %.2g rad/s, %d blocks, %d samples (%d outliers), chi2/dof %.3g, "
                "%d iterations, %.1f ms",
                estimate.omega_rad_per_s, omega_std_rad_per_s, on_table, samples_used, outliers,
                reduced_chi_square, iterations, 1e3 * solve_time_s);
  std::string out = std::string(ToString(status)) + line;
  if (!ok() && !message.empty()) out += ": " + message;
  return out;
}

namespace {

// Groups the samples by block, in order of first appearance, each sorted
// by time; false (and why) on a sample that is not finite.
bool GroupByBlock(const std::vector<BlockSample>& samples, std::vector<BlockData>* blocks,
                  std::string* why) {
  std::map<std::string, std::size_t> index;
  for (const BlockSample& s : samples) {
    if (!std::isfinite(s.capture_time_s) || !s.X_WB.matrix().allFinite()) {
      *why = "sample of '" + s.name + "' is not finite";
      return false;
    }
    auto [it, inserted] = index.try_emplace(s.name, blocks->size());
    if (inserted) {
      blocks->emplace_back();
      blocks->back().name = s.name;
    }
    BlockData& b = (*blocks)[it->second];
    b.t.push_back(s.capture_time_s);
    b.p.push_back(s.X_WB.translation());
    b.yaw.push_back(CubeYaw(s.X_WB.linear()));
  }
  for (BlockData& b : *blocks) {
    std::vector<std::size_t> order(b.t.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&b](std::size_t i, std::size_t j) { return b.t[i] < b.t[j]; });
    BlockData sorted;
    for (const std::size_t i : order) {
      sorted.t.push_back(b.t[i]);
      sorted.p.push_back(b.p[i]);
      sorted.yaw.push_back(b.yaw[i]);
    }
    b.t = sorted.t;
    b.p = sorted.p;
    b.yaw = sorted.yaw;
    b.use.assign(b.t.size(), true);
    b.report.name = b.name;
    b.report.samples = int(b.t.size());
  }
  return true;
}

// The rate from the blocks' yaws: the median of local yaw rates over
// ~0.3 s baselines, all blocks (robust to a block that stops turning,
// picked up part-way).
double RateFromYaws(const std::vector<BlockData*>& moving) {
  std::vector<double> rates;
  for (const BlockData* b : moving) {
    const std::vector<double> u = UnwrapQuarterTurns(b->yaw);
    const double baseline = std::min(0.3, 0.5 * (b->t.back() - b->t.front()));
    std::size_t j = 0;
    for (std::size_t k = 0; k < b->t.size(); ++k) {
      j = std::max(j, k + 1);
      while (j < b->t.size() && b->t[j] - b->t[k] < baseline) ++j;
      if (j >= b->t.size()) break;
      rates.push_back((u[j] - u[k]) / (b->t[j] - b->t[k]));
    }
  }
  return Median(rates);
}

// The rate without yaws. v = omega z x (m - c): |v| / |m - c| would need c;
// the chords' turning does not: the heading of successive chords advances
// at omega.
double RateFromChords(const std::vector<BlockData*>& moving) {
  std::vector<double> rates;
  for (const BlockData* b : moving) {
    const std::vector<Chord> c = Chords(*b);
    std::vector<double> t, heading;
    double prev = 0.0;
    for (std::size_t k = 0; k < c.size(); ++k) {
      double h = std::atan2(c[k].velocity.y(), c[k].velocity.x());
      if (k > 0) h = prev + std::remainder(h - prev, 2 * M_PI);
      prev = h;
      heading.push_back(h);
      t.push_back(double(k));
    }
    if (c.size() >= 3) {
      // Successive chords start one sample apart: the mean sample period.
      const double period = (b->t.back() - b->t.front()) / double(b->t.size() - 1);
      rates.push_back(Slope(t, heading) / period);
    }
  }
  return Median(rates);
}

// What Ceres solves for: the table's (omega, cx, cy, z) and each moving
// block's (radius, phase, yaw), about t_ref.
struct FitParameters {
  double t_ref = 0.0;
  double global[4] = {0.0, 0.0, 0.0, 0.0};
  std::vector<std::array<double, 3>> blocks;
};

// The closed-form start: omega from the yaw rates (or the chords), the
// centre from the chords' normals (c = m + (z x v) / omega, the median of
// each coordinate), radii, phases and yaws by medians and circular means.
FitParameters ClosedFormStart(const std::vector<BlockData*>& moving,
                              const TurntableFitOptions& options) {
  FitParameters x;
  double t_sum = 0.0;
  int n = 0;
  for (const BlockData* b : moving) {
    for (const double t : b->t) {
      t_sum += t;
      ++n;
    }
  }
  x.t_ref = t_sum / n;
  std::vector<Chord> chords;
  for (const BlockData* b : moving) {
    const std::vector<Chord> c = Chords(*b);
    chords.insert(chords.end(), c.begin(), c.end());
  }
  const double omega = options.use_yaw ? RateFromYaws(moving) : RateFromChords(moving);
  Eigen::Vector2d center = Eigen::Vector2d::Zero();
  if (options.fixed_center_m) {
    center = *options.fixed_center_m;
  } else if (std::abs(omega) > 1e-3 && !chords.empty()) {
    std::vector<double> cx, cy;
    for (const Chord& c : chords) {
      cx.push_back(c.mid.x() - c.velocity.y() / omega);
      cy.push_back(c.mid.y() + c.velocity.x() / omega);
    }
    center = {Median(cx), Median(cy)};
  }
  std::vector<double> zs;
  for (const BlockData* b : moving) {
    for (const auto& p : b->p) zs.push_back(p.z());
  }
  x.global[0] = omega;
  x.global[1] = center.x();
  x.global[2] = center.y();
  x.global[3] = Median(zs);
  x.blocks.resize(moving.size());
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const BlockData& b = *moving[i];
    std::vector<double> radii, phases, yaws;
    for (std::size_t k = 0; k < b.t.size(); ++k) {
      const Eigen::Vector2d d = b.p[k].head<2>() - center;
      radii.push_back(d.norm());
      phases.push_back(std::atan2(d.y(), d.x()) - omega * (b.t[k] - x.t_ref));
      yaws.push_back(b.yaw[k] - omega * (b.t[k] - x.t_ref));
    }
    x.blocks[i] = {Median(radii), CircularMean(phases, 1.0), CircularMean(yaws, 4.0)};
  }
  return x;
}

struct Solved {
  bool ok;
  int iterations;
  std::string message;
};

// Builds `problem` on the samples in use (Cauchy-robust or plain) and
// solves it, x in place.
Solved SolveOnSamplesInUse(const std::vector<BlockData*>& moving,
                           const TurntableFitOptions& options, bool robust, FitParameters* x,
                           ceres::Problem* problem) {
  const double inv_sigma_p = 1.0 / options.position_sigma_m;
  const double inv_sigma_yaw = 1.0 / options.yaw_sigma_rad;
  for (std::size_t i = 0; i < moving.size(); ++i) {
    const BlockData& b = *moving[i];
    for (std::size_t k = 0; k < b.t.size(); ++k) {
      if (!b.use[k]) continue;
      const double dt = b.t[k] - x->t_ref;
      problem->AddResidualBlock(
          new ceres::AutoDiffCostFunction<PositionCost, 3, 4, 3>(
              new PositionCost(dt, b.p[k], inv_sigma_p)),
          robust ? new ceres::CauchyLoss(options.robust_scale_sigma) : nullptr, x->global,
          x->blocks[i].data());
      if (options.use_yaw) {
        problem->AddResidualBlock(
            new ceres::AutoDiffCostFunction<YawCost, 1, 4, 3>(
                new YawCost(dt, b.yaw[k], inv_sigma_yaw)),
            robust ? new ceres::CauchyLoss(options.robust_scale_sigma) : nullptr, x->global,
            x->blocks[i].data());
      }
    }
  }
  if (options.fixed_center_m) problem->SetManifold(x->global, new ceres::SubsetManifold(4, {1, 2}));
  if (!options.use_yaw) {
    for (auto& bp : x->blocks) {
      if (problem->HasParameterBlock(bp.data()))
        problem->SetManifold(bp.data(), new ceres::SubsetManifold(3, {2}));
    }
  }
  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = options.max_iterations;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;
  ceres::Solver::Summary summary;
  ceres::Solve(so, problem, &summary);
  return {summary.IsSolutionUsable(), int(summary.iterations.size()), summary.BriefReport()};
}

TurntableEstimate EstimateOf(const FitParameters& x) {
  TurntableEstimate est;
  est.omega_rad_per_s = x.global[0];
  est.center_m = {x.global[1], x.global[2]};
  est.height_m = x.global[3];
  est.t_ref_s = x.t_ref;
  return est;
}

// Samples beyond outlier_threshold_sigma are outliers, and a block whose
// samples are all outliers from some time on left the table then (a lifted
// block is more than 5 sigma off within a frame or two): both out of use.
void MarkOutliers(const FitParameters& x, const TurntableFitOptions& options,
                  const std::vector<BlockData*>& moving) {
  const TurntableEstimate est = EstimateOf(x);
  const double inv_sigma_p = 1.0 / options.position_sigma_m;
  const double inv_sigma_yaw = 1.0 / options.yaw_sigma_rad;
  for (std::size_t i = 0; i < moving.size(); ++i) {
    BlockData& b = *moving[i];
    const BlockTrack track{b.name, x.blocks[i][0], x.blocks[i][1], x.blocks[i][2]};
    std::vector<bool> outlier(b.t.size());
    for (std::size_t k = 0; k < b.t.size(); ++k) {
      const double ep = (est.Position(track, b.t[k]) - b.p[k]).norm() * inv_sigma_p;
      const double ey =
          options.use_yaw
              ? std::abs(WrapQuarterTurn(est.Yaw(track, b.t[k]) - b.yaw[k])) * inv_sigma_yaw
              : 0.0;
      outlier[k] = ep > options.outlier_threshold_sigma || ey > options.outlier_threshold_sigma;
    }
    const std::size_t m = b.t.size();
    std::size_t leave = m;
    while (leave > 0 && outlier[leave - 1]) --leave;
    if (int(m - leave) < options.left_min_samples) leave = m;
    for (std::size_t k = 0; k < m; ++k) {
      b.use[k] = k < leave && !outlier[k];
      if (k < leave && outlier[k]) ++b.report.outliers;
    }
    if (leave < m) {
      b.report.left_table = true;
      b.report.left_at_s = b.t[leave];
    }
  }
}

// The final estimate's tracks (each block's parameters normalised: a
// positive radius, the phase in (-pi, pi], the yaw in [0, pi/2)), the
// residuals' statistics, and each block's report, into result.
void Residuals(const FitParameters& x, const TurntableFitOptions& options,
               const std::vector<BlockData*>& moving, TurntableFitResult* result) {
  TurntableEstimate est = EstimateOf(x);
  const double inv_sigma_p = 1.0 / options.position_sigma_m;
  const double inv_sigma_yaw = 1.0 / options.yaw_sigma_rad;
  double sum_p2 = 0.0, sum_y2 = 0.0, chi2 = 0.0;
  int used = 0, outliers = 0;
  for (std::size_t i = 0; i < moving.size(); ++i) {
    BlockData& b = *moving[i];
    BlockTrack track{b.name, x.blocks[i][0], x.blocks[i][1], 0.0};
    track.yaw_rad = std::fmod(x.blocks[i][2], M_PI / 2);
    if (track.yaw_rad < 0) track.yaw_rad += M_PI / 2;
    if (track.radius_m < 0) {  // the same circle, phase turned by pi
      track.radius_m = -track.radius_m;
      track.phase_rad += M_PI;
    }
    track.phase_rad = std::remainder(track.phase_rad, 2 * M_PI);
    for (std::size_t k = 0; k < b.t.size(); ++k) {
      if (!b.use[k]) continue;
      const double ep2 = (est.Position(track, b.t[k]) - b.p[k]).squaredNorm();
      const double ey = options.use_yaw ? WrapQuarterTurn(est.Yaw(track, b.t[k]) - b.yaw[k]) : 0.0;
      sum_p2 += ep2;
      sum_y2 += ey * ey;
      chi2 += ep2 * inv_sigma_p * inv_sigma_p + ey * ey * inv_sigma_yaw * inv_sigma_yaw;
      ++used;
      ++b.report.samples_used;
    }
    outliers += b.report.outliers;
    if (b.report.samples_used == 0) continue;  // nothing left to describe it
    b.report.radius_m = track.radius_m;
    b.report.phase_rad = track.phase_rad;
    b.report.yaw_rad = track.yaw_rad;
    est.tracks.push_back(track);
  }
  const int residuals = used * (options.use_yaw ? 4 : 3);
  const int params =
      4 - (options.fixed_center_m ? 2 : 0) + int(est.tracks.size()) * (options.use_yaw ? 3 : 2);
  result->reduced_chi_square = residuals > params ? chi2 / double(residuals - params) : 0.0;
  result->position_residual_rms_m = used > 0 ? std::sqrt(sum_p2 / used) : 0.0;
  result->yaw_residual_rms_rad = used > 0 && options.use_yaw ? std::sqrt(sum_y2 / used) : 0.0;
  result->samples_used = used;
  result->outliers = outliers;
  result->estimate = est;
}

// The parameters' covariance (DENSE_SVD, a pseudo-inverse: directions the
// data does not see are dropped), scaled by the reduced chi-square when
// the sigmas are not trusted, into result and the blocks' reports.
void Covariance(FitParameters* x, const TurntableFitOptions& options,
                const std::vector<BlockData*>& moving, ceres::Problem* problem,
                TurntableFitResult* result) {
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.null_space_rank = -1;
  ceres::Covariance covariance(co);
  // Only blocks still in the problem (a block can lose all its samples).
  std::vector<std::pair<const double*, const double*>> pairs = {{x->global, x->global}};
  for (auto& bp : x->blocks) {
    if (problem->HasParameterBlock(bp.data())) pairs.push_back({bp.data(), bp.data()});
  }
  const double scale =
      options.scale_covariance_by_residuals ? std::max(result->reduced_chi_square, 1e-12) : 1.0;
  if (covariance.Compute(pairs, problem)) {
    double g[16];
    covariance.GetCovarianceBlock(x->global, x->global, g);
    result->global_covariance = Eigen::Map<Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(g) * scale;
    for (std::size_t i = 0; i < moving.size(); ++i) {
      if (!problem->HasParameterBlock(x->blocks[i].data())) continue;
      double c[9];
      covariance.GetCovarianceBlock(x->blocks[i].data(), x->blocks[i].data(), c);
      moving[i]->report.radius_std_m = std::sqrt(std::max(0.0, c[0] * scale));
    }
  } else {
    result->warnings.push_back("covariance could not be computed");
  }
  result->omega_std_rad_per_s = std::sqrt(std::max(0.0, result->global_covariance(0, 0)));
  result->center_std_m = {std::sqrt(std::max(0.0, result->global_covariance(1, 1))),
                          std::sqrt(std::max(0.0, result->global_covariance(2, 2)))};
  result->height_std_m = std::sqrt(std::max(0.0, result->global_covariance(3, 3)));
}

// The steps of turntable_fit.h, in order.
TurntableFitResult Fit(const std::vector<BlockSample>& samples,
                       const TurntableFitOptions& options) {
  TurntableFitResult result;
  std::string why;
  if (!options.IsValid(&why)) {
    result.message = "invalid options: " + why;
    return result;
  }
  std::vector<BlockData> blocks;
  if (!GroupByBlock(samples, &blocks, &result.message)) return result;
  const auto report_blocks = [&] {
    for (BlockData& b : blocks) result.blocks.push_back(b.report);
  };
  // (1) Which blocks move.
  std::vector<BlockData*> moving;
  for (BlockData& b : blocks) {
    if (int(b.t.size()) < options.min_samples_per_block) continue;
    b.report.on_table = IsOnTable(b.t, b.p, b.yaw, options);
    if (b.report.on_table) moving.push_back(&b);
  }
  if (moving.empty()) {
    result.status = blocks.empty() ? FitStatus::kTooFewSamples : FitStatus::kNoMovingBlocks;
    result.message =
        blocks.empty() ? "no samples" : "no block moves: nothing in the log is on a turning table";
    report_blocks();
    return result;
  }
  // (2) The closed-form start; (3) the robust solve.
  FitParameters x = ClosedFormStart(moving, options);
  {
    ceres::Problem problem;
    const Solved s = SolveOnSamplesInUse(moving, options, /*robust=*/true, &x, &problem);
    result.iterations += s.iterations;
    if (!s.ok) {
      result.status = FitStatus::kSolverFailed;
      result.message = "robust solve failed: " + s.message;
      return result;
    }
  }
  // (4) Outliers, and blocks that left the table.
  MarkOutliers(x, options, moving);
  int kept = 0, total = 0;
  for (const BlockData* b : moving) {
    for (const bool u : b->use) {
      kept += u ? 1 : 0;
      ++total;
    }
  }
  if (kept < 2 * options.min_samples_per_block || kept < total / 2) {
    result.status = FitStatus::kSolverFailed;
    result.message = "the samples do not fit a turning table: " + std::to_string(total - kept) +
                     " of " + std::to_string(total) + " are outliers";
    result.outliers = total - kept;
    result.samples_used = kept;
    report_blocks();
    return result;
  }
  // (5) Least squares on the rest, and its covariance.
  ceres::Problem problem;
  const Solved s = SolveOnSamplesInUse(moving, options, /*robust=*/false, &x, &problem);
  result.iterations += s.iterations;
  if (!s.ok) {
    result.status = FitStatus::kSolverFailed;
    result.message = "final solve failed: " + s.message;
    return result;
  }
  Residuals(x, options, moving, &result);
  if (result.samples_used < 2 * options.min_samples_per_block) {
    result.status = FitStatus::kTooFewSamples;
    result.message = "only " + std::to_string(result.samples_used) +
                     " samples on the table after rejecting outliers";
  }
  Covariance(&x, options, moving, &problem, &result);
  report_blocks();
  if (result.status == FitStatus::kTooFewSamples) return result;
  const double omega_std = result.omega_std_rad_per_s;
  const double omega = result.estimate.omega_rad_per_s;
  if (!(omega_std <= options.max_relative_omega_std * std::abs(omega) + 0.005)) {
    double span = 0.0;
    for (const BlockData* b : moving) span = std::max(span, b->t.back() - b->t.front());
    result.status = FitStatus::kNotIdentifiable;
    char m[200];
    std::snprintf(m, sizeof m,
                  "the arc is too short to identify the rate: %.3f rad over %.2f s "
                  "(omega = %.4f +/- %.4f rad/s)",
                  std::abs(omega) * span, span, omega, omega_std);
    result.message = m;
    return result;
  }
  result.status = FitStatus::kOk;
  return result;
}

}  // namespace

TurntableFitResult FitTurntable(const std::vector<BlockSample>& samples,
                                const TurntableFitOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  TurntableFitResult result = Fit(samples, options);
  result.solve_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace lynxstack::estimators
