#include "lynxstack/control/belief/rest_clock.h"

#include <algorithm>
#include <limits>

#include "lynxstack/core/field_check.h"

namespace lynxstack::control {

bool RestClockOptions::IsValid(std::string* why) const {
  FieldCheck check(why);
  check.Greater("probe_s", probe_s, 0.0)
      .Greater("motion_m", motion_m, 0.0)
      .AtLeast("leave_m", leave_m, motion_m)
      .AtLeast("min_rest_s", min_rest_s, 0.0)
      .AtLeast("rests_kept", double(rests_kept), 1.0)
      .AtLeast("min_rests", double(min_rests), 1.0)
      .AtMost("min_rests", double(min_rests), double(rests_kept));
  return check.ok();
}

double RestClock::Largest(const Points& a, const Points& b) {
  double d = 0.0;
  for (std::size_t j = 0; j < a.size(); ++j) d = std::max(d, (a[j] - b[j]).norm());
  return d;
}

void RestClock::Update(double t_s, const Points& points, bool in_region) {
  recent_.push_back({t_s, points});
  while (recent_.size() > 1 && recent_[1].t_s <= t_s - options_.probe_s + 1e-9) recent_.pop_front();
  if (!resting_) {
    // Within motion_m of here over the whole probe.
    bool still = recent_.front().t_s <= t_s - options_.probe_s + 1e-9;
    for (const Sample& s : recent_) still = still && Largest(s.points, points) < options_.motion_m;
    if (!still) return;
    resting_ = true;
    rest_anchor_ = points;
    rest_in_region_ = in_region;
    if (recent_.front().t_s < last_end_s_) {
      // The probe looks back into the last rest: the arm never moved for
      // a whole probe in between (a creep of more than leave_m), so this
      // is the last rest going on, anchored afresh; if it was counted, the
      // next move starts from here.
      rest_start_s_ = last_start_s_;
      if (counted_) {
        if (!lengths_s_.empty()) lengths_s_.pop_back();
        move_from_ = rest_anchor_;
        move_from_in_region_ = rest_in_region_;
      }
    } else {
      // A new rest: the last rests_kept are kept (trimmed only now, so
      // that a rest going on can take its length back).
      while (int(lengths_s_.size()) > options_.rests_kept) lengths_s_.pop_front();
      rest_start_s_ = recent_.front().t_s;
      counted_ = false;
    }
  } else if (Largest(points, rest_anchor_) >= options_.leave_m) {
    resting_ = false;
    last_start_s_ = rest_start_s_;
    last_end_s_ = t_s;
    if (counted_) {
      lengths_s_.push_back(t_s - rest_start_s_);
      move_end_s_ = t_s;
    }
    return;
  }
  if (counted_ || t_s - rest_start_s_ < options_.min_rest_s) return;
  // The rest has lasted min_rest_s: it counts, and the move to it from
  // the last counted rest is kept (a pause in between is part of the
  // move). A move's time is at least the probe's: the rest's start is
  // known to that.
  counted_ = true;
  if (has_move_from_ && move_from_in_region_ && rest_in_region_) {
    const double length_m = Largest(rest_anchor_, move_from_);
    const double took_s = std::max(rest_start_s_ - move_end_s_, options_.probe_s);
    moves_.push_back({length_m, length_m / took_s});
    while (int(moves_.size()) > options_.rests_kept) moves_.pop_front();
  }
  move_from_ = rest_anchor_;
  move_from_in_region_ = rest_in_region_;
  has_move_from_ = true;
}

double RestClock::longest_move_m() const {
  double m = 0.0;
  for (const Move& v : moves_) m = std::max(m, v.length_m);
  return m;
}

double RestClock::fastest_move_m_per_s() const {
  double m = 0.0;
  for (const Move& v : moves_) m = std::max(m, v.speed_m_per_s);
  return m;
}

double RestClock::expected_end_s() const {
  if (!resting_ || int(lengths_s_.size()) < options_.min_rests)
    return -std::numeric_limits<double>::infinity();
  return rest_start_s_ + *std::min_element(lengths_s_.begin(), lengths_s_.end());
}

}  // namespace lynxstack::control
