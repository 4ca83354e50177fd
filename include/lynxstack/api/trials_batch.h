#pragma once

// A batch of seeded trials as `lynxstack trials` and lynxstack.trials() run
// it: the request (the command's flags), every value checked; the trials in
// worker processes; and DIR/trials.csv (a row per trial), summary.json (the
// seed report's Table 1 and the settings) and settings.json (what was run,
// for `trials merge` to check that shards agree).

#include <cstdint>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lynxstack/api/bad_request.h"
#include "lynxstack/api/team_policy.h"
#include "lynxstack/trials/trial_row.h"
#include "lynxstack/trials/trial_settings.h"
#include "lynxstack/trials/trial_summary.h"

namespace lynxstack::api {

struct TrialsRequest {
  std::string test = "match";  // static, dynamic, untimed, match or intercept
  std::string policy = "optimal";
  std::string opponent;  // empty: the test's default
  std::string sensing;   // empty: the test's default
  std::string shard;     // "K/N", or empty: the whole batch
  std::string out;       // the directory written (required)
  std::string fault = "none";
  int trials = 50;
  int jobs = 0;                 // worker processes at once; 0: one per core
  std::uint64_t seed = 1;       // trial i plays seed + i
  double time_limit_s = 300.0;  // a trial's wall time before it is killed
  ScriptSettings script{"lockstep"};
};

// What a batch runs: the trials' settings and the shard K of N.
struct TrialsBatch {
  trials::TrialSettings settings;
  int k = 1, n = 1;
};

// The batch a request runs; BadRequest naming the command's flag otherwise.
TrialsBatch CheckTrialsRequest(const TrialsRequest& request);

struct TrialsResult {
  std::vector<trials::TrialRow> rows;
  trials::TrialSummary summary;
  nlohmann::ordered_json json;  // summary.json: the summary and the settings
  bool all_ok() const { return summary.ok == summary.trials; }
};

// Runs the batch's trials in worker processes (request.jobs at once; a
// trial that crashes or overruns its time limit is a row that says so),
// progress on progress_out, and writes the batch's directory. BadRequest
// if the directory cannot be made.
TrialsResult RunTrials(const TrialsRequest& request, const TrialsBatch& batch,
                       std::FILE* progress_out);

// Writes rows, their summary and `settings` to out_dir (a shard's merge
// too), and returns them.
TrialsResult WriteTrials(const std::vector<trials::TrialRow>& rows, const std::string& test,
                         const nlohmann::ordered_json& settings, const std::string& out_dir);

}  // namespace lynxstack::api
