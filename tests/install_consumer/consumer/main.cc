// Uses the installed lynxstack: forward kinematics at q = 0 and the referee.
#include <cstdio>

#include <lynxstack/core/forward_kinematics.h>
#include <lynxstack/core/referee.h>

int main() {
  const lynxstack::LynxModel model = lynxstack::LynxModel::Al5d();
  const Eigen::Vector3d p =
      lynxstack::EndEffectorPose(model, lynxstack::JointVector::Zero()).translation();
  const lynxstack::MatchScore score = lynxstack::ScoreMatch({});
  std::printf("x_mm=%.3f winner=%s\n", p.x() * 1e3, lynxstack::ToString(score.winner));
  return 0;
}
