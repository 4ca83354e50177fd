#pragma once

// A forecast of the other arm: from its observed joint history, where its
// links will be over the next seconds, as capsules per time step whose
// radii grow with the forecast's measured error (ocp::ArmOccupancy, what
// the planners keep clear of).
//
// Five hypotheses, each a prediction of its joints q(t + tau):
//   kStill     it holds where it is;
//   kBrake     it moves on at its velocity, braking at brake_rad_per_s2
//              per joint (within its velocity limits) until it stops;
//   kPeriodic  it repeats: q(t + tau) = q(t + tau - k P), P the period
//              fitted to its history (the least normalised difference
//              between the history and itself P earlier), k the fewest
//              periods back that are in the history;
//   kGoal      it heads for a goal: of the candidates given (blocks, the
//              own gripper), the one its joint velocity points at most
//              (gripper down over it), at its present speed or more, until
//              it is there; an arm at rest heads for none;
//   kPursuit   it chases the own gripper: each pursuit_step_s its joints
//              step, at most their velocity limits, towards the gripper-down
//              pose over the own gripper (or as far towards it as one
//              reaches). It is scored in hindsight, on the own gripper's
//              recorded track (what the other arm saw); forward, the own
//              gripper is taken to hold where it is, since the forecast is
//              made before the own plan. It is usable once it has predicted
//              best of all by pursuit_min_gain_m for pursuit_min_evidence_s
//              in all while the own gripper moved, until it predicts that
//              much worse than kStill while the own gripper moves within
//              the arm's reach (it did not follow; beyond its reach a
//              chaser stops wherever its own rule says, which no model
//              knows), or the own gripper's track has a gap. While it is
//              usable, whatever its weight, the occupancy holds the arm's
//              whole gripper-down reach (a vertical capsule about its base
//              axis): a chaser comes to wherever the own gripper goes
//              within it, so no plan may go there. That also keeps the own
//              gripper from where the belief could be dropped: in a match,
//              once believed, a chaser stays believed (a false belief
//              would cost the table for the rest of the match; none was
//              seen, docs/notes/issue-36.md).
// Every prediction_interval_s each hypothesis's prediction of the link
// points (elbow, wrist centre, gripper) at the scored horizons is kept;
// when its time comes it is compared with what was observed. A
// hypothesis's error at a horizon is the mean of the largest point error
// over the predictions resolved in the last score_window_s; its weight is
// exp(-error / weight_scale_m), normalised (the mean of its 0.5 s and 1 s
// errors). Every hypothesis but kPursuit is scored on predictions made
// as it would be used (forward). The occupancy holds the links of every hypothesis weighing at
// least min_weight (the heaviest always), each capsule's radius the link's
// half-thickness plus that hypothesis's error at that horizon
// (interpolated; a prior growth before any is measured), at most
// max_spread_rate_m_per_s x tau and max_spread_m. The error is a mean
// over the score window: of an arm that rests and moves in turn (the
// seed policy's cycle) it is the moves' error at every moment, and a
// near-term margin that large blocks the table whenever that arm is
// over it. Near term the forecast is re-made every tick and a plan
// re-checked on it (InterceptSkill's forecast check), so the margin
// there is held to the rate (2 cm at 0.5 s); from 1.25 s on, where plans
// pick their grasp windows, it is the error up to the cap as before
// (measured: docs/notes/issue-36.md).
//
// The rest's timing (RestClock): an arm that rests in turns of a regular
// length is still until its present rest has lasted as long as the
// shortest of its last rests. A prediction is covered if it was made at
// rest and falls due before that expected end. Covered predictions are
// scored apart (over rest_score_window_s, all horizons pooled: at rest
// the error does not grow with the horizon) and are left out of the
// horizon errors above, which are then the errors of predictions a rest's
// end may spoil. Error(h, tau) is the covered error while tau is within
// the present rest's expected remainder (once min_covered_samples are
// measured), the horizon error beyond it. And from the rest's expected end
// (at once, for a rest that has outlasted it) an arm with a rest clock and
// no period may be anywhere its moves between rests over the table went:
// each margin is at least min(longest move, fastest move's speed x the
// time past the end) (RestClock's moves; moves with an end off the table,
// an arm's trips to its stack, are not kept). Of the hoverer, which
// rests up to 2.5 s at a spot and jumps 5 to 16 cm to the next: its links
// with their own radii early in a rest, and the reach of its jumps after;
// a plan near it must be done and away by the rest's end.

#include <Eigen/Geometry>
#include <array>
#include <deque>
#include <limits>
#include <optional>
#include <vector>

#include "lynxstack/control/belief/rest_clock.h"
#include "lynxstack/core/arm_io.h"
#include "lynxstack/core/course_world.h"
#include "lynxstack/core/lynx_model.h"
#include "lynxstack/ocp/arm_occupancy.h"

namespace lynxstack::control {

enum class ArmHypothesis { kStill, kBrake, kPeriodic, kGoal, kPursuit };
inline constexpr int kNumArmHypotheses = 5;
const char* ToString(ArmHypothesis h);

struct ArmForecastOptions {
  double horizon_s = 3.0;  // the occupancy's span
  double step_s = 0.1;     // and its time step
  double history_s = 11.0;
  double prediction_interval_s = 0.1;
  double score_window_s = 2.0;
  double weight_scale_m = 0.02;
  double min_weight = 0.1;
  // Braking: the course's arm decelerates its big joints at up to 20 rad/s^2
  // (ocp's TrajectorySettings); an opponent's controller brakes gentler.
  double brake_rad_per_s2 = 4.0;
  // The period's search range, and the window it is fitted on: a history
  // of at least P + the window is needed. A fit is kept if the normalised
  // difference (mean |q(t) - q(t - P)|^2 over twice the window's variance)
  // is below max_period_residual and the joints moved (their summed
  // standard deviation over the window) at least min_period_motion_rad.
  double min_period_s = 0.8;
  double max_period_s = 7.0;
  double period_window_s = 3.0;
  double max_period_residual = 0.05;
  double min_period_motion_rad = 0.1;
  double period_refit_interval_s = 0.5;
  // Heading for a goal at no less than this joint-space speed (rad/s),
  // once it moves at goal_min_moving_rad_per_s (at rest it heads for none).
  double goal_min_speed_rad_per_s = 0.5;
  double goal_min_moving_rad_per_s = 0.1;
  double goal_hover_m = 0.03;  // the gripper stops this far above the goal
  // The chaser: its step (the hindsight score's too), and when it is
  // believed (above).
  double pursuit_step_s = 0.1;
  double pursuit_min_gain_m = 0.02;
  double pursuit_min_evidence_s = 2.0;
  double pursuit_min_own_motion_m = 0.03;
  // Capsule radii about the segments (ocp::LinkRadii's) and the error's
  // prior growth.
  double link_radius_m = 0.02;
  double wrist_radius_m = 0.015;
  double palm_radius_m = 0.012;
  double pad_radius_m = 0.009;
  double prior_error_m_per_s = 0.05;
  double max_spread_m = 0.05;
  double max_spread_rate_m_per_s = 0.04;
  // The rest's timing (above).
  RestClockOptions rest;
  double rest_region_margin_m = 0.05;  // beyond the turntable's rim
  double rest_score_window_s = 10.0;
  int min_covered_samples = 10;

  bool IsValid(std::string* why) const;
};

class ArmForecast {
 public:
  // own: the team whose base frame the forecast is in (the planner's);
  // the forecast arm is the other team's. Throws std::invalid_argument for
  // options that are not valid (IsValid's reason).
  ArmForecast(const LynxModel& model, Team own, const ArmForecastOptions& options = {});

  // The other arm's state at t (its observed joints), the goals it may
  // head for, and the own gripper's centre (own base frame; an update
  // without it forgets what kPursuit showed). Non-finite states are
  // skipped.
  void Update(double t_s, const ArmState& other, const std::vector<Eigen::Vector3d>& goals_B,
              const std::optional<Eigen::Vector3d>& own_gripper_B = std::nullopt);

  bool has_state() const { return !history_.empty(); }
  double t_s() const { return history_.empty() ? 0.0 : history_.back().t_s; }
  // Each hypothesis's joints at t + tau (tau >= 0) from the latest state;
  // kPeriodic without a period, kGoal without a goal and kPursuit without
  // an aim (no own gripper yet, or not a fifth of the way to it
  // reachable) are kStill's.
  JointVector Predict(ArmHypothesis h, double tau_s) const;
  // Normalised weights, by ArmHypothesis.
  const std::array<double, kNumArmHypotheses>& weights() const { return weights_; }
  ArmHypothesis most_likely() const;
  // The fitted period (0 without one).
  double period_s() const { return period_s_; }
  // A hypothesis's measured mean error (m) at a horizon from the latest
  // update: the covered error within the present rest's expected
  // remainder (above; once min_covered_samples are measured), else the
  // horizon error interpolated between the
  // scored horizons (0 at tau = 0; the prior growth where nothing is
  // measured yet).
  double Error(ArmHypothesis h, double tau_s) const;
  // The present rest's expected remainder (0 when not resting, when too
  // few rests have been seen, or once the rest has outlasted its expected
  // end), and the clock.
  double rest_remaining_s() const;
  const RestClock& rest_clock() const { return rest_clock_; }
  // The forecast occupancy from the latest update over the horizon.
  ocp::ArmOccupancy Occupancy() const;
  // The other arm's links at q with its fingers g_mm open (the course's
  // command units), as capsules (own base): the upper arm, the forearm,
  // the wrist to the palm, the palm across, each finger's pad.
  static constexpr int kLinkCapsules = ocp::kLinkCapsules;
  std::array<ocp::Capsule, kLinkCapsules> Links(const JointVector& q, double g_mm = 30.0) const;
  // The points its predictions are scored on at q: elbow, wrist centre,
  // gripper centre (own base).
  std::array<Eigen::Vector3d, 3> ScoredPoints(const JointVector& q) const;
  // The soonest the other arm's gripper can be over p_B (gripper down, its
  // joints at their velocity limits from where they are): +infinity if no
  // gripper-down pose reaches it.
  double EarliestReachS(const Eigen::Vector3d& p_B) const;
  // The farthest its gripper-down pose reaches from its base axis at the
  // heights of the table's blocks and above (0.04 to 0.30 m): the radius
  // of the reach capsule, less the pad's radius.
  double reach_radius_m() const { return reach_radius_m_; }
  // Whether kPursuit is usable now (above).
  bool pursuit_usable() const { return chase_evidence_s_ >= options_.pursuit_min_evidence_s; }

  static constexpr std::array<double, 3> kScoredHorizonsS = {0.5, 1.0, 2.0};

 private:
  struct Sample {
    double t_s;
    JointVector q, qd;
    double gripper_mm;
  };
  struct Pending {
    double t_due_s;
    int hypothesis, horizon;
    bool covered;
    std::array<Eigen::Vector3d, 3> points_B;
  };
  struct Resolved {
    double t_s;
    double error_m;
  };
  JointVector History(double t_s) const;
  double HorizonError(ArmHypothesis h, double tau_s) const;
  void FitPeriod();
  void ChooseGoal(const std::vector<Eigen::Vector3d>& goals_B);
  void Score(const std::array<Eigen::Vector3d, 3>& actual);  // the points observed now
  void ScorePursuit();
  void Reweigh();
  int OwnGripperMotion() const;

  LynxModel model_;
  ArmForecastOptions options_;
  Eigen::Isometry3d X_B_other_;  // the other arm's base in the own base frame
  Eigen::Vector3d p_B_table_axis_;
  std::deque<Sample> history_;
  double period_s_ = 0.0;
  double last_period_fit_s_ = -1e9;
  bool has_goal_ = false;
  JointVector q_goal_ = JointVector::Zero();
  double last_prediction_s_ = -1e9;
  std::deque<Pending> pending_;
  std::array<std::array<std::deque<Resolved>, 3>, kNumArmHypotheses> errors_;
  std::array<std::deque<Resolved>, kNumArmHypotheses> covered_errors_;
  RestClock rest_clock_;
  std::array<double, kNumArmHypotheses> weights_ = {0.4, 0.4, 0.0, 0.2, 0.0};
  // The chaser's aim (its gripper-down pose towards the own gripper) at
  // each prediction time, and the own gripper's track.
  struct Aim {
    double t_s;
    bool ok;
    JointVector q;
  };
  std::deque<Aim> aims_;
  struct OwnSample {
    double t_s;
    Eigen::Vector3d p_B;
  };
  std::deque<OwnSample> own_track_;
  double chase_evidence_s_ = 0.0;
  double reach_radius_m_ = 0.0;
};

}  // namespace lynxstack::control
