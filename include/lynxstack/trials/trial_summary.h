#pragma once

// What a batch adds up to, as the seed report's Table 1 has it: mean and
// standard deviation of the time (the last place), score, stack height,
// static and dynamic blocks and failed picks over the trials that ended,
// and every status counted; for `intercept` the share of trials whose
// block was lifted, and the rate error.

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "lynxstack/trials/trial_row.h"

namespace lynxstack::trials {

struct MeanStd {
  int n = 0;
  double mean = 0.0, std = 0.0, min = 0.0, median = 0.0, max = 0.0;
};
MeanStd Describe(std::vector<double> values);

struct TrialSummary {
  std::string test;
  int trials = 0;
  int ok = 0, timeouts = 0, crashes = 0, failures = 0;
  // Ended, but idle more than 5 s between two skills without yielding to
  // the opponent (stalled), or at all (idled: stalled or waiting for the
  // other arm to leave every block in reach).
  int stalled = 0;
  int idled = 0;
  // Still for over 5 s at the whistle with blocks left on the own
  // platforms (bench match's stopped_with_blocks_left).
  int stopped = 0;
  MeanStd time_s, score, stack_height_mm, static_blocks, dynamic_blocks, failed_picks;
  int towers_standing = 0;
  bool against_opponent = false;  // blue played
  int wins = 0;                   // score above the opponent's
  // intercept: lifted / trials that ended, and the rate error's spread.
  double interception_success_rate = 0.0;
  MeanStd time_to_grasp_s, omega_error_rad_per_s, planner_ms_median;
  std::vector<int> unfinished;  // the indices of trials that did not end
};

TrialSummary Summarise(const std::string& test, const std::vector<TrialRow>& rows);

// {"test", "trials", "summary": {...}, "interception_success_rate" (intercept), ...}
void ToJson(const TrialSummary& s, nlohmann::ordered_json* j);
// As Table 1 prints, a line per quantity.
std::string ToText(const TrialSummary& s);

}  // namespace lynxstack::trials
