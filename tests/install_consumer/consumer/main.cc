// Uses the installed lynxstack: forward kinematics at q = 0, the referee, a
// tenth of a second of the simulated world, the estimator and the planner.
#include <lynxstack/core/forward_kinematics.h>
#include <lynxstack/core/referee.h>
#include <lynxstack/estimators/turntable_fit.h>
#include <lynxstack/ocp/interception.h>
#include <lynxstack/sim/course_sim.h>

#include <cstdio>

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
  // The estimators and the planner link and answer.
  const auto fit = lynxstack::estimators::FitTurntable({});
  lynxstack::ocp::InterceptionPlanner planner(model);
  lynxstack::TurntableMotion out_of_reach;
  out_of_reach.center_m = {1.0, 1.0};
  out_of_reach.omega_rad_per_s = 0.5;
  out_of_reach.radius_m = 0.06;
  out_of_reach.height_m = 0.06;
  const lynxstack::ocp::TurntableBlockMotion far(out_of_reach);
  const auto plan =
      planner.Plan(lynxstack::JointVector::Zero(), lynxstack::JointVector::Zero(), 0.0, far);
  std::printf("x_mm=%.3f blocks=%zu winner=%s fit=%s plan=%s\n", p.x() * 1e3,
              sim.TrueBlockStates().size(), lynxstack::ToString(score.winner),
              lynxstack::estimators::ToString(fit.status), lynxstack::ocp::ToString(plan.status));
  return 0;
}
