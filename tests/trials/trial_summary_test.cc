// What a batch adds up to: each status counted once, from the rows that
// ended.
#include "lynxstack/trials/trial_summary.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <vector>

namespace lynxstack::trials {
namespace {

TrialRow Ended(double trailing_stall_s, int blocks_left) {
  TrialRow r;
  r.score = 50;
  r.opponent_score = 40;
  r.longest_stall_s = 0.0;
  r.trailing_stall_s = trailing_stall_s;
  r.blocks_left_on_platforms = blocks_left;
  return r;
}

// Still for over 5 s at the whistle with blocks left on the own platforms:
// both, or it is not counted; a trial that did not end is not counted.
TEST(TrialSummary, CountsAStallToTheWhistleOnlyWithBlocksLeft) {
  std::vector<TrialRow> rows = {Ended(6.0, 2), Ended(6.0, 0), Ended(3.0, 2), Ended(40.0, 1),
                                Ended(6.0, 2)};
  rows[2].longest_stall_s = 7.0;  // a stall between two skills, then moving on
  rows.back().status = TrialStatus::kTimeout;
  TrialRow intercept;  // an interception trial has neither column
  intercept.test = "intercept";
  rows.push_back(intercept);
  const TrialSummary s = Summarise("match", rows);
  EXPECT_EQ(s.stopped, 2);
  EXPECT_EQ(s.stalled, 1);  // longest_stall_s: between two skills, counted apart
  nlohmann::ordered_json j;
  ToJson(s, &j);
  EXPECT_EQ(j["status"]["stopped_with_blocks_left"], 2);
  EXPECT_NE(ToText(s).find("2 stopped with blocks left"), std::string::npos) << ToText(s);
}

}  // namespace
}  // namespace lynxstack::trials
