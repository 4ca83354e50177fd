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
    if (still) {
      resting_ = true;
      rest_start_s_ = recent_.front().t_s;
      if (has_anchor_ && anchor_in_region_ && in_region) {
        const double length_m = Largest(points, anchor_);
        const double took_s = std::max(rest_start_s_ - last_rest_end_s_, 1e-3);
        moves_.push_back({length_m, length_m / took_s});
        while (int(moves_.size()) > options_.rests_kept) moves_.pop_front();
      }
      anchor_ = points;
      anchor_in_region_ = in_region;
      has_anchor_ = true;
    }
  } else if (Largest(points, anchor_) >= options_.leave_m) {
    resting_ = false;
    last_rest_end_s_ = t_s;
    const double length_s = t_s - rest_start_s_;
    if (length_s >= options_.min_rest_s) {
      lengths_s_.push_back(length_s);
      while (int(lengths_s_.size()) > options_.rests_kept) lengths_s_.pop_front();
    }
  }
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
