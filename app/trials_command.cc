// lynxstack trials: batches of seeded trials, each in a worker process of
// its own (--jobs at a time), optionally one shard of the batch; and
// `trials merge`, which joins shards into the batch they came from.
//
// DIR gets trials.csv (a row per trial, trial_row.h), summary.json and
// settings.json (what was run, for merge to check the shards agree).

#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "command.h"
#include "lynxstack/api/trials_batch.h"
#include "lynxstack/trials/shard_settings.h"
#include "script_flags.h"

namespace lynxstack::app {
namespace {

namespace fs = std::filesystem;
using trials::TrialRow;

// Prints what the batch wrote; 0 when every trial ran, 1 otherwise.
int Report(const api::TrialsResult& r, const std::string& out_dir, bool json) {
  if (json) {
    std::cout << r.json.dump(2) << "\n";
  } else {
    std::cout << trials::ToText(r.summary)
              << "  rows: " << (fs::path(out_dir) / "trials.csv").string() << "\n";
  }
  return r.all_ok() ? kExitOk : kExitFailure;
}

int Merge(const std::vector<std::string>& dirs, const std::string& out_dir, bool json) {
  nlohmann::ordered_json first;
  std::vector<TrialRow> rows;
  std::vector<int> seen;
  for (const std::string& d : dirs) {
    const fs::path settings_path = fs::path(d) / "settings.json";
    std::ifstream in(settings_path);
    if (!in) throw BadInput("trials merge: " + settings_path.string() + ": cannot be read");
    std::ostringstream text;
    text << in.rdbuf();
    trials::ShardSettings s;
    std::string why;
    if (!trials::ParseShardSettings(text.str(), settings_path.string(), &s, &why)) {
      throw BadInput("trials merge: " + why);
    }
    if (first.is_null()) {
      first = s.batch;
      seen.assign(std::size_t(s.trials), 0);
    } else {
      for (const auto& [key, value] : s.batch.items()) {
        if (!first.contains(key) || first[key] != value) {
          throw BadInput("trials merge: " + settings_path.string() + ": " + key + " = " +
                         value.dump() + ", but the first shard has " +
                         (first.contains(key) ? first[key].dump() : "none"));
        }
      }
    }
    std::vector<TrialRow> shard_rows;
    if (!trials::ReadTrialsCsv((fs::path(d) / "trials.csv").string(), &shard_rows, &why)) {
      throw BadInput("trials merge: " + why);
    }
    for (const TrialRow& r : shard_rows) {
      if (r.index < 0 || r.index >= int(seen.size())) {
        throw BadInput("trials merge: " + d + "/trials.csv: trial " + std::to_string(r.index) +
                       " is not in the batch of " + std::to_string(seen.size()));
      }
      if (seen[std::size_t(r.index)]++) {
        throw BadInput("trials merge: " + d + "/trials.csv: trial " + std::to_string(r.index) +
                       " is in more than one shard");
      }
      rows.push_back(r);
    }
  }
  for (std::size_t i = 0; i < seen.size(); ++i) {
    if (!seen[i]) {
      throw BadInput("trials merge: trial " + std::to_string(i) + " is in none of the shards");
    }
  }
  std::sort(rows.begin(), rows.end(),
            [](const TrialRow& a, const TrialRow& b) { return a.index < b.index; });
  const fs::path out(out_dir);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw BadInput("trials merge: --out: cannot make the directory '" + out_dir + "'");
  }
  nlohmann::ordered_json settings = first;
  settings["shard"] = {1, 1};
  settings["range"] = {0, int(seen.size())};
  return Report(api::WriteTrials(rows, first["test"].get<std::string>(), settings, out.string()),
                out.string(), json);
}

}  // namespace

void RegisterTrialsCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "trials",
      "Run a batch of seeded trials, each in a worker process: the seed report's four tests "
      "(static, dynamic, untimed, match) or the interception sweep (intercept); a CSV row per "
      "trial and a Table 1 summary in --out DIR");
  struct Flags {
    api::TrialsRequest request;
    bool json = false;
  };
  auto f = std::make_shared<Flags>();
  cmd->add_option("--test", f->request.test, "static, dynamic, untimed, match or intercept")
      ->capture_default_str();
  cmd->add_option("--trials", f->request.trials, "trials in the batch; trial i plays seed S + i")
      ->capture_default_str();
  cmd->add_option("--seed", f->request.seed, "the first trial's seed S")->capture_default_str();
  cmd->add_option("--policy", f->request.policy,
                  "red's policy: optimal, seed or script:PATH (a team's Python script, "
                  "docs/TEAM_SCRIPTS.md; its logs in DIR/scripts)")
      ->capture_default_str();
  cmd->add_option("--opponent", f->request.opponent,
                  "blue's policy: optimal, seed, none, sweeper, rammer, parker, "
                  "swinger, hoverer "
                  "or script:PATH (default: "
                  "seed in a match, else none)");
  cmd->add_option("--sensing", f->request.sensing,
                  "camera or exact (default: exact; intercept draws one per trial)");
  cmd->add_option("--fault", f->request.fault,
                  "a fault to play through: none, dropouts (30 %), latency (150 ms), noise (5 mm), "
                  "rate-step (0.5 -> 0.8 rad/s half-way), knock (a turntable block struck off at "
                  "15 s), sweeper or rammer (the opponent)")
      ->capture_default_str();
  cmd->add_option("--jobs", f->request.jobs, "worker processes at once (default: one per core)");
  cmd->add_option("--shard", f->request.shard, "run only the K-th of N contiguous slices: K/N");
  cmd->add_option("--time-limit", f->request.time_limit_s,
                  "wall-clock seconds a trial may take before it is killed and recorded as "
                  "timed out")
      ->capture_default_str();
  cmd->add_option("--out", f->request.out, "directory for trials.csv, summary.json, settings.json");
  cmd->add_flag("--json", f->json, "print the summary as JSON");
  AddScriptFlags(cmd, &f->request.script, "lockstep");

  CLI::App* merge = cmd->add_subcommand(
      "merge", "Join the shards' directories into one batch, identical to an unsharded run");
  auto dirs = std::make_shared<std::vector<std::string>>();
  auto merge_out = std::make_shared<std::string>();
  auto merge_json = std::make_shared<bool>(false);
  merge->add_option("DIR", *dirs, "the shards' --out directories")->required();
  merge->add_option("--out", *merge_out, "directory for the merged batch")->required();
  merge->add_flag("--json", *merge_json, "print the summary as JSON");
  merge->callback([&action, dirs, merge_out, merge_json] {
    action = [dirs, merge_out, merge_json] { return Merge(*dirs, *merge_out, *merge_json); };
  });
  cmd->callback([&action, f, cmd] {
    if (cmd->got_subcommand("merge")) return;
    const api::TrialsBatch batch = api::CheckTrialsRequest(f->request);
    action = [f, batch] {
      return Report(api::RunTrials(f->request, batch, stderr), f->request.out, f->json);
    };
  });
}

}  // namespace lynxstack::app
