#pragma once

// When an arm that rests and moves in turn will move next. A rest starts
// once its scored points (elbow, wrist, gripper) have stayed within
// motion_m of where they are for probe_s (it started probe_s ago), and
// ends at the first tick a point is leave_m or more from where it was
// then: the hysteresis keeps a creep of a few millimetres (a controller
// settling) from ending it. A rest whose probe looks back into the last
// one (the arm was never seen moving for a whole probe in between: a
// slow creep past leave_m) is the last one going on, anchored afresh
// (and the next move starts from that anchor).
// Rests shorter than min_rest_s (a pause as a swing turns) are not
// counted: neither as rests nor as the ends of a move. (While one lasts
// the clock is resting, and expects it to last as a counted rest.)
// Once min_rests rests have been seen, the present rest is expected to
// last at least as long as the shortest of the last rests_kept: an arm
// that rests in turns of a regular length (the hoverer's dwell, a
// policy's wait at its stack) is still until then. Nothing is claimed of
// an arm whose rests do not repeat: the shortest of them bounds the claim,
// and the forecast scores it (ArmForecast's covered predictions). Between
// rests it moves: each move's length (the largest displacement of a
// scored point, from one counted rest's start to the next's) and speed
// (that length over the time between the rests, at least probe_s) are
// kept with the rests, of the moves between two rests in the region (the
// caller's: ArmForecast's is over the turntable), and after a rest's
// expected end the arm may be anywhere those moves went. An arm that
// plays moves out of the region (to its stack) and back: such moves say
// nothing of where it goes next over the table, and are not kept.

#include <Eigen/Core>
#include <array>
#include <deque>
#include <limits>
#include <string>

namespace lynxstack::control {

struct RestClockOptions {
  double probe_s = 0.2;
  double motion_m = 0.005;
  double leave_m = 0.01;
  double min_rest_s = 0.3;
  int rests_kept = 6;
  int min_rests = 3;

  bool IsValid(std::string* why) const;
};

class RestClock {
 public:
  explicit RestClock(const RestClockOptions& options = {}) : options_(options) {}

  // The arm's scored points at t (increasing), and whether it is in the
  // region.
  using Points = std::array<Eigen::Vector3d, 3>;
  void Update(double t_s, const Points& points, bool in_region = true);

  bool resting() const { return resting_; }
  double rest_start_s() const { return rest_start_s_; }
  // The present rest's expected end: its start plus the shortest rest of
  // the last rests_kept; -infinity when not resting or fewer than
  // min_rests rests have been seen.
  double expected_end_s() const;
  // The counted rests seen, oldest first (s): the last rests_kept, and
  // between rests the one just ended too.
  const std::deque<double>& rest_lengths_s() const { return lengths_s_; }
  // The longest and the fastest of the moves between the last rests (0
  // before any).
  double longest_move_m() const;
  double fastest_move_m_per_s() const;

 private:
  struct Sample {
    double t_s;
    Points points;
  };
  static double Largest(const Points& a, const Points& b);

  RestClockOptions options_;
  std::deque<Sample> recent_;  // over the last probe_s
  bool resting_ = false;
  double rest_start_s_ = 0.0;
  Points rest_anchor_;  // where the present rest was last anchored
  bool rest_in_region_ = false;
  bool counted_ = false;  // the present (or last) rest has lasted min_rest_s
  // The last rest's start and end, counted or not (-infinity before any
  // has ended).
  double last_start_s_ = 0.0, last_end_s_ = -std::numeric_limits<double>::infinity();
  // Where the last counted rest started, and when it ended: a move runs
  // from there to the next counted rest.
  Points move_from_;
  bool has_move_from_ = false;
  bool move_from_in_region_ = false;
  double move_end_s_ = 0.0;
  std::deque<double> lengths_s_;
  struct Move {
    double length_m, speed_m_per_s;
  };
  std::deque<Move> moves_;
};

}  // namespace lynxstack::control
