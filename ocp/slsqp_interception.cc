#include "slsqp_interception.h"

#include <algorithm>
#include <nlopt.hpp>
#include <vector>

namespace lynxstack::ocp::internal {
namespace {

struct Context {
  const TrajectoryNlp* nlp;
  std::vector<int> rows;     // inequality k comes from constraint rows[k]...
  std::vector<double> sign;  // ...as sign * (g - bound) <= 0
  std::vector<double> bound;
  int evaluations = 0;
  // NLopt asks for the equalities and the inequalities at the same x in two
  // calls: evaluate the constraints (and their Jacobian) once per x.
  Eigen::VectorXd x_cached, g;
  Eigen::MatrixXd J;
  bool has_jacobian = false;

  void Evaluate(unsigned n, const double* x, bool need_jacobian) {
    const Eigen::Map<const Eigen::VectorXd> xv(x, n);
    if (x_cached.size() == xv.size() && x_cached == xv && (has_jacobian || !need_jacobian)) return;
    nlp->Constraints(xv, &g, need_jacobian ? &J : nullptr);
    x_cached = xv;
    has_jacobian = need_jacobian;
  }
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  ++c->evaluations;
  Eigen::VectorXd g;
  const double f = c->nlp->Objective(Eigen::Map<const Eigen::VectorXd>(x, n), grad ? &g : nullptr);
  if (grad) Eigen::Map<Eigen::VectorXd>(grad, n) = g;
  return f;
}

void Equalities(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  c->Evaluate(n, x, grad != nullptr);
  for (unsigned i = 0; i < m; ++i) {
    result[i] = c->g[i];
    if (grad) {
      for (unsigned j = 0; j < n; ++j) grad[i * n + j] = c->J(i, j);
    }
  }
}

void Inequalities(unsigned m, double* result, unsigned n, const double* x, double* grad,
                  void* data) {
  auto* c = static_cast<Context*>(data);
  c->Evaluate(n, x, grad != nullptr);
  for (unsigned k = 0; k < m; ++k) {
    const int r = c->rows[k];
    result[k] = c->sign[k] * (c->g[r] - c->bound[k]);
    if (grad) {
      for (unsigned j = 0; j < n; ++j) grad[k * n + j] = c->sign[k] * c->J(r, j);
    }
  }
}

}  // namespace

SlsqpOutcome SolveWithSlsqp(const TrajectoryNlp& nlp, const Eigen::VectorXd& x0, double tolerance,
                            int max_evaluations) {
  SlsqpOutcome out;
  Eigen::VectorXd xl, xu, gl, gu;
  nlp.VariableBounds(&xl, &xu);
  nlp.ConstraintBounds(&gl, &gu);
  Context c;
  c.nlp = &nlp;
  for (int r = nlp.num_equalities(); r < nlp.num_constraints(); ++r) {
    if (gl[r] > -1e19) {
      c.rows.push_back(r);
      c.sign.push_back(-1.0);
      c.bound.push_back(gl[r]);
    }
    if (gu[r] < 1e19) {
      c.rows.push_back(r);
      c.sign.push_back(1.0);
      c.bound.push_back(gu[r]);
    }
  }
  nlopt::opt opt(nlopt::LD_SLSQP, kNumVariables);
  opt.set_lower_bounds(std::vector<double>(xl.data(), xl.data() + xl.size()));
  opt.set_upper_bounds(std::vector<double>(xu.data(), xu.data() + xu.size()));
  opt.set_min_objective(Objective, &c);
  opt.add_equality_mconstraint(Equalities, &c,
                               std::vector<double>(std::size_t(nlp.num_equalities()), tolerance));
  opt.add_inequality_mconstraint(Inequalities, &c, std::vector<double>(c.rows.size(), tolerance));
  opt.set_ftol_rel(1e-10);
  opt.set_xtol_rel(1e-10);
  opt.set_maxeval(max_evaluations);
  std::vector<double> x(x0.data(), x0.data() + x0.size());
  for (int i = 0; i < kNumVariables; ++i)
    x[std::size_t(i)] = std::clamp(x[std::size_t(i)], xl[i], xu[i]);
  double f = 0.0;
  nlopt::result result = nlopt::FAILURE;
  try {
    result = opt.optimize(x, f);  // NLopt reports failures by throwing
  } catch (const std::exception& e) {
    out.message = e.what();
  }
  out.evaluations = c.evaluations;
  out.x = Eigen::Map<Eigen::VectorXd>(x.data(), kNumVariables);
  Eigen::VectorXd g;
  nlp.Constraints(out.x, &g, nullptr);
  out.violation = std::max({(gl - g).maxCoeff(), (g - gu).maxCoeff(), 0.0});
  out.success = result > 0 && result != nlopt::MAXEVAL_REACHED && out.violation <= 10 * tolerance;
  if (out.message.empty()) out.message = "nlopt result " + std::to_string(int(result));
  return out;
}

SlsqpRefinedOutcome SolveWithSlsqpRefined(
    const std::function<std::unique_ptr<TrajectoryNlp>(const SampleGrid&)>& make, SampleGrid grid,
    Eigen::VectorXd x0, double tolerance, int max_refinements) {
  SlsqpRefinedOutcome out;
  for (int pass = 0; pass <= max_refinements; ++pass) {
    const std::unique_ptr<TrajectoryNlp> nlp = make(grid);
    const SlsqpOutcome s = SolveWithSlsqp(*nlp, x0, tolerance, 2000);
    out.evaluations += s.evaluations;
    out.x = s.x;
    out.grid = grid;
    out.violation = s.violation;
    if (!s.success) return out;
    const SampleGrid more = nlp->Violations(s.x);
    if (more.empty()) {
      out.success = true;
      return out;
    }
    ++out.failed_checks;
    grid = grid.Merged(more);
    x0 = s.x;
  }
  return out;
}

}  // namespace lynxstack::ocp::internal
