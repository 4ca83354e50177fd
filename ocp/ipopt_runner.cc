#include "ipopt_runner.h"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <cmath>
#include <map>

namespace lynxstack::ocp::internal {
namespace {

// Multipliers below this fraction of the largest are left out of the
// differenced Hessian (eval_h).
constexpr double kNegligibleMultiplier = 1e-6;

// Ipopt's view of a TrajectoryNlp: sparse Jacobian from the NLP's structure;
// the Hessian of the Lagrangian by forward or central differences of its
// exact gradient (HessianMode), or none (L-BFGS).
class IpoptTrajectory final : public Ipopt::TNLP {
 public:
  IpoptTrajectory(const TrajectoryNlp& nlp, HessianMode hessian, const PrimalDual& start)
      : nlp_(nlp),
        hessian_(hessian),
        exact_hessian_(hessian != HessianMode::kLimitedMemory),
        start_(start),
        warm_(start.lambda.size() == nlp.num_constraints()),
        structure_(nlp.JacobianStructure()) {}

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
    if (init_x) Eigen::Map<Eigen::VectorXd>(x, n) = start_.x;
    if ((init_z || init_lambda) && !warm_) return false;
    if (init_z) {
      Eigen::Map<Eigen::VectorXd>(z_L, n) = start_.z_l;
      Eigen::Map<Eigen::VectorXd>(z_U, n) = start_.z_u;
    }
    if (init_lambda) Eigen::Map<Eigen::VectorXd>(lambda, m) = start_.lambda;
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

  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index m,
              Ipopt::Number* g) override {
    Eigen::VectorXd gv;
    nlp_.Constraints(Eigen::Map<const Eigen::VectorXd>(x, n), &gv, nullptr);
    Eigen::Map<Eigen::VectorXd>(g, m) = gv;
    return gv.allFinite();
  }

  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Index, Ipopt::Index,
                  Ipopt::Index* i_row, Ipopt::Index* j_col, Ipopt::Number* values) override {
    if (values == nullptr) {
      for (std::size_t k = 0; k < structure_.size(); ++k) {
        i_row[k] = structure_[k].first;
        j_col[k] = structure_[k].second;
      }
      return true;
    }
    Eigen::VectorXd g;
    Eigen::MatrixXd J;
    nlp_.Constraints(Eigen::Map<const Eigen::VectorXd>(x, n), &g, &J);
    for (std::size_t k = 0; k < structure_.size(); ++k) {
      values[k] = J(structure_[k].first, structure_[k].second);
    }
    return J.allFinite();
  }

  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool, Ipopt::Index, Ipopt::Index* i_row,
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
    // H = d/dx (obj_factor grad f + J^T lambda), by differences of the
    // exact gradient, symmetrised; Ipopt takes the lower triangle. Forward
    // (step 1e-7: truncation ~1e-7, rounding ~1e-9 on O(1) variables) or
    // central (step 1e-5: truncation ~1e-10, rounding ~1e-11).
    const Eigen::Map<const Eigen::VectorXd> lam(lambda, m);
    // Rows whose multiplier is below 1e-6 of the largest (inactive
    // inequalities near the optimum: mu / slack) add nothing the
    // differencing can resolve to the Hessian: their kinematics are skipped.
    const double lambda_floor = kNegligibleMultiplier * std::max(1.0, lam.cwiseAbs().maxCoeff());
    std::vector<bool> needed(static_cast<std::size_t>(m));
    for (int i = 0; i < m; ++i) needed[std::size_t(i)] = std::abs(lambda[i]) > lambda_floor;
    const auto grad_l = [&](const Eigen::VectorXd& xv) {
      Eigen::VectorXd gf, g;
      Eigen::MatrixXd J;
      nlp_.Objective(xv, &gf);
      nlp_.Constraints(xv, &g, &J, &needed);
      return Eigen::VectorXd(obj_factor * gf + J.transpose() * lam);
    };
    const Eigen::VectorXd x0 = Eigen::Map<const Eigen::VectorXd>(x, n);
    Eigen::MatrixXd H(n, n);
    if (hessian_ == HessianMode::kForwardDifferenceOfGradient) {
      const double h = 1e-7;
      const Eigen::VectorXd g0 = grad_l(x0);
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd xp = x0;
        xp[j] += h;
        H.col(j) = (grad_l(xp) - g0) / h;
      }
    } else {
      const double h = 1e-5;
      for (int j = 0; j < n; ++j) {
        Eigen::VectorXd xp = x0, xm = x0;
        xp[j] += h;
        xm[j] -= h;
        H.col(j) = (grad_l(xp) - grad_l(xm)) / (2 * h);
      }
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
    solution_.x = Eigen::Map<const Eigen::VectorXd>(x, n);
    solution_.z_l = Eigen::Map<const Eigen::VectorXd>(z_L, n);
    solution_.z_u = Eigen::Map<const Eigen::VectorXd>(z_U, n);
    solution_.lambda = Eigen::Map<const Eigen::VectorXd>(lambda, m);
    objective_ = obj_value;
  }

  Ipopt::SolverReturn status_ = Ipopt::INTERNAL_ERROR;
  PrimalDual solution_;
  double objective_ = 0.0;

 private:
  const TrajectoryNlp& nlp_;
  HessianMode hessian_;
  bool exact_hessian_;
  PrimalDual start_;
  bool warm_;
  std::vector<std::pair<int, int>> structure_;
};

RunStatus FromIpopt(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
      return RunStatus::kSolved;
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return RunStatus::kAcceptable;
    case Ipopt::LOCAL_INFEASIBILITY:
      return RunStatus::kInfeasible;
    case Ipopt::MAXITER_EXCEEDED:
    case Ipopt::CPUTIME_EXCEEDED:
      return RunStatus::kIterationLimit;
    default:
      return RunStatus::kSolverError;
  }
}

const char* Name(Ipopt::SolverReturn s) {
  switch (s) {
    case Ipopt::SUCCESS:
      return "SUCCESS";
    case Ipopt::MAXITER_EXCEEDED:
      return "MAXITER_EXCEEDED";
    case Ipopt::CPUTIME_EXCEEDED:
      return "CPUTIME_EXCEEDED";
    case Ipopt::STOP_AT_TINY_STEP:
      return "STOP_AT_TINY_STEP";
    case Ipopt::STOP_AT_ACCEPTABLE_POINT:
      return "STOP_AT_ACCEPTABLE_POINT";
    case Ipopt::LOCAL_INFEASIBILITY:
      return "LOCAL_INFEASIBILITY";
    case Ipopt::USER_REQUESTED_STOP:
      return "USER_REQUESTED_STOP";
    case Ipopt::FEASIBLE_POINT_FOUND:
      return "FEASIBLE_POINT_FOUND";
    case Ipopt::DIVERGING_ITERATES:
      return "DIVERGING_ITERATES";
    case Ipopt::RESTORATION_FAILURE:
      return "RESTORATION_FAILURE";
    case Ipopt::ERROR_IN_STEP_COMPUTATION:
      return "ERROR_IN_STEP_COMPUTATION";
    case Ipopt::INVALID_NUMBER_DETECTED:
      return "INVALID_NUMBER_DETECTED";
    case Ipopt::TOO_FEW_DEGREES_OF_FREEDOM:
      return "TOO_FEW_DEGREES_OF_FREEDOM";
    case Ipopt::INVALID_OPTION:
      return "INVALID_OPTION";
    case Ipopt::OUT_OF_MEMORY:
      return "OUT_OF_MEMORY";
    case Ipopt::INTERNAL_ERROR:
      return "INTERNAL_ERROR";
    case Ipopt::UNASSIGNED:
      return "UNASSIGNED";
  }
  return "UNKNOWN";
}

const char* Name(RunStatus s) {
  switch (s) {
    case RunStatus::kSolved:
      return "solved";
    case RunStatus::kAcceptable:
      return "acceptable";
    case RunStatus::kInfeasible:
      return "infeasible";
    case RunStatus::kIterationLimit:
      return "iteration_limit";
    case RunStatus::kSolverError:
      return "solver_error";
  }
  return "unknown";
}

}  // namespace

struct IpoptRunner::Impl {
  TrajectorySettings settings;
  bool exact_hessian;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  bool app_ok = false;

  explicit Impl(const TrajectorySettings& s)
      : settings(s), exact_hessian(s.hessian != HessianMode::kLimitedMemory) {
    app = IpoptApplicationFactory();
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetIntegerValue("print_level", s.print_level);
    if (s.print_level >= 5) app->Options()->SetStringValue("print_timing_statistics", "yes");
    app->Options()->SetStringValue("hessian_approximation",
                                   exact_hessian ? "exact" : "limited-memory");
    app->Options()->SetNumericValue("tol", s.tolerance);
    app->Options()->SetNumericValue("constr_viol_tol", s.tolerance);
    app->Options()->SetIntegerValue("max_iter", s.max_iterations);
    app->Options()->SetStringValue("linear_solver", "mumps");
    // MUMPS allocates mumps_mem_percent % more workspace than its estimate on
    // every factorisation (default 1000); docs/ARCHITECTURE.md, "Known pitfalls".
    app->Options()->SetIntegerValue("mumps_mem_percent", 1);
    app_ok = app->Initialize() == Ipopt::Solve_Succeeded;
  }

  // One Ipopt solve; fills out's status, message, solution, objective,
  // violation, and adds the iterations.
  void SolveOnce(const TrajectoryNlp& nlp, const PrimalDual& start, int max_iterations,
                 RunOutcome* out) {
    app->Options()->SetIntegerValue("max_iter", max_iterations);
    const bool warm = start.lambda.size() == nlp.num_constraints();
    app->Options()->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    if (warm) {
      app->Options()->SetNumericValue("warm_start_bound_push", 1e-9);
      app->Options()->SetNumericValue("warm_start_mult_bound_push", 1e-9);
      // A small initial barrier: the warm point is near the solution, and a
      // large one would first push it away from its active bounds (the
      // values tried are in docs/BENCHMARKS.md).
      app->Options()->SetNumericValue("mu_init", 1e-8);
      // Near the solution with a small barrier: the monotone update skips
      // the adaptive oracle's extra work (docs/BENCHMARKS.md).
      app->Options()->SetStringValue("mu_strategy", "monotone");
    } else {
      app->Options()->SetNumericValue("mu_init", 0.1);
      // From afar, adaptive: half the iterations of monotone here.
      app->Options()->SetStringValue("mu_strategy", "adaptive");
    }
    Ipopt::SmartPtr<IpoptTrajectory> tnlp = new IpoptTrajectory(nlp, settings.hessian, start);
    app->OptimizeTNLP(tnlp);  // the status is read from finalize_solution
    out->status = FromIpopt(tnlp->status_);
    out->ipopt_status = int(tnlp->status_);
    out->ipopt_status_name = Name(tnlp->status_);
    out->iterations += IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
    if (tnlp->solution_.x.size() != kNumVariables) {
      out->status = RunStatus::kSolverError;
      out->message = "Ipopt returned no solution";
      return;
    }
    out->solution = tnlp->solution_;
    out->objective = tnlp->objective_;
    Eigen::VectorXd g, lo, hi;
    nlp.Constraints(out->solution.x, &g, nullptr);
    nlp.ConstraintBounds(&lo, &hi);
    out->constraint_violation = std::max({(lo - g).maxCoeff(), (g - hi).maxCoeff(), 0.0});
    if (!out->ok()) {
      out->message =
          std::string("Ipopt: ") + Name(out->status) + " (" + out->ipopt_status_name + ")";
    }
  }
};

void Summarise(const RunOutcome& run, SolverSummary* summary) {
  switch (run.status) {
    case RunStatus::kSolved:
      summary->status = PlanStatus::kSolved;
      break;
    case RunStatus::kAcceptable:
      summary->status = PlanStatus::kAcceptable;
      break;
    case RunStatus::kInfeasible:
      summary->status = PlanStatus::kInfeasible;
      break;
    case RunStatus::kIterationLimit:
      summary->status = PlanStatus::kIterationLimit;
      break;
    case RunStatus::kSolverError:
      summary->status = PlanStatus::kSolverError;
      break;
  }
  summary->message = run.message;
  summary->ipopt_status = run.ipopt_status;
  summary->ipopt_status_name = run.ipopt_status_name;
  summary->iterations = run.iterations;
  summary->refinements = run.refinements;
  summary->objective = run.objective;
  summary->constraint_violation = run.constraint_violation;
}

IpoptRunner::IpoptRunner(const TrajectorySettings& settings)
    : impl_(std::make_unique<Impl>(settings)) {}
IpoptRunner::~IpoptRunner() = default;
bool IpoptRunner::initialised() const { return impl_->app_ok; }

RunOutcome IpoptRunner::SolveRefined(
    const std::function<std::unique_ptr<TrajectoryNlp>(const SampleGrid&)>& make, SampleGrid grid,
    const PrimalDual& start, int max_total_iterations) {
  RunOutcome out;
  if (!impl_->app_ok) {
    out.message = "Ipopt failed to initialise";
    return out;
  }
  PrimalDual from = start;
  std::unique_ptr<TrajectoryNlp> nlp = make(grid);
  for (int pass = 0;; ++pass) {
    int max_iterations = impl_->settings.max_iterations;
    if (max_total_iterations > 0) {
      max_iterations = std::min(max_iterations, max_total_iterations - out.iterations);
      if (max_iterations <= 0) {
        out.status = RunStatus::kIterationLimit;
        out.message = "the re-solves after the check pass spent the " +
                      std::to_string(max_total_iterations) + " iterations allowed";
        return out;
      }
    }
    // Only now the grid of the solve and its count: a budget spent before
    // it leaves the last solve's grid beside its solution.
    out.grid = grid;
    if (pass > 0) ++out.refinements;
    impl_->SolveOnce(*nlp, from, max_iterations, &out);
    if (!out.ok()) return out;
    const SampleGrid more = nlp->Violations(out.solution.x);
    if (more.empty()) return out;
    if (pass == impl_->settings.max_refinements) {
      out.status = RunStatus::kIterationLimit;
      out.message = "the trajectory still breaks its limits between samples after " +
                    std::to_string(pass) + " refinements";
      return out;
    }
    // Re-solve on the refined grid from this solution; the rows it had
    // keep their multipliers, new rows start at zero.
    grid = grid.Merged(more);
    std::unique_ptr<TrajectoryNlp> refined = make(grid);
    const std::vector<RowKey> old_keys = nlp->RowKeys(), new_keys = refined->RowKeys();
    std::map<RowKey, int> index;
    for (std::size_t i = 0; i < old_keys.size(); ++i) index[old_keys[i]] = int(i);
    from = out.solution;
    from.lambda.setZero(long(new_keys.size()));
    for (std::size_t i = 0; i < new_keys.size(); ++i) {
      const auto it = index.find(new_keys[i]);
      if (it != index.end()) from.lambda[long(i)] = out.solution.lambda[it->second];
    }
    nlp = std::move(refined);
  }
}

}  // namespace lynxstack::ocp::internal
