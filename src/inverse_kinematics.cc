#include "lynxstack/core/inverse_kinematics.h"

#include <algorithm>
#include <cmath>

#include "lynxstack/core/geometry.h"

namespace lynxstack {
namespace {

// Angles in the arm's plane. With e_r = (cos t1, sin t1, 0) the plane's
// outward direction and n = (-sin t1, cos t1, 0) its normal (the common axis
// z1 = z2 = z3 of the pitch joints), a rotation by theta about n takes e_r to
// cos(theta) e_r - sin(theta) e_z. So an in-plane vector v has the angle
// atan2(-v_z, v . e_r), and DH frames 2..4 have x axes at the angles
// t2, t2 + t3 and t2 + t3 + t4 (t_i = q_i + theta_offset_i), the approach
// axis z4 = n x x4 at t2 + t3 + t4 + pi/2, and y4 = z4 x x4 = -n.
struct ArmPlane {
  Eigen::Vector3d e_r;
  Eigen::Vector3d n;

  explicit ArmPlane(double theta1)
      : e_r(std::cos(theta1), std::sin(theta1), 0.0), n(-std::sin(theta1), std::cos(theta1), 0.0) {}

  double AngleOf(const Eigen::Vector3d& v) const { return std::atan2(-v.z(), v.dot(e_r)); }
  Eigen::Vector3d Direction(double angle) const {
    return std::cos(angle) * e_r - std::sin(angle) * Eigen::Vector3d::UnitZ();
  }
};

// The reachable orientation closest to R_target in the arm plane (see the
// header), as the rotation [x', z' x x', z'].
Eigen::Matrix3d ProjectOrientation(const ArmPlane& plane, const Eigen::Matrix3d& R_target) {
  const Eigen::Vector3d x_t = R_target.col(0);
  const Eigen::Vector3d z_t = R_target.col(2);
  Eigen::Vector3d z = z_t - z_t.dot(plane.n) * plane.n;
  if (z.norm() < 1e-12) {
    // The target points along the plane normal: every in-plane direction is at
    // 90 degrees. Take the one that lets the finger axis match exactly.
    z = plane.n.cross(x_t);
  }
  z.normalize();
  Eigen::Vector3d x = x_t - x_t.dot(z) * z;
  if (x.norm() < 1e-12) x = plane.n;  // x_t along z: any normal will do
  x.normalize();
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace

const char* ToString(IkStatus status) {
  switch (status) {
    case IkStatus::kExact:
      return "exact";
    case IkStatus::kApproximate:
      return "approximate";
    case IkStatus::kUnreachable:
      return "unreachable";
    case IkStatus::kInvalidInput:
      return "invalid_input";
  }
  return "unknown";
}

IkResult SolveIk(const LynxModel& model, const Eigen::Isometry3d& X_BE_target,
                 const IkOptions& options) {
  IkResult result;
  const Eigen::Matrix3d R_in = X_BE_target.linear();
  const Eigen::Vector3d p = X_BE_target.translation();
  if (!p.allFinite() || !R_in.allFinite()) {
    result.message = "target pose is not finite";
    return result;
  }
  const double orthonormality_error = OrthonormalityError(R_in);
  if (orthonormality_error > options.rotation_tolerance || R_in.determinant() <= 0.0) {
    result.message = "target rotation is not a rotation matrix";
    return result;
  }
  // Re-orthonormalise only a visibly rounded rotation: the SVD costs more
  // than the rest of the solve.
  const Eigen::Matrix3d R_target = orthonormality_error > 1e-12 ? NearestRotation(R_in) : R_in;

  const double d1 = model.base_height_m();
  const double a2 = model.upper_arm_length_m();
  const double a3 = model.forearm_length_m();
  const double d5 = model.wrist_to_tool_m();

  // Base yaw candidates (DH angle theta1): from the position, or on the base
  // axis from the approach axis (then the finger axis, via q5, is free).
  double azimuth = 0.0;
  if (std::hypot(p.x(), p.y()) > options.base_axis_tolerance_m) {
    azimuth = std::atan2(p.y(), p.x());
  } else {
    result.on_base_axis = true;
    const Eigen::Vector3d z_t = R_target.col(2);
    azimuth = std::hypot(z_t.x(), z_t.y()) > 1e-12 ? std::atan2(z_t.y(), z_t.x())
                                                   : model.dh[0].theta_offset_rad;
  }

  const ArmPlane plane0(azimuth);
  const Eigen::Matrix3d R_reached = ProjectOrientation(plane0, R_target);
  result.X_BE_reached = MakePose(R_reached, p);
  result.orientation_error_rad = RotationAngleBetween(R_target, R_reached);
  const bool exact = result.orientation_error_rad <= options.exact_tolerance_rad;

  const Eigen::Vector3d z = R_reached.col(2);
  const Eigen::Vector3d x = R_reached.col(0);
  const Eigen::Vector3d p_wrist = p - d5 * z;
  bool position_reachable = false;
  result.solutions.reserve(4);

  for (const double theta1 : {azimuth, azimuth + M_PI}) {
    // The AL5D's q1 range is shorter than pi: usually only one candidate is
    // in it, and the other is skipped before any work (q1 is re-checked with
    // the rest below).
    const double q1 = WrapToPi(theta1 - model.dh[0].theta_offset_rad);
    if (q1 < model.limits[0].lower_rad - options.limit_tolerance_rad ||
        q1 > model.limits[0].upper_rad + options.limit_tolerance_rad) {
      // Still note whether the position is within reach, for the message.
      const Eigen::Vector3d rel = p_wrist - Eigen::Vector3d(0.0, 0.0, model.base_height_m());
      const double reach2 = (a2 + a3) * (a2 + a3) * (1.0 + options.reach_tolerance);
      const double fold2 = (a2 - a3) * (a2 - a3) * (1.0 - options.reach_tolerance);
      const double dist2 = rel.squaredNorm();
      position_reachable |= dist2 <= reach2 && dist2 >= fold2;
      continue;
    }
    const ArmPlane plane(theta1);
    const double theta234 = plane.AngleOf(z) - M_PI / 2;
    // Wrist centre in the plane's angle coordinates, relative to the shoulder.
    const Eigen::Vector3d rel = p_wrist - Eigen::Vector3d(0.0, 0.0, d1);
    const double u = rel.dot(plane.e_r);
    const double v = -rel.z();
    double c3 = (u * u + v * v - a2 * a2 - a3 * a3) / (2.0 * a2 * a3);
    if (std::abs(c3) > 1.0 + options.reach_tolerance) continue;
    position_reachable = true;
    c3 = std::clamp(c3, -1.0, 1.0);
    const double s3_abs = std::sqrt(std::max(0.0, 1.0 - c3 * c3));
    const Eigen::Vector3d x4_base = plane.Direction(theta234);
    const double theta5 = std::atan2(-x.dot(plane.n), x.dot(x4_base));
    for (const double s3 : {s3_abs, -s3_abs}) {
      const double theta3 = std::atan2(s3, c3);
      const double theta2 = std::atan2(v, u) - std::atan2(a3 * s3, a2 + a3 * c3);
      const double theta4 = theta234 - theta2 - theta3;
      const double thetas[kNumArmJoints] = {theta1, theta2, theta3, theta4, theta5};
      JointVector q;
      for (int i = 0; i < kNumArmJoints; ++i) {
        q[i] = WrapToPi(thetas[i] - model.dh[i].theta_offset_rad);
      }
      if (!model.WithinLimits(q, options.limit_tolerance_rad)) continue;
      q = q.cwiseMax(model.lower_limits()).cwiseMin(model.upper_limits());
      const bool duplicate =
          std::any_of(result.solutions.begin(), result.solutions.end(),
                      [&q](const JointVector& other) { return (other - q).norm() < 1e-12; });
      if (!duplicate) result.solutions.push_back(q);
    }
  }

  const JointVector q_ref = options.q_reference.value_or(JointVector::Zero());
  // Insertion sort: at most four entries, and no allocation (stable_sort's
  // buffer cost more than the solve).
  std::vector<JointVector>& sols = result.solutions;
  for (std::size_t i = 1; i < sols.size(); ++i) {
    for (std::size_t j = i;
         j > 0 && (sols[j] - q_ref).squaredNorm() < (sols[j - 1] - q_ref).squaredNorm(); --j) {
      std::swap(sols[j], sols[j - 1]);
    }
  }

  if (result.solutions.empty()) {
    result.status = IkStatus::kUnreachable;
    result.message = position_reachable
                         ? "every configuration reaching the position is outside the joint limits"
                         : "position is beyond the arm's reach";
  } else {
    result.status = exact ? IkStatus::kExact : IkStatus::kApproximate;
  }
  return result;
}

}  // namespace lynxstack
