#include "lynxstack/ocp/interception.h"

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <limits>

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
  if (!(acceleration_limits.minCoeff() > 0) || samples_per_segment < 4 || max_iterations < 1 ||
      !(tolerance > 0) || !(limit_margin >= 0 && limit_margin < 0.5)) {
    return fail("acceleration limits > 0, samples >= 4, iterations >= 1, tolerance > 0, margin in [0, 0.5)");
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
  IpoptInterception(const InterceptionNlp& nlp, const Eigen::VectorXd& x0,
                    const Eigen::VectorXd* z_l, const Eigen::VectorXd* z_u,
                    const Eigen::VectorXd* lambda)
      : nlp_(nlp), x0_(x0), warm_(z_l != nullptr), structure_(nlp.JacobianStructure()) {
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
    nnz_h_lag = 0;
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
  Eigen::VectorXd last_x, last_z_l, last_z_u, last_lambda;

  Impl(const LynxModel& m, const InterceptionOptions& o) : model(m), options(o) {
    app = IpoptApplicationFactory();
    app->Options()->SetStringValue("sb", "yes");
    app->Options()->SetIntegerValue("print_level", std::getenv("LYNX_IPOPT_PRINT") ? 5 : 0);
    if (std::getenv("LYNX_IPOPT_PRINT")) app->Options()->SetStringValue("print_timing_statistics", "yes");
    app->Options()->SetStringValue("hessian_approximation", "limited-memory");
    app->Options()->SetNumericValue("tol", o.tolerance);
    app->Options()->SetNumericValue("constr_viol_tol", o.tolerance);
    app->Options()->SetIntegerValue("max_iter", o.max_iterations);
    app->Options()->SetStringValue("mu_strategy", "adaptive");
    app->Options()->SetStringValue("linear_solver", "mumps");
    // MUMPS allocates mumps_mem_percent % more workspace than its estimate on
    // every factorisation (default 1000): most of the per-iteration cost here.
    app->Options()->SetIntegerValue("mumps_mem_percent", 1);
    app_ok = app->Initialize() == Ipopt::Solve_Succeeded;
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
    const InterceptionNlp nlp(model, options, q0, qd0, t0, block, face);
    if (use_warm && last_lambda.size() != nlp.num_constraints()) has_last = false;
    app->Options()->SetStringValue("warm_start_init_point", use_warm && has_last ? "yes" : "no");
    if (use_warm && has_last) {
      app->Options()->SetNumericValue("warm_start_bound_push", 1e-9);
      app->Options()->SetNumericValue("warm_start_mult_bound_push", 1e-9);
      app->Options()->SetNumericValue("mu_init", 1e-6);
    } else {
      app->Options()->SetNumericValue("mu_init", 0.1);
    }
    Ipopt::SmartPtr<IpoptInterception> tnlp =
        use_warm && has_last ? new IpoptInterception(nlp, x0, &last_z_l, &last_z_u, &last_lambda)
                             : new IpoptInterception(nlp, x0, nullptr, nullptr, nullptr);
    const Ipopt::ApplicationReturnStatus rs = app->OptimizeTNLP(tnlp);
    (void)rs;
    result.status = FromIpopt(tnlp->status_);
    if (tnlp->x_.size() != kNumVariables) {
      result.status = InterceptionStatus::kSolverError;
      result.message = "Ipopt returned no solution";
      return result;
    }
    result.plan = nlp.ToPlan(tnlp->x_);
    result.objective = tnlp->objective_;
    result.iterations = IsValid(app->Statistics()) ? app->Statistics()->IterationCount() : 0;
    Eigen::VectorXd g, lo, hi;
    nlp.Constraints(tnlp->x_, &g, nullptr);
    nlp.ConstraintBounds(&lo, &hi);
    result.constraint_violation = std::max((lo - g).maxCoeff(), (g - hi).maxCoeff());
    result.constraint_violation = std::max(result.constraint_violation, 0.0);
    if (result.ok()) {
      has_last = true;
      last_t0 = t0;
      last_face = face;
      last_x = tnlp->x_;
      last_z_l = tnlp->z_l_;
      last_z_u = tnlp->z_u_;
      last_lambda = tnlp->lambda_;
    } else {
      result.message = std::string("Ipopt: ") + ToString(result.status);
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
