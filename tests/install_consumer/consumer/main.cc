// Uses the installed lynxstack: forward kinematics at q = 0, the referee, and
// a tenth of a second of the simulated world.
#include <cstdio>

#include <lynxstack/core/forward_kinematics.h>
#include <lynxstack/core/referee.h>
#include <lynxstack/sim/course_sim.h>

int main() {
  const lynxstack::LynxModel model = lynxstack::LynxModel::Al5d();
  const Eigen::Vector3d p =
      lynxstack::EndEffectorPose(model, lynxstack::JointVector::Zero()).translation();
  lynxstack::sim::SimConfig config;
  config.settle_time_s = 0.1;
  config.match_duration_s = 0.1;
  lynxstack::sim::CourseSim sim(config);
  while (!sim.match_over()) sim.Step();
  const lynxstack::MatchScore score = sim.Score();
  std::printf("x_mm=%.3f blocks=%zu winner=%s\n", p.x() * 1e3, sim.TrueBlockStates().size(),
              lynxstack::ToString(score.winner));
  return 0;
}
