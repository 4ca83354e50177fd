// lynxstack trials, end to end: the same rows for any number of jobs and
// for shards merged, unfinished trials recorded, bad input named.

#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.h"

namespace lynxstack {
namespace {

// trials.csv without its timing columns (planner_ms_median, planner_ms_max,
// wall_time_s: the three before the last, message), which are all that may
// differ between two runs of the same trials.
std::string UntimedRows(const std::string& dir) {
  std::istringstream in(ReadAll(dir + "/trials.csv"));
  std::string line, out;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::string field;
    bool quoted = false;
    for (const char c : line) {
      if (c == '"') quoted = !quoted;
      if (c == ',' && !quoted) {
        f.push_back(field);
        field.clear();
      } else {
        field += c;
      }
    }
    f.push_back(field);
    EXPECT_GE(f.size(), 4u);
    for (std::size_t i = 0; i < f.size(); ++i) {
      if (i + 4 >= f.size() && i + 1 < f.size()) continue;  // the three timings
      out += f[i] + ",";
    }
    out += "\n";
  }
  return out;
}

std::string Dir(const std::string& leaf) {
  const std::string d = TempPath(leaf);
  std::filesystem::remove_all(d);
  return d;
}

TEST(TrialsCli, JobsAndMergedShardsGiveTheSameRows) {
  for (const std::string test : {"intercept", "match"}) {
    const std::string n = test == "intercept" ? "7" : "3";
    const std::string base = "trials --test " + test + " --trials " + n + " --seed 40";
    const std::string one = Dir(test + "_j1"), two = Dir(test + "_j2");
    const CliResult r1 = RunCli(base + " --jobs 1 --out " + one);
    ASSERT_EQ(r1.exit_code, 0) << r1.err;
    const CliResult r2 = RunCli(base + " --jobs 2 --out " + two);
    ASSERT_EQ(r2.exit_code, 0) << r2.err;
    EXPECT_EQ(UntimedRows(one), UntimedRows(two)) << test;
    EXPECT_EQ(CountLines(ReadAll(one + "/trials.csv")), std::stoi(n) + 1);
    // Shards in any order, merged: the unsharded batch.
    std::string shards;
    for (const std::string k : {"2", "1", "3"}) {
      const std::string d = Dir(test + "_shard" + k);
      const CliResult r = RunCli(base + " --jobs 2 --shard " + k + "/3 --out " + d);
      ASSERT_EQ(r.exit_code, 0) << r.err;
      shards += " " + d;
    }
    const std::string merged = Dir(test + "_merged");
    const CliResult m = RunCli("trials merge" + shards + " --out " + merged);
    ASSERT_EQ(m.exit_code, 0) << m.err;
    EXPECT_EQ(UntimedRows(one), UntimedRows(merged)) << test;
    EXPECT_EQ(ReadAll(one + "/settings.json"), ReadAll(merged + "/settings.json"));
  }
}

TEST(TrialsCli, PrintsTheSummaryAsJson) {
  const std::string d = Dir("json");
  const CliResult r =
      RunCli("trials --test intercept --trials 3 --seed 5 --jobs 2 --json --out " + d);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["test"], "intercept");
  EXPECT_EQ(j["trials"], 3);
  EXPECT_EQ(j["status"]["ok"], 3);
  EXPECT_DOUBLE_EQ(j["interception_success_rate"].get<double>(), 1.0);
  EXPECT_EQ(j["summary"]["time_to_grasp_s"]["n"], 3);
  EXPECT_EQ(nlohmann::json::parse(ReadAll(d + "/summary.json")), j);
}

TEST(TrialsCli, TrialsOverTheTimeLimitAreRecordedAndTheBatchGoesOn) {
  const std::string d = Dir("timeout");
  const CliResult r =
      RunCli("trials --test untimed --trials 3 --seed 9 --jobs 2 --time-limit 0.2 --out " + d);
  EXPECT_EQ(r.exit_code, 1) << r.err;  // the batch ran; not every trial ended
  EXPECT_NE(r.out.find("3 trials, 0 ended (3 timed out"), std::string::npos) << r.out;
  const std::string csv = ReadAll(d + "/trials.csv");
  for (const std::string seed : {"9", "10", "11"}) {
    EXPECT_NE(csv.find("," + seed + ",untimed,optimal,none,exact,timeout,"), std::string::npos)
        << csv;
  }
}

TEST(TrialsCli, MergeRefusesShardsThatDoNotMakeOneBatch) {
  const std::string a = Dir("m_a"), b = Dir("m_b"), c = Dir("m_c"), out = Dir("m_out");
  const std::string base = "trials --test intercept --trials 4 --jobs 2";
  ASSERT_EQ(RunCli(base + " --seed 1 --shard 1/2 --out " + a).exit_code, 0);
  ASSERT_EQ(RunCli(base + " --seed 1 --shard 2/2 --out " + b).exit_code, 0);
  ASSERT_EQ(RunCli(base + " --seed 2 --shard 2/2 --out " + c).exit_code, 0);
  const auto merge_err = [&](const std::string& dirs) {
    const CliResult r = RunCli("trials merge " + dirs + " --out " + out);
    EXPECT_EQ(r.exit_code, 2) << dirs;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
    return r.err;
  };
  EXPECT_NE(merge_err(a + " " + c).find("first_seed = 2"), std::string::npos);
  EXPECT_NE(merge_err(a + " " + a + " " + b).find("more than one shard"), std::string::npos);
  EXPECT_NE(merge_err(a).find("trial 2 is in none of the shards"), std::string::npos);
  WriteFile(b + "/trials.csv", ReadAll(b + "/trials.csv") + "3,oops\n");
  EXPECT_NE(merge_err(a + " " + b).find(b + "/trials.csv:4: "), std::string::npos);
}

TEST(TrialsCli, BadFlagsAreNamed) {
  const std::string d = Dir("bad");
  const std::pair<std::string, std::string> cases[] = {
      {"--test jump --out " + d, "--test: not static"},
      {"--test match --shard 3/2 --out " + d, "--shard: not K/N"},
      {"--test match --trials 2 --shard 1/3 --out " + d, "leave some empty"},
      {"--test match --trials 0 --out " + d, "trials = 0"},
      {"--test match --policy none --out " + d, "--policy: not optimal, seed or script:PATH"},
      {"--test match --sensing fog --out " + d, "--sensing: not camera or exact"},
      {"--test static --policy script:/etc/hostname --out " + d,
       "test: a script plays only in a match"},
      {"--test match --opponent script:/nonexistent.py --out " + d, "--opponent: script: cannot"},
      {"--test match", "--out DIR is required"},
  };
  for (const auto& [args, message] : cases) {
    const CliResult r = RunCli("trials " + args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(CountLines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
  }
}

}  // namespace
}  // namespace lynxstack
