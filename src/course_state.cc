#include "lynxstack/core/course_state.h"

#include <Eigen/Geometry>
#include <cmath>

namespace lynxstack {
namespace {

double Round3(double v) { return std::round(v * 1000.0) / 1000.0; }

}  // namespace

std::pair<CourseVector, CourseVector> CourseRounded(const ArmState& s) {
  CourseVector q{}, qd{};
  for (int i = 0; i < kNumArmJoints; ++i) {
    q[std::size_t(i)] = Round3(s.q[i]);
    qd[std::size_t(i)] = Round3(s.qd[i]);
  }
  q[5] = Round3(s.gripper_mm);
  qd[5] = Round3(s.gripper_rate_mm_per_s);
  return {q, qd};
}

void CourseObjects::Update(const std::vector<BlockSample>& samples) {
  for (const BlockSample& s : samples) {
    auto [it, inserted] = seen_.try_emplace(s.name, Seen{s, s, false});
    if (!inserted) {
      it->second.previous = it->second.latest;
      it->second.latest = s;
      it->second.has_previous = true;
    }
  }
}

CourseObjectState CourseObjects::State() const {
  CourseObjectState out;
  for (const auto& [name, seen] : seen_) {
    Eigen::Matrix4d T = seen.latest.X_WB.matrix();
    T.topRightCorner<3, 1>() *= 1e3;
    Eigen::Matrix<double, 6, 1> twist = Eigen::Matrix<double, 6, 1>::Zero();
    const double dt = seen.latest.capture_time_s - seen.previous.capture_time_s;
    if (seen.has_previous && dt > 0.0) {
      twist.head<3>() = (seen.latest.X_WB.translation() - seen.previous.X_WB.translation()) / dt;
      const Eigen::AngleAxisd dR(seen.latest.X_WB.linear() *
                                 seen.previous.X_WB.linear().transpose());
      twist.tail<3>() = dR.axis() * dR.angle() / dt;
    }
    out.names.push_back(name);
    out.poses_mm.push_back(T);
    out.twists.push_back(twist);
  }
  return out;
}

}  // namespace lynxstack
