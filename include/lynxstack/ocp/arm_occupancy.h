#pragma once

// What another arm is forecast to occupy while a plan runs: a set of
// capsules (a segment and a radius, in the planning arm's base frame) at
// times t_k = t0 + k dt, k = 0 .. N - 1, linear in time between them, the
// first before t0 and the last after t_{N-1}. Each capsule j is the same
// link of the same hypothesis at every time, so it moves continuously; its
// radius is the link's half-thickness plus the forecast's uncertainty then.
//
// The planners keep every sampled point of their own arm (occupancy_rows.h)
// a clearance away from the capsules' surfaces at the sample's time: the
// soft minimum below, whose derivatives with respect to the point and to
// time are exact.

#include <Eigen/Geometry>
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "lynxstack/core/lynx_model.h"

namespace lynxstack::ocp {

struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius_m = 0.0;
};

class ArmOccupancy {
 public:
  ArmOccupancy() = default;
  // steps[k][j]: capsule j at t0 + k dt; every step holds the same number of
  // capsules. An empty occupancy (no steps) constrains nothing.
  ArmOccupancy(double t0_s, double dt_s, std::vector<std::vector<Capsule>> steps);

  bool empty() const { return steps_.empty() || steps_.front().empty(); }
  int capsule_count() const { return empty() ? 0 : int(steps_.front().size()); }
  int step_count() const { return int(steps_.size()); }
  double t0_s() const { return t0_s_; }
  double dt_s() const { return dt_s_; }
  double t_end_s() const { return t0_s_ + dt_s_ * (step_count() - 1); }
  const std::vector<Capsule>& step(int k) const { return steps_[std::size_t(k)]; }
  // Whether the times, radii and end points are finite and dt > 0, every
  // step the same size (why says what is not).
  bool IsValid(std::string* why) const;

  // Capsule j at time t and, if rate is not null, the rates of its end
  // points and radius (per second; zero outside [t0, t_end]).
  Capsule At(int j, double t_s, Capsule* rate = nullptr) const;
  // Every capsule at t, and their rates.
  void AllAt(double t_s, std::vector<Capsule>* capsules, std::vector<Capsule>* rates) const;

 private:
  double t0_s_ = 0.0;
  double dt_s_ = 0.1;
  std::vector<std::vector<Capsule>> steps_;
};

// The distance from p to the capsule's surface (negative inside), and its
// derivatives with respect to p and, from the capsule's rates, to time.
double CapsuleDistance(const Capsule& c, const Capsule& rate, const Eigen::Vector3d& p,
                       Eigen::Vector3d* d_dp = nullptr, double* d_dt = nullptr);

// A smooth lower bound of the least CapsuleDistance over the occupancy's
// capsules at t: -log(sum_j exp(-beta d_j)) / beta, within log(n) / beta
// below the least (n capsules) and equal to it when one is much nearer than
// the others; with its exact derivatives with respect to p and t.
// +infinity with zero derivatives for an empty occupancy.
inline constexpr double kSoftMinSharpnessPerM = 1000.0;
double SoftClearance(const ArmOccupancy& occupancy, const Eigen::Vector3d& p, double t_s,
                     Eigen::Vector3d* d_dp = nullptr, double* d_dt = nullptr,
                     double beta_per_m = kSoftMinSharpnessPerM);
// The same over capsules already taken at t (ArmOccupancy::AllAt), for
// many points at one time.
double SoftClearance(const std::vector<Capsule>& capsules, const std::vector<Capsule>& rates,
                     const Eigen::Vector3d& p, Eigen::Vector3d* d_dp = nullptr,
                     double* d_dt = nullptr, double beta_per_m = kSoftMinSharpnessPerM);

// The first time in [t_begin, t_end], every 5 ms, at which the own arm's
// trajectory (q_at(t)) brings one of the points the planners keep clear
// (the gripper centre, the hand's middle, the wrist centre, the forearm's
// middle, the elbow; the pads as the fingers open gripper_mm, the
// course's command units) within its radius plus margin_m of the
// occupancy's capsules; +infinity if none does (or the occupancy is empty).
// A trajectory that starts nearer than that is held to 2 mm nearer than
// its start instead (it cannot begin farther away than it is).
double FirstArmContactS(const LynxModel& model, const ArmOccupancy& occupancy, double t_begin_s,
                        double t_end_s, const std::function<JointVector(double)>& q_at,
                        double margin_m = 0.0, double gripper_mm = 30.0);

// A Lynx arm's links at q as capsules, in the frame its base is at
// X_B_arm in: the upper arm, the forearm, the wrist to the palm, the palm
// across, each finger's pad, the fingers g_mm open (the course's command
// units). Their radii about the segments: the simulator's boxes
// (sim/lynx_multibody.cc), each box's half thickness rounded up, a pad's
// its half diagonal. What a forecast's occupancy is made of.
struct LinkRadii {
  double link_m = 0.02;
  double wrist_m = 0.015;
  double palm_m = 0.012;
  double pad_m = 0.009;
};
inline constexpr int kLinkCapsules = 6;
std::array<Capsule, kLinkCapsules> LynxLinkCapsules(const LynxModel& model,
                                                    const Eigen::Isometry3d& X_B_arm,
                                                    const JointVector& q, double g_mm = 30.0,
                                                    const LinkRadii& radii = {});

// The least distance (less the points' radii) between the own arm at q and
// the occupancy's capsules at t: negative when they overlap.
double ArmClearanceM(const LynxModel& model, const ArmOccupancy& occupancy, const JointVector& q,
                     double t_s, double gripper_mm = 30.0);

}  // namespace lynxstack::ocp
