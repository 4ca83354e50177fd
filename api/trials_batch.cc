#include "lynxstack/api/trials_batch.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "lynxstack/api/team_policy.h"
#include "lynxstack/core/version.h"
#include "lynxstack/team/script_process.h"
#include "lynxstack/trials/progress.h"
#include "lynxstack/trials/run_trial.h"
#include "lynxstack/trials/worker_pool.h"

namespace lynxstack::api {
namespace {

namespace fs = std::filesystem;
using trials::TrialRow;
using trials::TrialSettings;
using trials::TrialStatus;

bool PlaysAScript(const TrialSettings& s) {
  return !s.policy_script.empty() || !s.opponent_script.empty();
}

// settings.json: everything a trial's result depends on, the shard, and
// the trials it holds.
nlohmann::ordered_json SettingsJson(const TrialsRequest& f, const TrialSettings& s, int k, int n,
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

nlohmann::ordered_json SettingsJsonOf(const TrialsRequest& f, const TrialSettings& s, int k, int n,
                                      const trials::ShardRange& range) {
  nlohmann::ordered_json j = SettingsJson(f, s, k, n, range);
  if (PlaysAScript(s)) j["clock"] = team::ToString(s.clock);         // it decides a script's rows
  if (PlaysAScript(s) && !s.compat.empty()) j["compat"] = s.compat;  // as does this
  return j;
}

void WriteJson(const fs::path& path, const nlohmann::ordered_json& j) {
  std::ofstream out(path);
  out << j.dump(2) << "\n";
  if (!out) throw std::runtime_error(path.string() + ": cannot be written");
}

TrialSettings ParseSettings(const TrialsRequest& f) {
  TrialSettings s;
  if (!trials::ParseTrialTest(f.test, &s.test)) {
    throw BadRequest("trials: --test: not static, dynamic, untimed, match or intercept: '" +
                     f.test + "'");
  }
  s.trials = f.trials;
  s.first_seed = f.seed;
  s.time_limit_s = f.time_limit_s;
  std::string why;
  if (!match::ParsePolicyName(f.policy, &s.policy, &s.policy_script, &why) ||
      s.policy == control::PolicyKind::kNone) {
    throw BadRequest("trials: --policy: not optimal, seed or script:PATH: '" + f.policy + "'" +
                     (why.empty() ? "" : " (" + why + ")"));
  }
  if (!f.opponent.empty()) {
    control::PolicyKind k;
    if (!match::ParsePolicyName(f.opponent, &k, &s.opponent_script, &why)) {
      throw BadRequest("trials: --opponent: " + why);
    }
    s.opponent = k;
  }
  s.clock = api::ClockOf(f.script);
  s.script_timeout_s = f.script.timeout_s;
  if (PlaysAScript(s)) {
    s.python = api::InterpreterOf("trials: --python", f.script);
    try {
      api::CheckScriptSettings(f.script);
    } catch (const BadRequest& e) {
      throw BadRequest(std::string("trials: ") + e.what());
    }
  }
  s.compat = f.script.compat;
  s.script_log_mb = f.script.log_mb;
  s.script_memory_mb = f.script.memory_mb;
  if (!f.sensing.empty()) {
    trials::SensingPreset p;
    if (!trials::ParseSensingPreset(f.sensing, &p)) {
      throw BadRequest("trials: --sensing: not camera or exact: '" + f.sensing + "'");
    }
    s.sensing = p;
  }
  if (!trials::ParseFault(f.fault, &s.fault)) {
    throw BadRequest(
        "trials: --fault: not none, dropouts, latency, noise, rate-step, knock, sweeper or rammer: "
        "'" +
        f.fault + "'");
  }
  if (!s.IsValid(&why)) throw BadRequest("trials: " + why);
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
    throw BadRequest("trials: --shard: not K/N with 1 <= K <= N: '" + text + "'");
  }
  *k = a;
  *n = b;
}

}  // namespace

TrialsBatch CheckTrialsRequest(const TrialsRequest& f) {
  if (f.out.empty()) throw BadRequest("trials: --out DIR is required");
  TrialsBatch b;
  b.settings = ParseSettings(f);
  ParseShard(f.shard, &b.k, &b.n);
  if (b.n > b.settings.trials) {
    throw BadRequest("trials: --shard: " + std::to_string(b.n) + " shards of " +
                     std::to_string(b.settings.trials) + " trials leave some empty");
  }
  if (f.jobs < 0) throw BadRequest("trials: --jobs: not >= 0: " + std::to_string(f.jobs));
  return b;
}

TrialsResult WriteTrials(const std::vector<TrialRow>& rows, const std::string& test,
                         const nlohmann::ordered_json& settings, const std::string& out_dir) {
  const fs::path out(out_dir);
  trials::WriteTrialsCsv((out / "trials.csv").string(), rows);
  TrialsResult result;
  result.rows = rows;
  result.summary = trials::Summarise(test, rows);
  trials::ToJson(result.summary, &result.json);
  result.json["settings"] = settings;
  WriteJson(out / "summary.json", result.json);
  WriteJson(out / "settings.json", settings);
  return result;
}

TrialsResult RunTrials(const TrialsRequest& f, const TrialsBatch& b, std::FILE* progress_out) {
  TrialSettings s = b.settings;
  const int k = b.k, n = b.n;
  const trials::ShardRange range = trials::Shard(s.trials, k - 1, n);
  const int jobs = f.jobs > 0 ? f.jobs : int(std::max(1u, std::thread::hardware_concurrency()));
  const fs::path out(f.out);
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec || !fs::is_directory(out)) {
    throw BadRequest("trials: --out: cannot make the directory '" + f.out + "'");
  }
  if (PlaysAScript(s)) {  // each trial's script logs: DIR/scripts/seed-S.COLOUR.log
    const fs::path logs = fs::absolute(out / "scripts");
    fs::create_directories(logs, ec);
    if (ec) throw BadRequest("trials: --out: cannot make " + logs.string());
    s.script_log_dir = logs.string();
  }

  std::vector<int> tasks;
  for (int i = range.begin; i < range.end; ++i) tasks.push_back(i);
  std::vector<TrialRow> rows(tasks.size());
  trials::Progress progress(int(tasks.size()), progress_out);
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
  return WriteTrials(rows, trials::ToString(s.test), SettingsJsonOf(f, s, k, n, range),
                     out.string());
}

}  // namespace lynxstack::api
