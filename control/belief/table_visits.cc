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

bool TableVisits::LongEnough(double away_s) const {
  // (Times on the control period's grid: 15 ticks are min_away_s, to
  // within rounding.)
  return away_s >= options_.min_away_s - 1e-9;
}

void TableVisits::CloseVisit() {
  if (std::isfinite(came_s_) && left_s_ > came_s_) Keep(&visits_s_, left_s_ - came_s_);
  came_s_ = -std::numeric_limits<double>::infinity();
}

void TableVisits::Update(double t_s, const Eigen::Vector3d& gripper_W) {
  if (!gripper_W.allFinite() || !std::isfinite(t_s) || (seen_ && !(t_s > last_t_s_))) return;
  last_t_s_ = t_s;
  const bool over = gripper_W.head<2>().norm() < course::kTurntableRadiusM + options_.over_margin_m;
  if (seen_ && !over && over_) left_s_ = t_s;
  const double away_s = t_s - left_s_;  // +infinity if it has never left
  if (over && (!seen_ || !over_)) {
    // Over it again after min_away_s or more (or for the first time): the
    // visit it left has ended, the time away is timed (if it had been
    // over before), and a visit begins. Sooner, it swung past the rim and
    // back: the visit goes on.
    if (LongEnough(away_s)) {
      CloseVisit();
      if (std::isfinite(away_s)) Keep(&gaps_s_, away_s);
      came_s_ = t_s;
    }
  } else if (!over && LongEnough(away_s)) {
    CloseVisit();  // (once: it is then closed)
  }
  over_ = over;
  seen_ = true;
}

bool TableVisits::over_table(double t_s) const {
  return seen_ && (over_ || !LongEnough(t_s - left_s_));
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
