#include "lynxstack/sim/joint_controller.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

namespace lynxstack::sim {

JointLaw JointController::Linearize(double q_ref, double qd_ref, double q, double qd, double dt_s) {
  const double error = q_ref - q;
  integral_ += error * dt_s;
  // As control_toolbox::Pid without its antiwindup option (the default):
  // the integral *term* is clamped, the integral state is not (it winds up,
  // as the course's did).
  double i_term = gains_.i * integral_;
  if (gains_.integral_clamp > 0.0) {
    i_term = std::clamp(i_term, -gains_.integral_clamp, gains_.integral_clamp);
  }
  JointLaw law;
  law.u = gains_.p * error + i_term + gains_.d * qd_ref;
  law.p = gains_.p;
  law.d = gains_.d;
  law.lower = -limits_.effort;
  law.upper = limits_.effort;
  if (qd > limits_.velocity) law.upper = std::min(law.upper, 0.0);
  if (qd < -limits_.velocity) law.lower = std::max(law.lower, 0.0);
  if (q >= limits_.upper) law.upper = std::min(law.upper, 0.0);
  if (q <= limits_.lower) law.lower = std::max(law.lower, 0.0);
  law.velocity_limit = limits_.velocity;
  return law;
}

double JointLaw::ExplicitEffort(double qd) const { return std::clamp(u - d * qd, lower, upper); }

double JointController::Update(double q_ref, double qd_ref, double q, double qd, double dt_s) {
  return Linearize(q_ref, qd_ref, q, qd, dt_s).ExplicitEffort(qd);
}

CoupledVector SolveImplicitEfforts(const JointLaw* laws, const CoupledMatrix& A,
                                   const CoupledVector& a0, const CoupledVector& qd, double dt_s) {
  const int n = int(A.rows());
  // Warm start: the implicit laws with no limit binding, solved directly,
  //   (1 + dt K A) tau = u - K (qd + dt a0),
  // nonsingular (its eigenvalues are those of 1 + dt K^1/2 A K^1/2, >= 1),
  // then clamped. Where no limit binds this is the answer and the first
  // sweep confirms it; elsewhere the sweeps start near it.
  CoupledVector k(n);  // the laws' gains on the end-of-step velocity
  for (int i = 0; i < n; ++i) k[i] = laws[i].d + laws[i].p * dt_s;
  CoupledVector tau(n);
  {
    CoupledMatrix B(n, n);
    CoupledVector rhs(n);
    for (int i = 0; i < n; ++i) {
      B.row(i) = (dt_s * k[i]) * A.row(i);
      B(i, i) += 1.0;
      rhs[i] = laws[i].u - k[i] * (qd[i] + dt_s * a0[i]);
    }
    tau = B.partialPivLu().solve(rhs);
    for (int i = 0; i < n; ++i) tau[i] = std::clamp(tau[i], laws[i].lower, laws[i].upper);
  }
  // Projected Gauss-Seidel. Given the other efforts, joint i's end velocity
  // is c + a tau_i (a = dt A_ii > 0), and its rule has a closed form: the
  // law's tau = (u - k c) / (1 + k a); if that drives v+ past the limit, the
  // effort that just reaches it (or none, if reaching it needs braking);
  // then the saturation interval. Dividing row i by k_i makes the linear
  // part K^-1 + dt A, symmetric positive definite, on which Gauss-Seidel
  // projected on fixed bounds converges; the velocity caps make the bounds
  // depend on the other efforts, and it converged in every case tested
  // (tests/sim/joint_controller_test.cc: 2000 seeded cases).
  for (int sweep = 0; sweep < kMaxImplicitSweeps; ++sweep) {
    double change = 0.0, size = 0.0;
    for (int i = 0; i < n; ++i) {
      const JointLaw& law = laws[i];
      const double a = dt_s * A(i, i);
      const double c = qd[i] + dt_s * (a0[i] + A.row(i).dot(tau) - A(i, i) * tau[i]);
      double t = (law.u - k[i] * c) / (1.0 + k[i] * a);
      const double v = c + a * t;
      // (a = 0 before the arm's first M^-1: the effort cannot move v+.)
      if (a > 0.0 && std::abs(v) > law.velocity_limit && t * v > 0.0) {
        const double t_cap = ((v > 0.0 ? 1.0 : -1.0) * law.velocity_limit - c) / a;
        t = t_cap * t > 0.0 ? t_cap : 0.0;
      }
      t = std::clamp(t, law.lower, law.upper);
      change = std::max(change, std::abs(t - tau[i]));
      size = std::max(size, std::abs(t));
      tau[i] = t;
    }
    if (change <= 1e-13 * (1.0 + size)) break;
  }
  return tau;
}

}  // namespace lynxstack::sim
