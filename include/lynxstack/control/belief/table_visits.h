#pragma once

// The other arm's visits to the turntable, timed: when its gripper is over
// the table and when it is away (a racer carrying a block to its tower and
// coming back for the next). Its last visits and times away predict when
// it leaves and when it comes back, so a window it leaves can be told
// from one about to close: the seed policy, for one, is over the table
// about 1.5 to 2 s of every 5 and away the rest, carrying and stacking.
//
// Over the table: its gripper's centre within over_margin_m beyond the
// rim (world frame, horizontally), at any height (an arm coming in high
// is coming). A time away shorter than min_away_s (a lift that swings
// past the rim and back) is part of the visit. A visit or a time away is
// timed once it has ended, and the last `kept` of each are kept (their
// median: of two, the longer); before any visit has been timed, one is
// expected to last prior_visit_s.

#include <Eigen/Core>
#include <deque>
#include <limits>

namespace lynxstack::control {

struct TableVisitOptions {
  double over_margin_m = 0.05;
  double min_away_s = 0.3;
  int kept = 3;
  double prior_visit_s = 2.0;
};

class TableVisits {
 public:
  explicit TableVisits(const TableVisitOptions& options = {}) : options_(options) {}

  // The gripper's centre (world frame) at t_s. A position or time not
  // finite, or a time not after the last, is skipped.
  void Update(double t_s, const Eigen::Vector3d& gripper_W);

  // Whether it is over the table now (or has been away less than
  // min_away_s).
  bool over_table(double t_s) const;
  // The time until it is expected back over the table: the median of its
  // last times away less the time it has been away; 0 while it is over the
  // table, +infinity while none has been timed (it is away for the first
  // time, or has not yet been over the table), never negative (it is
  // late: it may come at any moment).
  double time_to_return_s(double t_s) const;
  // The time until it is expected to leave the table: the median of its
  // last visits (prior_visit_s before the first has ended) less the time
  // it has been over it (from the visit's start: a swing past the rim
  // does not restart it), negative when it stays longer; -infinity once it
  // has been away min_away_s.
  double time_to_leave_s(double t_s) const;
  // Its last times away and visits, oldest first.
  const std::deque<double>& gaps_s() const { return gaps_s_; }
  const std::deque<double>& visits_s() const { return visits_s_; }

 private:
  void Keep(std::deque<double>* lengths, double length_s) const;
  void CloseVisit();                     // the visit (if one is open) ended when it last left
  bool LongEnough(double away_s) const;  // away min_away_s or more

  TableVisitOptions options_;
  bool seen_ = false;
  double last_t_s_ = 0.0;
  bool over_ = false;
  double left_s_ = -std::numeric_limits<double>::infinity();  // it last left the table
  double came_s_ = -std::numeric_limits<double>::infinity();  // this visit began
  std::deque<double> gaps_s_;
  std::deque<double> visits_s_;
};

}  // namespace lynxstack::control
