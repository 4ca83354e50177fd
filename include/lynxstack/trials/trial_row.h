#pragma once

// One trial's result, and the CSV that holds a batch of them (one row per
// trial, in trial order; the columns are kTrialColumns). Every preset
// writes the same columns; those that do not apply are left empty (the
// interception's in a match, the tower's in an interception). The timings
// (planner_ms_median, planner_ms_max, wall_time_s) are the last numbers:
// all that comes before them is the same in every run of the same trial.

#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace lynxstack::trials {

// How a trial ended: played to its end; killed at the time limit; died
// (a signal); failed (an exception, or a worker that exited without a row).
enum class TrialStatus { kOk, kTimeout, kCrashed, kFailed };
const char* ToString(TrialStatus status);
bool ParseTrialStatus(const std::string& text, TrialStatus* status);

struct TrialRow {
  int index = 0;
  std::uint64_t seed = 0;
  // Names from closed sets (ToString of TrialTest, PolicyKind,
  // SensingPreset); FromCsv refuses others.
  std::string test = "match", policy = "optimal", opponent = "seed", sensing = "exact";
  TrialStatus status = TrialStatus::kOk;
  std::string message;  // why, when not ok
  // Red's match (empty in an interception trial and when not ok).
  std::optional<int> score, opponent_score, blocks, static_blocks, dynamic_blocks, white_faces,
      stack_height_mm;
  std::optional<bool> tower_standing;
  // longest_idle_s: between two skills; longest_stall_s: of that, not
  // yielding to the opponent (PolicyStatistics::longest_stall_s).
  std::optional<double> last_place_s, longest_idle_s, longest_stall_s;
  // Still since the last skill at the whistle (PolicyStatistics::
  // trailing_stall_s), and red's blocks then on its own static platforms
  // (MatchSummary's TeamSummary::blocks_left_on_platforms): together, a
  // stall to the end that longest_stall_s (between two skills) misses.
  std::optional<double> trailing_stall_s;
  std::optional<int> blocks_left_on_platforms;
  // Red's statistics (when ok).
  std::optional<int> picks_attempted, picks_succeeded, failed_picks, drops, interceptions_attempted,
      interceptions_closed, interceptions_succeeded, collisions, safe_holds, planner_solves;
  std::optional<double> planner_ms_median, planner_ms_max;
  // An interception trial: the draw, and what happened.
  std::optional<double> rate_rad_per_s, radius_m, phase_rad;
  std::optional<bool> lifted;
  std::optional<double> time_to_grasp_s;  // the fingers' closing on the block
  std::optional<int> replans;             // planner solves after the first
  // The policy's rate estimate and its standard deviation at the grasp (or
  // at the end, without one).
  std::optional<double> omega_estimate_rad_per_s, omega_std_rad_per_s;
  double wall_time_s = 0.0;
};

extern const std::vector<std::string> kTrialColumns;

std::string CsvHeader();
std::string ToCsv(const TrialRow& row);
// Parses one data row; on failure false and *why names the column.
bool FromCsv(const std::string& line, TrialRow* row, std::string* why);

// Reads a whole trials.csv: false with "FILE:LINE: what" in *why.
bool ReadTrialsCsv(const std::string& path, std::vector<TrialRow>* rows, std::string* why);
// The same for the text read from `in`; `path` names it in *why.
bool ReadTrialsCsv(std::istream& in, const std::string& path, std::vector<TrialRow>* rows,
                   std::string* why);
// Throws std::runtime_error if the file cannot be written.
void WriteTrialsCsv(const std::string& path, const std::vector<TrialRow>& rows);

}  // namespace lynxstack::trials
