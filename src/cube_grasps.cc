#include "lynxstack/core/cube_grasps.h"

#include <algorithm>
#include <cmath>

#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"

namespace lynxstack {
namespace {

Eigen::Matrix3d FrameFromAxes(const Eigen::Vector3d& x, const Eigen::Vector3d& z) {
  Eigen::Matrix3d R;
  R.col(0) = x;
  R.col(1) = z.cross(x);
  R.col(2) = z;
  return R;
}

}  // namespace

Eigen::Matrix3d TopGraspRotation(double yaw_rad) {
  return FrameFromAxes(Eigen::Vector3d(std::cos(yaw_rad), std::sin(yaw_rad), 0.0),
                       -Eigen::Vector3d::UnitZ());
}

const char* ToString(GraspKind kind) { return kind == GraspKind::kTop ? "top" : "side"; }

std::vector<CubeGrasp> FeasibleCubeGrasps(const LynxModel& model, const Eigen::Isometry3d& X_BC,
                                          const CubeGraspOptions& options) {
  const Eigen::Matrix3d& R_BC = X_BC.linear();
  const Eigen::Vector3d p_BC = X_BC.translation();
  const Eigen::Vector3d e_z = Eigen::Vector3d::UnitZ();

  // The cube axis nearest the vertical is "up"; the next one in cyclic order
  // gives the horizontal face normal u (projected, for a tilted cube).
  int up = 0;
  for (int i = 1; i < 3; ++i) {
    if (std::abs(R_BC(2, i)) > std::abs(R_BC(2, up))) up = i;
  }
  const double tilt = std::acos(std::min(1.0, std::abs(R_BC(2, up))));
  Eigen::Vector3d u = R_BC.col((up + 1) % 3);
  u.z() = 0.0;
  u.normalize();

  struct Candidate {
    GraspKind kind;
    int index;
    Eigen::Matrix3d R_BE;
    double misalignment;
  };
  std::vector<Candidate> candidates;
  for (int k = 0; k < 4; ++k) {
    const Eigen::Vector3d x = RotZ(k * M_PI / 2) * u;
    candidates.push_back({GraspKind::kTop, k, FrameFromAxes(x, -e_z), tilt});
  }
  const Eigen::Vector2d radial = p_BC.head<2>();
  if (options.include_side_grasps && radial.norm() > 1e-9) {
    const Eigen::Vector3d z(radial.x() / radial.norm(), radial.y() / radial.norm(), 0.0);
    const Eigen::Vector3d x = e_z.cross(z);
    // Yaw between x and the nearest of the lines u, e_z x u, folded to [0, pi/4].
    const double yaw = std::atan2(u.cross(x).z(), u.dot(x));
    const double yaw_error = std::abs(std::remainder(yaw, M_PI / 2));
    const double misalignment = std::max(tilt, yaw_error);
    candidates.push_back({GraspKind::kSide, 0, FrameFromAxes(x, z), misalignment});
    candidates.push_back({GraspKind::kSide, 1, FrameFromAxes(-x, z), misalignment});
  }

  IkOptions ik_options;
  ik_options.q_reference = options.q_reference;
  const JointVector q_ref = options.q_reference.value_or(JointVector::Zero());
  std::vector<CubeGrasp> grasps;
  for (const Candidate& c : candidates) {
    if (c.misalignment > options.max_misalignment_rad) continue;
    const Eigen::Isometry3d X_BE = MakePose(c.R_BE, p_BC);
    const IkResult ik = SolveIk(model, X_BE, ik_options);
    if (!ik.exact()) continue;
    for (const JointVector& q : ik.solutions) {
      grasps.push_back({c.kind, c.index, X_BE, c.misalignment, q});
    }
  }
  std::stable_sort(grasps.begin(), grasps.end(), [&q_ref](const CubeGrasp& a, const CubeGrasp& b) {
    if (a.kind != b.kind) return a.kind == GraspKind::kTop;
    return (a.q - q_ref).squaredNorm() < (b.q - q_ref).squaredNorm();
  });
  return grasps;
}

}  // namespace lynxstack
