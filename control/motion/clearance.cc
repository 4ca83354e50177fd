#include "lynxstack/control/motion/clearance.h"

#include <cmath>
#include <limits>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/forward_kinematics.h"

namespace lynxstack::control {

std::vector<Eigen::Vector3d> GripperPoints(const LynxModel& model, const JointVector& q,
                                           const Eigen::Isometry3d* X_EC_held) {
  const LynxFramePoses f = ForwardKinematicsAllFrames(model, q);
  const Eigen::Isometry3d& X_BE = f.X_BF[kNumArmJoints];
  std::vector<Eigen::Vector3d> points;
  points.reserve(25);
  const auto box = [&](const Eigen::Vector3d& c, const Eigen::Vector3d& h) {
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d s((k & 1) ? 1.0 : -1.0, (k & 2) ? 1.0 : -1.0, (k & 4) ? 1.0 : -1.0);
      points.push_back(X_BE * (c + s.cwiseProduct(h)));
    }
  };
  // The palm (sim's link 5 box) and the pads, open (GripperModel).
  box(model.link_com_m[4], Eigen::Vector3d(0.030, 0.012, 0.005));
  const GripperModel& g = model.gripper;
  const double pad_half_length = 0.5 * g.finger_length_m;
  const Eigen::Vector3d pad_half(0.5 * g.finger_thickness_m, 0.5 * g.finger_width_m,
                                 pad_half_length);
  const double x = g.open_half_width_m + 0.5 * g.finger_thickness_m;
  box(Eigen::Vector3d(x, 0.0, model.finger_com_z_E_m), pad_half);
  box(Eigen::Vector3d(-x, 0.0, model.finger_com_z_E_m), pad_half);
  points.push_back(f.X_BF[kNumArmJoints - 1].translation());  // wrist centre
  if (X_EC_held != nullptr) {
    const double h = 0.5 * course::kBlockEdgeM;
    const Eigen::Isometry3d X = X_BE * *X_EC_held;
    for (int k = 0; k < 8; ++k) {
      points.push_back(X * Eigen::Vector3d((k & 1) ? h : -h, (k & 2) ? h : -h, (k & 4) ? h : -h));
    }
  }
  return points;
}

double PathClearance(const LynxModel& model, const JointPath& path, double t0_s, double t1_s,
                     const std::vector<Column>& columns, const Eigen::Isometry3d* X_EC_held,
                     double dt_s) {
  double least = std::numeric_limits<double>::infinity();
  if (columns.empty()) return least;
  const int n = std::max(1, int(std::ceil((t1_s - t0_s) / dt_s)));
  for (int k = 0; k <= n; ++k) {
    JointVector q, qd;
    path.Sample(t0_s + (t1_s - t0_s) * k / n, &q, &qd);
    for (const Eigen::Vector3d& p : GripperPoints(model, q, X_EC_held)) {
      for (const Column& c : columns) {
        if ((p.head<2>() - c.center_B).norm() < c.radius_m)
          least = std::min(least, p.z() - c.top_z_m);
      }
    }
  }
  return least;
}

Column BlockColumn(const Eigen::Vector3d& p_B_block, double margin_m) {
  const double half = 0.5 * course::kBlockEdgeM;
  return {p_B_block.head<2>(), std::sqrt(2.0) * half + margin_m, p_B_block.z() + half};
}

}  // namespace lynxstack::control
