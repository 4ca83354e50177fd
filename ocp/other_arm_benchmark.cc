#include "lynxstack/ocp/other_arm_benchmark.h"

#include <chrono>
#include <cmath>
#include <vector>

#include "lynxstack/core/course_world.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/ocp/point_to_point.h"

namespace lynxstack::ocp {
namespace {

// A gripper-down configuration of blue's arm over the table or near it
// (world: within twice its radius of its axis, tips 20 to 60 mm above the
// blocks' tops), or false.
bool NearTheTable(const LynxModel& model, RandomStream& rng, JointVector* q) {
  const double r = 2.0 * course::kTurntableRadiusM * std::sqrt(rng.Uniform01());
  const double a = rng.Uniform(-M_PI, M_PI);
  const double tips_m = rng.Uniform(0.02, 0.06);
  const Eigen::Vector3d p_W(r * std::cos(a), r * std::sin(a),
                            course::kTurntableTopZM + course::kBlockEdgeM + tips_m + 0.005);
  const Eigen::Vector3d p = X_WBase(Team::kBlue).inverse() * p_W;
  const IkResult ik = SolveIk(model, MakePose(TopGraspRotation(std::atan2(p.y(), p.x())), p));
  if (!ik.exact()) return false;
  *q = ik.solutions.front();
  return true;
}

// One planner's paired samples.
class Paired {
 public:
  template <typename Result>
  void Add(const Result& alone, double alone_ms, const Result& with, double with_ms) {
    ++s_.attempted;
    s_.solved_alone += alone.ok();
    s_.solved_with += with.ok();
    s_.blocked += with.status == PlanStatus::kBlockedByOtherArm;
    if (!alone.ok() || !with.ok()) return;
    alone_.push_back(alone_ms);
    with_.push_back(with_ms);
    ratio_.push_back(with_ms / alone_ms);
    alone_iterations_.push_back(alone.iterations);
    with_iterations_.push_back(with.iterations);
  }
  OtherArmSolverStats Stats() const {
    OtherArmSolverStats s = s_;
    s.alone_ms = QuantilesOf(alone_);
    s.with_ms = QuantilesOf(with_);
    s.ratio = QuantilesOf(ratio_);
    s.alone_iterations = QuantilesOf(alone_iterations_);
    s.with_iterations = QuantilesOf(with_iterations_);
    return s;
  }

 private:
  OtherArmSolverStats s_;
  std::vector<double> alone_, with_, ratio_, alone_iterations_, with_iterations_;
};

// Times f() (steady clock, ms) into *ms and returns its result.
template <typename F>
auto Timed(F&& f, double* ms) {
  const auto t0 = std::chrono::steady_clock::now();
  auto result = f();
  *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace

ArmOccupancy BenchmarkOtherArm(const LynxModel& model, double t0_s, RandomStream& rng) {
  JointVector q_from, q_to;
  for (int attempt = 0; attempt < 20; ++attempt) {
    if (!NearTheTable(model, rng, &q_from) || !NearTheTable(model, rng, &q_to)) continue;
    const Eigen::Isometry3d X_B_blue = X_WBase(Team::kRed).inverse() * X_WBase(Team::kBlue);
    const double dt = 0.1, speed_rad_per_s = 1.0;
    const JointVector d = q_to - q_from;
    std::vector<std::vector<Capsule>> steps;
    for (int k = 0; k <= 30; ++k) {
      const double tau = k * dt;
      const double spread = std::min(0.05, 0.05 * tau);
      const double s = d.norm() > 1e-9 ? std::min(1.0, speed_rad_per_s * tau / d.norm()) : 1.0;
      std::vector<Capsule> step;
      for (const JointVector& q : {q_from, JointVector(q_from + s * d)}) {
        for (Capsule c : LynxLinkCapsules(model, X_B_blue, q)) {
          c.radius_m += spread;
          step.push_back(c);
        }
      }
      steps.push_back(std::move(step));
    }
    return ArmOccupancy(t0_s, dt, std::move(steps));
  }
  return {};
}

OtherArmBenchmarkResult RunOtherArmBenchmark(int problems, std::uint64_t seed,
                                             const InterceptionOptions& interception,
                                             const TrajectorySettings& point_to_point) {
  const LynxModel model = LynxModel::Al5d();
  InterceptionPlanner intercept_planner(model, interception);
  PointToPointOptions p2p_options;
  p2p_options.trajectory = point_to_point;
  PointToPointPlanner p2p_planner(model, p2p_options);
  RandomStream rng(seed);
  OtherArmBenchmarkResult out;
  Paired intercepts, moves;
  for (int k = 0; k < problems; ++k) {
    ++out.problems;
    const ArmOccupancy other = BenchmarkOtherArm(model, 0.0, rng);
    if (other.empty()) {
      ++out.no_other_arm;
    } else {
      out.capsules_per_step = other.capsule_count();
      out.steps = other.step_count();
    }
    // Interception from a start a match leaves red's arm in.
    const TurntableBlockMotion block(BenchmarkBlockMotion(rng));
    const JointVector q0 = BenchmarkStartConfiguration(model, rng);
    InterceptionResult alone, with;
    double alone_ms = 0.0, with_ms = 0.0;
    for (int pass = 0; pass < 2; ++pass) {
      const bool with_now = (pass == 0) == (k % 2 == 0);
      intercept_planner.Reset();
      (with_now ? with : alone) = Timed(
          [&] {
            return intercept_planner.Plan(q0, JointVector::Zero(), 0.0, block, {}, kAllFaces,
                                          with_now ? &other : nullptr);
          },
          with_now ? &with_ms : &alone_ms);
    }
    if (alone.status != PlanStatus::kNoStart) intercepts.Add(alone, alone_ms, with, with_ms);
    // A move between two of red's places.
    const int from = int(rng.UniformIndex(4));
    const int to = (from + 1 + int(rng.UniformIndex(3))) % 4;
    Eigen::Isometry3d X_from, X_to;
    if (!BenchmarkPlace(model, from, rng, &X_from) || !BenchmarkPlace(model, to, rng, &X_to))
      continue;
    const JointVector q_from = SolveIk(model, X_from).solutions.front();
    PointToPointResult move_alone, move_with;
    for (int pass = 0; pass < 2; ++pass) {
      const bool with_now = (pass == 0) == (k % 2 == 0);
      (with_now ? move_with : move_alone) = Timed(
          [&] {
            return p2p_planner.Plan(q_from, JointVector::Zero(), 0.0, X_to,
                                    with_now ? &other : nullptr);
          },
          with_now ? &with_ms : &alone_ms);
    }
    if (move_alone.status != PlanStatus::kNoStart)
      moves.Add(move_alone, alone_ms, move_with, with_ms);
  }
  out.interception = intercepts.Stats();
  out.point_to_point = moves.Stats();
  return out;
}

}  // namespace lynxstack::ocp
