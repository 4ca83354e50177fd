#include "lynxstack/control/belief/table_visits.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "lynxstack/core/course_world.h"

namespace lynxstack::control {

namespace {

double Median(const std::deque<double>& lengths) {
  std::vector<double> v(lengths.begin(), lengths.end());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

}  // namespace

void TableVisits::Keep(std::deque<double>* lengths, double length_s) const {
  lengths->push_back(length_s);
  while (int(lengths->size()) > options_.kept) lengths->pop_front();
}

void TableVisits::Update(double t_s, const Eigen::Vector3d& gripper_W) {
  if (!gripper_W.allFinite()) return;
  const bool over = gripper_W.head<2>().norm() < course::kTurntableRadiusM + options_.over_margin_m;
  if (over && (!seen_ || !over_)) {
    // Over it: a visit begins, unless it swung past the rim and back in
    // less than min_away_s (the visit goes on); a time away ends (timed if
    // it has been over the table before).
    const double away_s = t_s - left_s_;
    if (!std::isfinite(came_s_) && (!std::isfinite(away_s) || away_s >= options_.min_away_s)) {
      if (std::isfinite(away_s)) Keep(&gaps_s_, away_s);
      came_s_ = t_s;
    }
  }
  if (seen_ && !over && over_) left_s_ = t_s;
  // A visit ends once it has been away min_away_s.
  if (!over && std::isfinite(came_s_) && t_s - left_s_ >= options_.min_away_s &&
      left_s_ > came_s_) {
    Keep(&visits_s_, left_s_ - came_s_);
    came_s_ = -std::numeric_limits<double>::infinity();
  }
  over_ = over;
  seen_ = true;
}

bool TableVisits::over_table(double t_s) const {
  return seen_ && (over_ || t_s - left_s_ < options_.min_away_s);
}

double TableVisits::time_to_return_s(double t_s) const {
  if (over_table(t_s)) return 0.0;
  if (gaps_s_.empty()) return std::numeric_limits<double>::infinity();
  return std::max(0.0, Median(gaps_s_) - (t_s - left_s_));
}

double TableVisits::time_to_leave_s(double t_s) const {
  if (!over_table(t_s) || !std::isfinite(came_s_)) return -std::numeric_limits<double>::infinity();
  const double visit_s = visits_s_.empty() ? options_.prior_visit_s : Median(visits_s_);
  return visit_s - (t_s - came_s_);
}

}  // namespace lynxstack::control
