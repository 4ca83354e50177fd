#pragma once

// What a policy can tell of the opponent from its observations: where the
// opponent's arm is (its links as points, in the own base frame, from its
// observed joint state and the course's base poses), where it is heading
// (its joints run on at their observed velocities for a moment), whether it
// plays at all, and how fast it takes turntable blocks.

#include <Eigen/Core>
#include <limits>
#include <vector>

#include "lynxstack/control/belief/arm_forecast.h"
#include "lynxstack/control/belief/block_memory.h"
#include "lynxstack/control/belief/table_visits.h"
#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/lynx_model.h"

namespace lynxstack::control {

struct OpponentOptions {
  double lookahead_s = 0.3;        // joints extrapolated this far at their velocities
  double active_after_rad = 0.05;  // moved this far from its start: it plays
  // Before it has taken any, a playing opponent is expected to take a
  // turntable block every this many seconds (the seed policy alone takes
  // one every 4.5 to 7 s, docs/RESULTS.md).
  double prior_take_interval_s = 5.0;
  // Whether to forecast the opponent's arm (arm_forecast.h), with the
  // blocks and the own gripper as the goals it may head for; its occupancy
  // is made anew every occupancy_interval_s (its steps are timed: a plan
  // reads the steps of its own times) and given to the planners only
  // while some capsule of it comes within occupancy_reach_m of the table's
  // centre (0.1 m up): an arm away from the table (at its start pose, 0.2
  // m off) costs them nothing.
  bool forecast = false;
  ArmForecastOptions forecast_options;
  double occupancy_reach_m = 0.15;
  double occupancy_interval_s = 0.1;
};

// The options with the forecast on (the optimal policy's).
inline OpponentOptions ForecastingOpponent() {
  OpponentOptions o;
  o.forecast = true;
  return o;
}

class OpponentView {
 public:
  OpponentView(const LynxModel& model, Team own_team, const OpponentOptions& options = {});

  void Update(const Observation& o, const BlockMemory& memory);

  // Whether it plays: it has moved (a playing opponent moves within the
  // first ticks; one that never moves takes no blocks).
  bool active() const { return active_; }
  // Points along the opponent's links (shoulder to gripper), own base frame,
  // now and extrapolated by lookahead_s.
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  // The least distance from p_B to any of those points.
  double DistanceTo(const Eigen::Vector3d& p_B) const;
  // The opponent's gripper centre now, own base frame.
  const Eigen::Vector3d& gripper_B() const { return gripper_B_; }
  // Whether the block is at its fingers (its last sample within 40 mm of
  // the gripper's centre now: the seed policy's grip holds a block 30 mm
  // from it, seen 50 ms late on camera): taken, or about to be, however low
  // it still is.
  bool Holds(const RememberedBlock& b) const;
  // When its gripper last came down to the turntable's blocks (its centre
  // lower than 12 mm above their tops, over the table): it plays for them.
  // -infinity if never.
  double last_reached_down_s() const { return last_reached_down_s_; }
  // Whether its gripper has come down to one of its own static plates (its
  // centre lower than 12 mm above a block's top there): it plays the game,
  // statics first, and comes to the table after.
  bool reached_own_statics() const { return reached_own_statics_; }
  // Turntable blocks it has taken so far (seen in its gripper or its goal).
  int dynamic_taken() const { return int(taken_.size()); }
  // Its visits to the turntable, timed (table_visits.h).
  const TableVisits& table_visits() const { return table_visits_; }
  // Its expected rate of taking turntable blocks (1/s): zero while it has
  // not moved.
  double take_rate_per_s(double t_s) const;

  // The forecast (OpponentOptions::forecast; never updated without it).
  bool forecasting() const { return options_.forecast; }
  const ArmForecast& forecast() const { return forecast_; }
  // Its occupancy from this tick, if forecasting and it reaches the table
  // (OpponentOptions::occupancy_reach_m); nullptr otherwise.
  const ocp::ArmOccupancy* occupancy() const { return has_occupancy_ ? &occupancy_ : nullptr; }

 private:
  void UpdateForecast(const Observation& o, const BlockMemory& memory);

  LynxModel model_;
  OpponentOptions options_;
  Eigen::Isometry3d X_B_opponent_base_;
  Eigen::Isometry3d X_W_own_base_;
  Team opponent_;
  bool started_ = false;
  JointVector q_start_ = JointVector::Zero();
  bool active_ = false;
  double last_reached_down_s_ = -std::numeric_limits<double>::infinity();
  bool reached_own_statics_ = false;
  std::vector<Eigen::Vector3d> points_;
  Eigen::Vector3d gripper_B_ = Eigen::Vector3d::Zero();
  std::vector<std::string> taken_;
  TableVisits table_visits_;
  ArmForecast forecast_;
  ocp::ArmOccupancy occupancy_;
  bool has_occupancy_ = false;
  bool occupancy_made_ = false;
};

}  // namespace lynxstack::control
