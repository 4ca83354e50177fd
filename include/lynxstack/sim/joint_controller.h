#pragma once

// The course's joint controllers: a ros_control JointPositionController (PID
// on the position error, D on the velocity error, no derivative kick) whose
// effort is then saturated as ros_control's EffortJointSaturationHandle does.
//
//   e      = q_ref - q
//   i     += e dt;      I-term = clamp(I i, -i_clamp, i_clamp)  (i itself is
//                       not clamped: control_toolbox's default, no antiwindup)
//   tau    = P e + I-term + D (qd_ref - qd)
//   tau    = clamp(tau, -effort_limit, effort_limit)
//   beyond the velocity limit (|qd| > v_max) no effort that would speed the
//   joint up further; at a position limit none that pushes further out.
//
// qd_ref is zero in the course (a pure position controller); lynxstack's own
// policies may feed a velocity forward. Units: rad, rad/s, N m for the arm
// joints; m, m/s, N for the fingers.

#include <Eigen/Core>
#include <limits>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::sim {

struct JointControllerLimits {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  double velocity = std::numeric_limits<double>::infinity();
  double effort = std::numeric_limits<double>::infinity();
};

// One step of a joint's PID law, as a function of the velocity v and the
// position q + dt v the joint has at the end of the step:
//   tau(v) = u - (D + P dt) v      (implicit: the state the step ends in)
// The explicit law, evaluated at the step's start (v = qd, no P dt), is
//   tau = u - D qd.
// [lower, upper] is the saturation interval (effort, velocity and position
// limits), taken at the step's start.
struct JointLaw {
  double u = 0.0;      // P e + I-term + D qd_ref
  double p = 0.0;      // P
  double d = 0.0;      // D
  double lower = 0.0;  // saturation interval of tau
  double upper = 0.0;
  // |v| the effort may not drive the joint past (implicit form only).
  double velocity_limit = std::numeric_limits<double>::infinity();

  // The explicit law's saturated effort at the step's start velocity qd.
  double ExplicitEffort(double qd) const;
};

class JointController {
 public:
  JointController(const PidGains& gains, const JointControllerLimits& limits)
      : gains_(gains), limits_(limits) {}

  // This step's law (length dt_s); advances the integral state.
  JointLaw Linearize(double q_ref, double qd_ref, double q, double qd, double dt_s);
  // The explicit, saturated effort for this step; advances the integral.
  double Update(double q_ref, double qd_ref, double q, double qd, double dt_s);

  void Reset() { integral_ = 0.0; }

 private:
  PidGains gains_;
  JointControllerLimits limits_;
  double integral_ = 0.0;
};

// Sizes up to kMaxCoupledJoints, kept off the heap (this runs every step).
inline constexpr int kMaxCoupledJoints = 8;
inline constexpr int kMaxImplicitSweeps = 200;
using CoupledMatrix =
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxCoupledJoints, kMaxCoupledJoints>;
using CoupledVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxCoupledJoints, 1>;

// The efforts of n coupled joints whose PID laws are taken at the end of the
// step (a "stable PD", Tan, Liu and Turk 2011), for semi-implicit Euler:
//   v+ = qd + dt (a0 + A tau),   tau_i = u_i - k_i v+_i,  k_i = D_i + P_i dt
// with A = M^-1 the joints' inverse mass matrix and a0 the acceleration the
// joints would have without these efforts (gravity, Coriolis, contact). So
//   (1 + dt K A) tau = u - K (qd + dt a0).
// Where the law would drive v+ past its velocity limit, the effort that just
// reaches the limit instead (none, if reaching it needs braking harder than
// coasting); then the saturation interval. Solved by projected Gauss-Seidel,
// warm-started from the direct solve of the laws with no limit binding, to
// a relative change of 1e-13 (at most kMaxImplicitSweeps sweeps), so the
// result is the implicit law's effort wherever neither limit binds. Where
// the explicit law needs D dt (M^-1)_jj < 2 to be stable, this is stable at
// any step; and it holds the velocity limit at the end of each step, where
// the explicit rule (no effort that speeds up a joint already past it) lets
// a light joint overshoot it by (tau_max / I) dt a step.
CoupledVector SolveImplicitEfforts(const JointLaw* laws, const CoupledMatrix& A,
                                   const CoupledVector& a0, const CoupledVector& qd, double dt_s);

}  // namespace lynxstack::sim
