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
#include "lynxstack/core/version.h"
#include "lynxstack/team/script_process.h"
#include "lynxstack/trials/progress.h"
#include "lynxstack/trials/run_trial.h"
#include "lynxstack/trials/shard_settings.h"
#include "lynxstack/trials/trial_summary.h"
#include "lynxstack/trials/worker_pool.h"
#include "script_flags.h"

namespace lynxstack::app {
namespace {

namespace fs = std::filesystem;
using trials::TrialRow;
using trials::TrialSettings;
using trials::TrialStatus;

struct Flags {
  std::string test = "match", policy = "optimal", opponent, sensing, shard, out, fault = "none";
  int trials = 50, jobs = 0;
  std::uint64_t seed = 1;
  double time_limit_s = 300.0;
  bool json = false;
  ScriptFlags script;
};

bool PlaysAScript(const TrialSettings& s) {
  return !s.policy_script.empty() || !s.opponent_script.empty();
}

// settings.json: everything a trial's result depends on, the shard, and
// the trials it holds.
nlohmann::ordered_json SettingsJson(const Flags& f, const TrialSettings& s, int k, int n,
                                    const trials::ShardRange& range) {
  return {{"lynxstack", VersionString()},
          {"test", trials::ToString(s.test)},
          {"trials", s.trials},
          {"first_seed", s.first_seed},
          {"policy", s.PolicyName()},
          {"opponent", s.OpponentName()},
          {"sensing", f.sensing.empty() ? "default" : f.sensing},
          {"fault", trials::ToString(s.fault)},
          {"intercept_time_s", s.intercept_time_s},
          {"time_limit_s", s.time_limit_s},
          {"shard", {k, n}},
          {"range", {range.begin, range.end}}};
}

nlohmann::ordered_json SettingsJsonOf(const Flags& f, const TrialSettings& s, int k, int n,
                                      const trials::ShardRange& range) {
  nlohmann::ordered_json j = SettingsJson(f, s, k, n, range);
  if (PlaysAScript(s)) j["clock"] = team::ToString(s.clock);  // it decides a script's rows
  return j;
}

void WriteJson(const fs::path& path, const nlohmann::ordered_json& j) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
}

int Report(const std::vector<TrialRow>& rows, const std::string& test,
           const nlohmann::ordered_json& settings, const fs::path& out, bool json) {
  trials::WriteTrialsCsv((out / "trials.csv").string(), rows);
  const trials::TrialSummary summary = trials::Summarise(test, rows);
  nlohmann::ordered_json j;
  trials::ToJson(summary, &j);
  j["settings"] = settings;
  WriteJson(out / "summary.json", j);
  WriteJson(out / "settings.json", settings);
  if (json) {
    std::cout << j.dump(2) << "\n";
  } else {
    std::cout << trials::ToText(summary) << "  rows: " << (out / "trials.csv").string() << "\n";
  }
  return summary.ok == summary.trials ? kExitOk : kExitFailure;
}

TrialSettings ParseSettings(const Flags& f) {
  TrialSettings s;
  if (!trials::ParseTrialTest(f.test, &s.test)) {
    throw BadInput("trials: --test: not static, dynamic, untimed, match or intercept: '" + f.test +
                   "'");
  }
  s.trials = f.trials;
  s.first_seed = f.seed;
  s.time_limit_s = f.time_limit_s;
  std::string why;
  if (!match::ParsePolicyName(f.policy, &s.policy, &s.policy_script, &why) ||
      s.policy == control::PolicyKind::kNone) {
    throw BadInput("trials: --policy: not optimal, seed or script:PATH: '" + f.policy + "'" +
                   (why.empty() ? "" : " (" + why + ")"));
  }
  if (!f.opponent.empty()) {
    control::PolicyKind k;
    if (!match::ParsePolicyName(f.opponent, &k, &s.opponent_script, &why)) {
      throw BadInput("trials: --opponent: " + why);
    }
    s.opponent = k;
  }
  s.clock = ClockOf(f.script);
  s.python = f.script.python;
  s.script_timeout_s = f.script.timeout_s;
  if (PlaysAScript(s) && team::ResolveExecutable(s.python).empty()) {
    throw BadInput("trials: --python: no executable '" + s.python + "'");
  }
  if (!f.sensing.empty()) {
    trials::SensingPreset p;
    if (!trials::ParseSensingPreset(f.sensing, &p)) {
      throw BadInput("trials: --sensing: not camera or exact: '" + f.sensing + "'");
    }
    s.sensing = p;
  }
  if (!trials::ParseFault(f.fault, &s.fault)) {
    throw BadInput(
        "trials: --fault: not none, dropouts, latency, noise, rate-step, knock, sweeper or rammer: "
        "'" +
        f.fault + "'");
  }
  if (!s.IsValid(&why)) throw BadInput("trials: " + why);
  return s;
}

// "K/N", 1 <= K <= N.
void ParseShard(const std::string& text, int* k, int* n) {
  *k = 1;
  *n = 1;
  if (text.empty()) return;
  int a = 0, b = 0;
  char slash = 0, extra = 0;
  if (std::sscanf(text.c_str(), "%d%c%d%c", &a, &slash, &b, &extra) != 3 || slash != '/' || b < 1 ||
      a < 1 || a > b) {
    throw BadInput("trials: --shard: not K/N with 1 <= K <= N: '" + text + "'");
  }
  *k = a;
  *n = b;
}

// What a batch runs, every flag checked.
struct Batch {
  TrialSettings settings;
  int k = 1, n = 1;  // shard K of N
};

Batch CheckFlags(const Flags& f) {
  if (f.out.empty()) throw BadInput("trials: --out DIR is required");
  Batch b;
  b.settings = ParseSettings(f);
  ParseShard(f.shard, &b.k, &b.n);
  if (b.n > b.settings.trials) {
    throw BadInput("trials: --shard: " + std::to_string(b.n) + " shards of " +
                   std::to_string(b.settings.trials) + " trials leave some empty");
  }
  if (f.jobs < 0) throw BadInput("trials: --jobs: not >= 0: " + std::to_string(f.jobs));
  return b;
}

int RunBatch(const Flags& f, const Batch& b) {
  TrialSettings s = b.settings;
  const int k = b.k, n = b.n;
  const trials::ShardRange range = trials::Shard(s.trials, k - 1, n);
  const int jobs = f.jobs > 0 ? f.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  const fs::path out(f.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw BadInput("trials: --out: cannot make the directory '" + f.out + "'");
  }
  if (PlaysAScript(s)) {  // each trial's script logs: DIR/scripts/seed-S.COLOUR.log
    const fs::path logs = fs::absolute(out / "scripts");
    fs::create_directories(logs, ec);
    if (ec) throw BadInput("trials: --out: cannot make " + logs.string());
    s.script_log_dir = logs.string();
  }

  std::vector<int> tasks;
  for (int i = range.begin; i < range.end; ++i) tasks.push_back(i);
  std::vector<TrialRow> rows(tasks.size());
  trials::Progress progress(int(tasks.size()), stderr);
  int done = 0;
  trials::RunInWorkers(
      tasks, jobs, s.time_limit_s, [&s](int i) { return trials::ToCsv(trials::RunTrial(s, i)); },
      [&](int i, const trials::WorkerOutcome& o) {
        TrialRow& row = rows[std::size_t(i - range.begin)];
        std::string why;
        if (o.status == trials::WorkerOutcome::Status::kOk &&
            trials::FromCsv(o.output, &row, &why)) {
          // as the worker wrote it
        } else if (o.status == trials::WorkerOutcome::Status::kOk) {
          row = trials::UnfinishedRow(s, i, TrialStatus::kFailed, "unreadable row: " + why,
                                      o.wall_time_s);
        } else {
          const TrialStatus status =
              o.status == trials::WorkerOutcome::Status::kTimeout   ? TrialStatus::kTimeout
              : o.status == trials::WorkerOutcome::Status::kCrashed ? TrialStatus::kCrashed
                                                                    : TrialStatus::kFailed;
          row = trials::UnfinishedRow(s, i, status, o.detail, o.wall_time_s);
        }
        progress.Done(++done);
      });
  progress.Finish();
  return Report(rows, trials::ToString(s.test), SettingsJsonOf(f, s, k, n, range), out, f.json);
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
  return Report(rows, first["test"].get<std::string>(), settings, out, json);
}

}  // namespace

void RegisterTrialsCommand(CLI::App& app, Action& action) {
  CLI::App* cmd = app.add_subcommand(
      "trials",
      "Run a batch of seeded trials, each in a worker process: the seed report's four tests "
      "(static, dynamic, untimed, match) or the interception sweep (intercept); a CSV row per "
      "trial and a Table 1 summary in --out DIR");
  auto f = std::make_shared<Flags>();
  cmd->add_option("--test", f->test, "static, dynamic, untimed, match or intercept")
      ->capture_default_str();
  cmd->add_option("--trials", f->trials, "trials in the batch; trial i plays seed S + i")
      ->capture_default_str();
  cmd->add_option("--seed", f->seed, "the first trial's seed S")->capture_default_str();
  cmd->add_option("--policy", f->policy,
                  "red's policy: optimal, seed or script:PATH (a team's Python script, "
                  "docs/TEAM_SCRIPTS.md; its logs in DIR/scripts)")
      ->capture_default_str();
  cmd->add_option("--opponent", f->opponent,
                  "blue's policy: optimal, seed, none, sweeper, rammer or script:PATH (default: "
                  "seed in a match, else none)");
  cmd->add_option("--sensing", f->sensing,
                  "camera or exact (default: exact; intercept draws one per trial)");
  cmd->add_option("--fault", f->fault,
                  "a fault to play through: none, dropouts (30 %), latency (150 ms), noise (5 mm), "
                  "rate-step (0.5 -> 0.8 rad/s half-way), knock (a turntable block struck off at "
                  "15 s), sweeper or rammer (the opponent)")
      ->capture_default_str();
  cmd->add_option("--jobs", f->jobs, "worker processes at once (default: one per core)");
  cmd->add_option("--shard", f->shard, "run only the K-th of N contiguous slices: K/N");
  cmd->add_option("--time-limit", f->time_limit_s,
                  "wall-clock seconds a trial may take before it is killed and recorded as "
                  "timed out")
      ->capture_default_str();
  cmd->add_option("--out", f->out, "directory for trials.csv, summary.json, settings.json");
  cmd->add_flag("--json", f->json, "print the summary as JSON");
  AddScriptFlags(cmd, &f->script, "lockstep");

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
    const Batch batch = CheckFlags(*f);
    action = [f, batch] { return RunBatch(*f, batch); };
  });
}

}  // namespace lynxstack::app
