// Kinematics per call: lynxstack's closed forms against Orocos KDL built from
// the same DH table, on the same seeded poses, in the same run.
//
//   build/bin/bench_kinematics --benchmark_repetitions=5
//     --benchmark_report_aggregates_only=true
//
// Poses: FK of 1000 seeded configurations uniform within the joint limits, so
// every pose is reachable. Each IK benchmark reports, as counters, the share
// of poses it solved (FK of its answer within 1e-6 m and 1e-6 rad of the
// target) and, for lynxstack, how many poses KDL solved that it did not.

#include <benchmark/benchmark.h>

#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_nr_jl.hpp>
#include <kdl/chainiksolvervel_pinv.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <vector>

#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/inverse_kinematics.h"
#include "lynxstack/core/random_stream.h"

namespace lynxstack {
namespace {

constexpr int kNumPoses = 1000;
constexpr double kSolvedTolerance = 1e-6;

KDL::Chain ChainFromDh(const LynxModel& model) {
  KDL::Chain chain;
  for (const DhRow& row : model.dh) {
    // KDL's segment pose is joint(q) * f_tip = Rz(q) * Rz(offset) Tz(d) Tx(a) Rx(alpha).
    chain.addSegment(
        KDL::Segment(KDL::Joint(KDL::Joint::RotZ),
                     KDL::Frame::DH(row.a_m, row.alpha_rad, row.d_m, row.theta_offset_rad)));
  }
  return chain;
}

KDL::JntArray ToKdl(const JointVector& q) {
  KDL::JntArray out(kNumArmJoints);
  for (int i = 0; i < kNumArmJoints; ++i) out(i) = q[i];
  return out;
}

JointVector FromKdl(const KDL::JntArray& q) {
  JointVector out;
  for (int i = 0; i < kNumArmJoints; ++i) out[i] = q(i);
  return out;
}

KDL::Frame ToKdl(const Eigen::Isometry3d& X) {
  const Eigen::Matrix3d& R = X.linear();
  return KDL::Frame(KDL::Rotation(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0),
                                  R(2, 1), R(2, 2)),
                    KDL::Vector(X.translation().x(), X.translation().y(), X.translation().z()));
}

bool Reaches(const LynxModel& model, const JointVector& q, const Eigen::Isometry3d& X) {
  if (!q.allFinite() || !model.WithinLimits(q, 1e-9)) return false;
  const Eigen::Isometry3d Y = EndEffectorPose(model, q);
  return (Y.translation() - X.translation()).norm() <= kSolvedTolerance &&
         RotationAngleBetween(Y.linear(), X.linear()) <= kSolvedTolerance;
}

struct Fixture {
  LynxModel model = LynxModel::Al5d();
  KDL::Chain chain = ChainFromDh(model);
  std::vector<JointVector> q_true;
  std::vector<JointVector> q_nearby;  // q_true + N(0, 0.1 rad), clamped: a warm seed
  std::vector<Eigen::Isometry3d> targets;

  Fixture() {
    RandomStream rng(2020);
    for (int i = 0; i < kNumPoses; ++i) {
      JointVector q;
      for (int j = 0; j < kNumArmJoints; ++j) {
        q[j] = rng.Uniform(model.limits[j].lower_rad, model.limits[j].upper_rad);
      }
      JointVector seed = q;
      for (int j = 0; j < kNumArmJoints; ++j) seed[j] += 0.1 * rng.Gaussian();
      q_true.push_back(q);
      q_nearby.push_back(seed.cwiseMax(model.lower_limits()).cwiseMin(model.upper_limits()));
      targets.push_back(EndEffectorPose(model, q));
    }
  }
};

const Fixture& F() {
  static const Fixture fixture;
  return fixture;
}

void BM_Fk_Lynxstack(benchmark::State& state) {
  const Fixture& f = F();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(EndEffectorPose(f.model, f.q_true[i]));
    i = (i + 1) % kNumPoses;
  }
}
BENCHMARK(BM_Fk_Lynxstack);

void BM_Fk_Kdl(benchmark::State& state) {
  const Fixture& f = F();
  KDL::ChainFkSolverPos_recursive fk(f.chain);
  std::vector<KDL::JntArray> q;
  for (const JointVector& v : f.q_true) q.push_back(ToKdl(v));
  KDL::Frame out;
  std::size_t i = 0;
  for (auto _ : state) {
    fk.JntToCart(q[i], out);
    benchmark::DoNotOptimize(out);
    i = (i + 1) % kNumPoses;
  }
}
BENCHMARK(BM_Fk_Kdl);

void BM_Jacobian_Lynxstack(benchmark::State& state) {
  const Fixture& f = F();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(GeometricJacobian(f.model, f.q_true[i]));
    i = (i + 1) % kNumPoses;
  }
}
BENCHMARK(BM_Jacobian_Lynxstack);

void BM_Jacobian_Kdl(benchmark::State& state) {
  const Fixture& f = F();
  KDL::ChainJntToJacSolver solver(f.chain);
  std::vector<KDL::JntArray> q;
  for (const JointVector& v : f.q_true) q.push_back(ToKdl(v));
  KDL::Jacobian J(kNumArmJoints);
  std::size_t i = 0;
  for (auto _ : state) {
    solver.JntToJac(q[i], J);
    benchmark::DoNotOptimize(J.data);
    i = (i + 1) % kNumPoses;
  }
}
BENCHMARK(BM_Jacobian_Kdl);

// Which poses KDL's NR_JL solves from the given seeds (computed once per seed
// set, outside the timed loops).
std::vector<bool> KdlSolved(const std::vector<JointVector>& seeds) {
  const Fixture& f = F();
  KDL::ChainFkSolverPos_recursive fk(f.chain);
  KDL::ChainIkSolverVel_pinv ikv(f.chain);
  KDL::ChainIkSolverPos_NR_JL ik(f.chain, ToKdl(f.model.lower_limits()),
                                 ToKdl(f.model.upper_limits()), fk, ikv, 100, 1e-6);
  std::vector<bool> solved;
  KDL::JntArray out(kNumArmJoints);
  for (int i = 0; i < kNumPoses; ++i) {
    const int rc = ik.CartToJnt(ToKdl(seeds[i]), ToKdl(f.targets[i]), out);
    solved.push_back(rc >= 0 && Reaches(f.model, FromKdl(out), f.targets[i]));
  }
  return solved;
}

void BM_Ik_LynxstackAnalytic(benchmark::State& state) {
  const Fixture& f = F();
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(SolveIk(f.model, f.targets[i]));
    i = (i + 1) % kNumPoses;
  }
  int solved = 0, kdl_only = 0;
  const std::vector<bool> kdl_cold =
      KdlSolved(std::vector<JointVector>(kNumPoses, JointVector::Zero()));
  const std::vector<bool> kdl_warm = KdlSolved(f.q_nearby);
  for (int k = 0; k < kNumPoses; ++k) {
    const IkResult ik = SolveIk(f.model, f.targets[k]);
    bool ok = ik.exact();
    for (const JointVector& q : ik.solutions) ok = ok && Reaches(f.model, q, f.targets[k]);
    ok = ok && !ik.solutions.empty();
    solved += ok ? 1 : 0;
    kdl_only += (!ok && (kdl_cold[k] || kdl_warm[k])) ? 1 : 0;
  }
  state.counters["solved_share"] = double(solved) / kNumPoses;
  state.counters["kdl_solved_we_did_not"] = kdl_only;
}
BENCHMARK(BM_Ik_LynxstackAnalytic);

void KdlIk(benchmark::State& state, const std::vector<JointVector>& seeds) {
  const Fixture& f = F();
  KDL::ChainFkSolverPos_recursive fk(f.chain);
  KDL::ChainIkSolverVel_pinv ikv(f.chain);
  KDL::ChainIkSolverPos_NR_JL ik(f.chain, ToKdl(f.model.lower_limits()),
                                 ToKdl(f.model.upper_limits()), fk, ikv, 100, 1e-6);
  std::vector<KDL::JntArray> seed;
  std::vector<KDL::Frame> target;
  for (int k = 0; k < kNumPoses; ++k) {
    seed.push_back(ToKdl(seeds[k]));
    target.push_back(ToKdl(f.targets[k]));
  }
  KDL::JntArray out(kNumArmJoints);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ik.CartToJnt(seed[i], target[i], out));
    i = (i + 1) % kNumPoses;
  }
  const std::vector<bool> solved = KdlSolved(seeds);
  int n = 0;
  for (const bool s : solved) n += s ? 1 : 0;
  state.counters["solved_share"] = double(n) / kNumPoses;
}

// Seeded from the start configuration q = 0, as a cold solve.
void BM_Ik_KdlNrJl_FromZero(benchmark::State& state) {
  KdlIk(state, std::vector<JointVector>(kNumPoses, JointVector::Zero()));
}
BENCHMARK(BM_Ik_KdlNrJl_FromZero);

// Seeded 0.1 rad (per joint, Gaussian) from the answer, as in a control loop.
void BM_Ik_KdlNrJl_FromNearby(benchmark::State& state) { KdlIk(state, F().q_nearby); }
BENCHMARK(BM_Ik_KdlNrJl_FromNearby);

}  // namespace
}  // namespace lynxstack

BENCHMARK_MAIN();
