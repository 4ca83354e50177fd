#include "lynxstack/ocp/interception.h"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <limits>
#include <map>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include "interception_nlp.h"
#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::ocp {

using internal::InterceptionNlp;
using internal::kNumVariables;
using internal::kT;

const char* ToString(InterceptionStatus status) {
  switch (status) {
    case InterceptionStatus::kSolved: return "solved";
    case InterceptionStatus::kAcceptable: return "acceptable";
    case InterceptionStatus::kNoStart: return "no_start";
    case InterceptionStatus::kInfeasible: return "infeasible";
    case InterceptionStatus::kIterationLimit: return "iteration_limit";
    case InterceptionStatus::kSolverError: return "solver_error";
    case InterceptionStatus::kInvalidInput: return "invalid_input";
  }
  return "unknown";
}

bool InterceptionOptions::IsValid(std::string* why) const {
  const auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(approach_height_m > 0 && descent_duration_s > 0 && co_move_duration_s >= 0)) {
    return fail("approach height and descent duration must be > 0");
  }
  if (!(min_approach_duration_s > 0 && max_approach_duration_s > min_approach_duration_s)) {
    return fail("need 0 < min_approach_duration < max_approach_duration");
  }
  if (samples_per_segment < 2 || check_samples_per_segment < samples_per_segment ||
      max_refinements < 0) {
    return fail("need 2 <= samples_per_segment <= check_samples_per_segment, max_refinements >= 0");
  }
  if (!(acceleration_limits.minCoeff() > 0) || max_iterations < 1 ||
      !(tolerance > 0) || !(limit_margin >= 0 && limit_margin < 0.5)) {
    return fail("acceleration limits > 0, iterations >= 1, tolerance > 0, margin in [0, 0.5)");
  }
  if (why) why->clear();
  return true;
}

void InterceptionPlan::Sample(double t_s, JointVector* q, JointVector* qd) const {
  const double t = std::clamp(t_s, t0_s, t_end_s());
  if (t <= t_approach_s()) {
    const SegmentPoint p = approach.At((t - t0_s) / approach.duration_s);
    *q = p.q.value;
    *qd = p.qd.value;
  } else if (t <= t_grasp_s()) {
    const SegmentPoint p = descent.At((t - t_approach_s()) / descent.duration_s);
    *q = p.q.value;
    *qd = p.qd.value;
  } else {
    *q = descent.q1 + descent.v1 * (t - t_grasp_s());
    *qd = descent.v1;
  }
}

namespace {

// Ipopt's view of the NLP: dense Jacobian, limited-memory Hessian.
class IpoptInterception final : public Ipopt::TNLP {
 public:
  IpoptInterception(const InterceptionNlp& nlp, bool exact_hessian, const Eigen::VectorXd& x0,
                    const Eigen::VectorXd* z_l, const Eigen::VectorXd* z_u,
                    const Eigen::VectorXd* lambda)
      : nlp_(nlp), exact_hessian_(exact_hessian), x0_(x0), warm_(z_l != nullptr),
        structure_(nlp.JacobianStructure()) {
    if (warm_) {
      z_l0_ = *z_l;
      z_u0_ = *z_u;
      lambda0_ = *lambda;
    }
  }

  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac_g,
                    Ipopt::Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = kNumVariables;
    m = nlp_.num_constraints();
    nnz_jac_g = Ipopt::Index(structure_.size());
    nnz_h_lag = exact_hessian_ ? kNumVariables * (kNumVariables + 1) / 2 : 0;
    index_style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override {
    Eigen::VectorXd lo, hi;
    nlp_.VariableBounds(&lo, &hi);
    Eigen::Map<Eigen::VectorXd>(x_l, n) = lo;
    Eigen::Map<Eigen::VectorXd>(x_u, n) = hi;
    nlp_.ConstraintBounds(&lo, &hi);
    Eigen::Map<Eigen::VectorXd>(g_l, m) = lo;
    Eigen::Map<Eigen::VectorXd>(g_u, m) = hi;
    return true;
  }

  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_L, Ipopt::Number* z_U, Ipopt::Index m, bool init_lambda,
                          Ipopt::Number* lambda) override {
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = x0_;
    if (init_z) {
      if (!warm_) return false;
      Eigen::Map<Eigen::VectorXd>(z_L, n) = z_l0_;
      Eigen::Map<Eigen::VectorXd>(z_U, n) = z_u0_;
    }
    if (init_lambda) {
      if (!warm_) return false;
      Eigen::Map<Eigen::VectorXd>(lambda, m) = lambda0_;
    }
    return true;
  }

  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number& obj) override {
    obj = nlp_.Objective(Eigen::Map<const Eigen::VectorXd>(x, n), nullptr);
    return std::isfinite(obj);
  }

  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number* grad) override {
    Eigen::VectorXd g;
    nlp_.Objective(Eigen::Map<const Eigen::VectorXd>(x, n), &g);
    Eigen::Map<Eigen::VectorXd>(grad, n) = g;
    return g.allFinite();
  }

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Number* g) override {
    Eigen::VectorXd gv;
    nlp_.Constraints(Eigen::Map<const Eigen::VectorXd>(x, n), &gv, nullptr);
    Eigen::Map<Eigen::VectorXd>(g, m) = gv;
    return gv.allFinite();
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m, Ipopt::Index,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (std::size_t k = 0; k < structure_.size(); ++k) {
        i_row[k] = structure_[k].first;
        j_col[k] = structure_[k].second;
      }
      return true;
    }
    (void)m;
    Eigen::VectorXd g;
    Eigen::MatrixXd J;
    nlp_.Constraints(Eigen::Map<const Eigen::VectorXd>(x, n), &g, &J);
    for (std::size_t k = 0; k < structure_.size(); ++k) {
      values[k] = J(structure_[k].first, structure_[k].second);
    }
    return J.allFinite();
  }

  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor, Ipopt::Index m,
              const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* i_row,
              Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      int k = 0;
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j <= i; ++j, ++k) {
          i_row[k] = i;
          j_col[k] = j;
        }
      }
      return true;
    }
    // H = d/dx (obj_factor grad f + J^T lambda), by central differences of
    // the exact gradient, symmetrised; Ipopt takes the lower triangle.
    const Eigen::Map<const Eigen::VectorXd> lam(lambda, m);
    const auto grad_l = [&](const Eigen::VectorXd& xv) {
      Eigen::VectorXd gf, g;
      Eigen::MatrixXd J;
      nlp_.Objective(xv, &gf);
      nlp_.Constraints(xv, &g, &J);
      return Eigen::VectorXd(obj_factor * gf + J.transpose() * lam);
    };
    const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(x, n);
    Eigen::MatrixXd H(n, n);
    const double h = 1e-5;
    for (int j = 0; j < n; ++j) {
      Eigen::VectorXd xp = x0, xm = x0;
      xp[j] += h;
      xm[j] -= h;
      H.col(j) = (grad_l(xp) - grad_l(xm)) / (2 * h);
    }
    int k = 0;
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j <= i; ++j, ++k) values[k] = 0.5 * (H(i, j) + H(j, i));
    }
    return H.allFinite();
  }

  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_L, const Ipopt::Number* z_U, Ipopt::Index m,
                         const Ipopt::Number*, const Ipopt::Number* lambda, Ipopt::Number obj_value,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    status_ = status;
    x_ = Eigen::Map<const Eigen::VectorXd>(x, n);
    z_l_ = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    z_u_ = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    lambda_ = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    objective_ = obj_value;
  }

  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  Eigen::VectorXd x_, z_l_, z_u_, lambda_;
  double objective_ = 0.0;

 private:
  const InterceptionNlp& nlp_;
  bool exact_hessian_;
  Eigen::VectorXd x0_;
  bool warm_;
  Eigen::VectorXd z_l0_, z_u0_, lambda0_;
  std::vector<std::pair<int, int>> structure_;
};

InterceptionStatus FromIpopt(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS: return InterceptionStatus::kSolved;
    case Ipopt::STOP_AT_ACCEPTABLE_POINT: return InterceptionStatus::kAcceptable;
    case Ipopt::LOCAL_INFEASIBILITY: return InterceptionStatus::kInfeasible;
    case Ipopt::MAXITER_EXCEEDED:
    case Ipopt::CPUTIME_EXCEEDED: return InterceptionStatus::kIterationLimit;
    default: return InterceptionStatus::kSolverError;
  }
}

}  // namespace

struct InterceptionPlanner::Impl {
  LynxModel model;
  InterceptionOptions options;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool app_ok = false;
  // The last solution, for warm starts.
  bool has_last = false;
  double last_t0 = 0.0;
  int last_face = 0;
  internal::SampleGrid last_grid;
  Eigen::VectorXd last_x, last_z_l, last_z_u, last_lambda;
  // The latest successful SolveOnce's primal and dual solution.
  Eigen::VectorXd result_x, result_z_l, result_z_u, result_lambda;

  Impl(const LynxModel& m, const InterceptionOptions& o) : model(m), options(o) {
    app = IpoptApplicationFactory();
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetIntegerValue("print_level", std::getenv("LYNX_IPOPT_PRINT") ? 5 : 0);
    if (std::getenv("LYNX_IPOPT_PRINT")) app->Options()->SetStringValue("print_timing_statistics", "yes");
    app->Options()->SetStringValue(
        "hessian_approximation",
        o.hessian == HessianMode::kLimitedMemory ? "limited-memory" : "exact");
    app->Options()->SetNumericValue("tol", o.tolerance);
    app->Options()->SetNumericValue("constr_viol_tol", o.tolerance);
    app->Options()->SetIntegerValue("max_iter", o.max_iterations);
    app->Options()->SetStringValue("linear_solver", "mumps");
    // MUMPS allocates mumps_mem_percent % more workspace than its estimate on
    // every factorisation (default 1000): most of the per-iteration cost here.
    app->Options()->SetIntegerValue("mumps_mem_percent", 1);
    app_ok = app->Initialize() == Ipopt::Solve_Succeeded;
  }

  // One Ipopt solve of nlp from x0 (with multipliers if warm). False, with
  // the result's status and message set, if it failed.
  bool SolveOnce(const InterceptionNlp& nlp, const Eigen::VectorXd& x0, bool warm,
                 const Eigen::VectorXd& z_l, const Eigen::VectorXd& z_u,
                 const Eigen::VectorXd& lambda, InterceptionResult* result) {
    const bool exact = options.hessian != HessianMode::kLimitedMemory;
    app->Options()->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    if (warm) {
      app->Options()->SetNumericValue("warm_start_bound_push", 1e-9);
      app->Options()->SetNumericValue("warm_start_mult_bound_push", 1e-9);
      app->Options()->SetNumericValue("mu_init", 1e-6);
      // Near the solution with a small barrier: the monotone (Fiacco-McCormick)
      // update skips the adaptive oracle's extra work (p99 19 -> 12 ms).
      app->Options()->SetStringValue("mu_strategy", "monotone");
    } else {
      app->Options()->SetNumericValue("mu_init", 0.1);
      // From afar, adaptive: half the iterations of monotone here.
      app->Options()->SetStringValue("mu_strategy", "adaptive");
    }
    Ipopt::SmartPtr<IpoptInterception> tnlp =
        warm ? new IpoptInterception(nlp, exact, x0, &z_l, &z_u, &lambda)
             : new IpoptInterception(nlp, exact, x0, nullptr, nullptr, nullptr);
    app->OptimizeTNLP(tnlp);  // the status is read from finalize_solution
    result->status = FromIpopt(tnlp->status_);
    result->iterations += IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
    if (tnlp->x_.size() != kNumVariables) {
      result->status = InterceptionStatus::kSolverError;
      result->message = "Ipopt returned no solution";
      return false;
    }
    result->plan = nlp.ToPlan(tnlp->x_);
    result->objective = tnlp->objective_;
    Eigen::VectorXd g, lo, hi;
    nlp.Constraints(tnlp->x_, &g, nullptr);
    nlp.ConstraintBounds(&lo, &hi);
    result->constraint_violation = std::max({(lo - g).maxCoeff(), (g - hi).maxCoeff(), 0.0});
    if (!result->ok()) {
      result->message = std::string("Ipopt: ") + ToString(result->status);
      return false;
    }
    result_x = tnlp->x_;
    result_z_l = tnlp->z_l_;
    result_z_u = tnlp->z_u_;
    result_lambda = tnlp->lambda_;
    return true;
  }

  InterceptionResult Solve(const JointVector& q0, const JointVector& qd0, double t0,
                           const BlockMotion& block, bool warm) {
    InterceptionResult result;
    std::string why;
    if (!options.IsValid(&why)) {
      result.message = "invalid options: " + why;
      return result;
    }
    if (!q0.allFinite() || !qd0.allFinite() || !std::isfinite(t0)) {
      result.message = "arm state or time not finite";
      return result;
    }
    if (!app_ok) {
      result.status = InterceptionStatus::kSolverError;
      result.message = "Ipopt failed to initialise";
      return result;
    }
    Eigen::VectorXd x0(kNumVariables);
    int face = 0;
    const bool use_warm = warm && has_last;
    if (use_warm) {
      // Shift in time: the approach point keeps its absolute time.
      x0 = last_x;
      x0[kT] = std::max(options.min_approach_duration_s, last_x[kT] - (t0 - last_t0));
      face = last_face;
    } else if (!internal::ColdStartGuess(model, options, q0, t0, block, &x0, &face)) {
      result.status = InterceptionStatus::kNoStart;
      result.message = "no top grasp of the block is reachable within the horizon";
      return result;
    }
    // The grid: the last solve's for a re-plan (its multipliers fit it), the
    // coarse one otherwise.
    internal::SampleGrid grid =
        use_warm ? last_grid : internal::SampleGrid::Uniform(options.samples_per_segment);
    Eigen::VectorXd z_l = last_z_l, z_u = last_z_u, lambda = last_lambda;
    bool warm_multipliers = use_warm;
    for (int pass = 0;; ++pass) {
      const InterceptionNlp nlp(model, options, q0, qd0, t0, block, face, grid);
      if (warm_multipliers && lambda.size() != nlp.num_constraints()) warm_multipliers = false;
      const bool ok = SolveOnce(nlp, x0, warm_multipliers, z_l, z_u, lambda, &result);
      if (!ok) return result;
      const internal::SampleGrid more = nlp.Violations(result_x);
      if (more.empty()) {
        result.grid_points = int(grid.approach.size() + grid.descent.size());
        has_last = true;
        last_t0 = t0;
        last_face = face;
        last_grid = grid;
        last_x = result_x;
        last_z_l = result_z_l;
        last_z_u = result_z_u;
        last_lambda = result_lambda;
        break;
      }
      if (pass == options.max_refinements) {
        result.status = InterceptionStatus::kIterationLimit;
        result.message = "the trajectory still breaks its limits between samples after " +
                         std::to_string(pass) + " refinements";
        return result;
      }
      // Re-solve on the refined grid from this solution; the rows it had
      // keep their multipliers, new rows start at zero.
      const std::vector<internal::RowKey> old_keys = nlp.RowKeys();
      grid = grid.Merged(more);
      const InterceptionNlp refined(model, options, q0, qd0, t0, block, face, grid);
      const std::vector<internal::RowKey> new_keys = refined.RowKeys();
      std::map<internal::RowKey, int> index;
      for (std::size_t i = 0; i < old_keys.size(); ++i) index[old_keys[i]] = int(i);
      lambda.setZero(refined.num_constraints());
      for (std::size_t i = 0; i < new_keys.size(); ++i) {
        const auto it = index.find(new_keys[i]);
        if (it != index.end()) lambda[long(i)] = result_lambda[it->second];
      }
      z_l = result_z_l;
      z_u = result_z_u;
      x0 = result_x;
      warm_multipliers = true;
      ++result.refinements;
    }
    return result;
  }

};

InterceptionPlanner::InterceptionPlanner(const LynxModel& model, const InterceptionOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {}
InterceptionPlanner::~InterceptionPlanner() = default;

InterceptionResult InterceptionPlanner::Plan(const JointVector& q0, const JointVector& qd0,
                                             double t0_s, const BlockMotion& block) {
  return impl_->Solve(q0, qd0, t0_s, block, false);
}

InterceptionResult InterceptionPlanner::Replan(const JointVector& q0, const JointVector& qd0,
                                               double t0_s, const BlockMotion& block) {
  return impl_->Solve(q0, qd0, t0_s, block, true);
}

void InterceptionPlanner::Reset() { impl_->has_last = false; }

}  // namespace lynxstack::ocp
