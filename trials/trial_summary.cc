#include "lynxstack/trials/trial_summary.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace lynxstack::trials {

MeanStd Describe(std::vector<double> v) {
  MeanStd s;
  s.n = int(v.size());
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  for (const double x : v) s.mean += x;
  s.mean /= double(v.size());
  for (const double x : v) s.std += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(s.std / double(v.size() - 1)) : 0.0;
  s.min = v.front();
  s.max = v.back();
  const std::size_t h = v.size() / 2;
  s.median = v.size() % 2 ? v[h] : 0.5 * (v[h - 1] + v[h]);
  return s;
}

namespace {

template <typename T>
MeanStd Over(const std::vector<TrialRow>& rows, std::optional<T> TrialRow::*field) {
  std::vector<double> v;
  for (const TrialRow& r : rows) {
    if (r.status == TrialStatus::kOk && r.*field) v.push_back(double(*(r.*field)));
  }
  return Describe(v);
}

nlohmann::ordered_json Json(const MeanStd& s) {
  return {{"n", s.n},     {"mean", s.mean},     {"std", s.std},
          {"min", s.min}, {"median", s.median}, {"max", s.max}};
}

}  // namespace

TrialSummary Summarise(const std::string& test, const std::vector<TrialRow>& rows) {
  TrialSummary s;
  s.test = test;
  s.trials = int(rows.size());
  s.against_opponent = !rows.empty() && rows.front().opponent != "none";
  int lifted = 0;
  std::vector<double> omega_error;
  for (const TrialRow& r : rows) {
    switch (r.status) {
      case TrialStatus::kOk:
        ++s.ok;
        break;
      case TrialStatus::kTimeout:
        ++s.timeouts;
        break;
      case TrialStatus::kCrashed:
        ++s.crashes;
        break;
      case TrialStatus::kFailed:
        ++s.failures;
        break;
    }
    if (r.status != TrialStatus::kOk) {
      s.unfinished.push_back(r.index);
      continue;
    }
    if (r.longest_stall_s && *r.longest_stall_s > 5.0) ++s.stalled;
    if (r.longest_idle_s && *r.longest_idle_s > 5.0) ++s.idled;
    if (r.trailing_stall_s && *r.trailing_stall_s > 5.0 && r.blocks_left_on_platforms &&
        *r.blocks_left_on_platforms > 0) {
      ++s.stopped;
    }
    if (r.tower_standing && *r.tower_standing) ++s.towers_standing;
    if (r.opponent != "none" && r.score && r.opponent_score && *r.score > *r.opponent_score) {
      ++s.wins;
    }
    if (r.lifted && *r.lifted) ++lifted;
    if (r.omega_estimate_rad_per_s && r.rate_rad_per_s) {
      omega_error.push_back(*r.omega_estimate_rad_per_s - *r.rate_rad_per_s);
    }
  }
  s.time_s = Over(rows, &TrialRow::last_place_s);
  s.score = Over(rows, &TrialRow::score);
  s.stack_height_mm = Over(rows, &TrialRow::stack_height_mm);
  s.static_blocks = Over(rows, &TrialRow::static_blocks);
  s.dynamic_blocks = Over(rows, &TrialRow::dynamic_blocks);
  s.failed_picks = Over(rows, &TrialRow::failed_picks);
  s.time_to_grasp_s = Over(rows, &TrialRow::time_to_grasp_s);
  s.planner_ms_median = Over(rows, &TrialRow::planner_ms_median);
  s.omega_error_rad_per_s = Describe(omega_error);
  s.interception_success_rate = s.ok > 0 ? double(lifted) / double(s.ok) : 0.0;
  return s;
}

void ToJson(const TrialSummary& s, nlohmann::ordered_json* j) {
  nlohmann::ordered_json& o = *j;
  o["test"] = s.test;
  o["trials"] = s.trials;
  o["status"] = {{"ok", s.ok},
                 {"timeout", s.timeouts},
                 {"crashed", s.crashes},
                 {"failed", s.failures},
                 {"stalled", s.stalled},
                 {"idle_over_5s", s.idled},
                 {"stopped_with_blocks_left", s.stopped}};
  o["unfinished"] = s.unfinished;
  if (s.test == "intercept") {
    o["interception_success_rate"] = s.interception_success_rate;
    o["summary"] = {{"time_to_grasp_s", Json(s.time_to_grasp_s)},
                    {"omega_error_rad_per_s", Json(s.omega_error_rad_per_s)},
                    {"planner_ms_median", Json(s.planner_ms_median)},
                    {"failed_picks", Json(s.failed_picks)}};
  } else {
    o["summary"] = {{"time_s", Json(s.time_s)},
                    {"score", Json(s.score)},
                    {"stack_height_mm", Json(s.stack_height_mm)},
                    {"static_blocks", Json(s.static_blocks)},
                    {"dynamic_blocks", Json(s.dynamic_blocks)},
                    {"failed_picks", Json(s.failed_picks)},
                    {"towers_standing", s.towers_standing}};
    if (s.against_opponent) o["summary"]["wins"] = s.wins;
  }
}

std::string ToText(const TrialSummary& s) {
  char b[200];
  std::string out;
  const auto line = [&](const char* name, const MeanStd& m, int digits) {
    std::snprintf(b, sizeof b, "  %-22s %8.*f +/- %-8.*f (min %.*f, median %.*f, max %.*f)\n", name,
                  digits, m.mean, digits, m.std, digits, m.min, digits, m.median, digits, m.max);
    out += b;
  };
  std::snprintf(b, sizeof b,
                "%s: %d trials, %d ended (%d timed out, %d crashed, %d failed), %d stalled (%d "
                "idle over 5 s), %d stopped with blocks left\n",
                s.test.c_str(), s.trials, s.ok, s.timeouts, s.crashes, s.failures, s.stalled,
                s.idled, s.stopped);
  out += b;
  if (s.ok == 0) {
    out += "  no trial ended\n";
  } else if (s.test == "intercept") {
    std::snprintf(b, sizeof b, "  %-22s %7.1f %% (%d of %d ended)\n", "lifted",
                  100.0 * s.interception_success_rate,
                  int(std::lround(s.interception_success_rate * s.ok)), s.ok);
    out += b;
    line("time to grasp (s)", s.time_to_grasp_s, 2);
    line("rate error (rad/s)", s.omega_error_rad_per_s, 4);
    line("planner median (ms)", s.planner_ms_median, 1);
  } else {
    line("time (s)", s.time_s, 1);
    line("score", s.score, 1);
    line("stack height (mm)", s.stack_height_mm, 1);
    line("static blocks", s.static_blocks, 2);
    line("dynamic blocks", s.dynamic_blocks, 2);
    line("failed picks", s.failed_picks, 2);
    std::snprintf(b, sizeof b, "  towers standing %d of %d\n", s.towers_standing, s.ok);
    out += b;
    if (s.against_opponent) {
      std::snprintf(b, sizeof b, "  won %d of %d\n", s.wins, s.ok);
      out += b;
    }
  }
  if (!s.unfinished.empty()) {
    out += "  unfinished trials:";
    for (const int i : s.unfinished) out += " " + std::to_string(i);
    out += "\n";
  }
  return out;
}

}  // namespace lynxstack::trials
