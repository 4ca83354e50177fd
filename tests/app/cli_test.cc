// End-to-end tests of the lynxstack command.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.h"
#include "lynxstack/core/forward_kinematics.h"
#include "lynxstack/core/geometry.h"
#include "lynxstack/core/version.h"

namespace lynxstack {
namespace {

TEST(Cli, VersionAndHelp) {
  CliResult r = RunCli("--version");
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_EQ(r.out, std::string("lynxstack ") + VersionString() + "\n");
  for (const char* sub : {"", "kin", "kin fk", "kin ik", "score", "world", "sim", "calibrate",
                          "synthlog", "bench", "bench ocp"}) {
    r = RunCli(std::string(sub) + " --help");
    EXPECT_EQ(r.exit_code, 0) << sub;
    EXPECT_NE(r.out.find("Usage"), std::string::npos) << sub;
  }
}

TEST(Cli, BadUsageExitsTwoWithOneLine) {
  for (const char* args : {"", "frobnicate", "kin", "kin fk 1 2 3", "kin fk a b c d e", "score",
                           "score --rule nonsense x.json", "world --seed -x"}) {
    const CliResult r = RunCli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(CountLines(r.err), 1) << args << ": " << r.err;
    EXPECT_TRUE(r.out.empty()) << args;
  }
}

TEST(Cli, KinFkPrintsSpecPose) {
  const CliResult r = RunCli("kin fk -1 0.6 0.3 -0.9 1.0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_NEAR(j["p"][0].get<double>(), 0.144212, 0.5e-6);
  EXPECT_NEAR(j["p"][1].get<double>(), -0.224596, 0.5e-6);
  EXPECT_NEAR(j["p"][2].get<double>(), 0.050004, 0.5e-6);
  // R row-major, columns the frame's axes: at q = 0 the z axis is base x.
  const nlohmann::json j0 = nlohmann::json::parse(RunCli("kin fk 0 0 0 0 0").out);
  EXPECT_NEAR(j0["R"][0][2].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(j0["R"][2][0].get<double>(), 1.0, 1e-15);
  EXPECT_NEAR(j0["R"][1][1].get<double>(), -1.0, 1e-15);
}

TEST(Cli, KinIkRoundTripsFk) {
  const nlohmann::json fk = nlohmann::json::parse(RunCli("kin fk 0.5 0.3 -0.4 0.8 0.2").out);
  std::ostringstream args;
  args.precision(17);
  args << "kin ik";
  for (int i = 0; i < 3; ++i) args << " " << fk["p"][i].get<double>();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) args << " " << fk["R"][r][c].get<double>();
  }
  const CliResult r = RunCli(args.str());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json ik = nlohmann::json::parse(r.out);
  EXPECT_TRUE(ik["exact"].get<bool>());
  bool found = false;
  for (const auto& q : ik["solutions"]) {
    const double d = std::abs(q[0].get<double>() - 0.5) + std::abs(q[1].get<double>() - 0.3) +
                     std::abs(q[2].get<double>() + 0.4) + std::abs(q[3].get<double>() - 0.8) +
                     std::abs(q[4].get<double>() - 0.2);
    found |= d < 1e-9;
  }
  EXPECT_TRUE(found) << r.out;
}

TEST(Cli, KinIkUnreachableAndInexactAndInvalid) {
  CliResult r = RunCli("kin ik 1 0 0 1 0 0 0 1 0 0 0 1");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["solutions"].size(), 0u);
  // Gripper pointing along base y at a point on the x axis: out of the arm's
  // plane, so the orientation is projected.
  r = RunCli("kin ik 0.2 0 0.1 1 0 0 0 0 -1 0 1 0");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out)["exact"].get<bool>());
  r = RunCli("kin ik 0.2 0 0.1 2 0 0 0 1 0 0 0 1");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(CountLines(r.err), 1);
  EXPECT_NE(r.err.find("not a rotation"), std::string::npos) << r.err;
  r = RunCli("kin fk nan 0 0 0 0");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(CountLines(r.err), 1);
}

TEST(Cli, ScoreReadsAFileAndPrintsJson) {
  const std::string path = TempPath("tower.json");
  WriteFile(
      path,
      "{\"units\": \"mm\", \"blocks\": ["
      "{\"name\": \"cube_static2\", \"pose\": [[1,0,0,-100],[0,1,0,-500],[0,0,1,50],[0,0,0,1]]},"
      "{\"name\": \"cube_dynamic1\", \"pose\": "
      "[[1,0,0,-100],[0,1,0,-500],[0,0,1,70],[0,0,0,1]]}]}");
  CliResult r = RunCli("score " + path + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["red"]["score"], 18);
  EXPECT_EQ(j["blue"]["score"], 0);
  EXPECT_EQ(j["winner"], "red");
  EXPECT_TRUE(j["tiebreak"].is_null());
  r = RunCli("score " + path);
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("[RED]: 18  [BLUE]: 0  [WINNER]: Red Team"), std::string::npos) << r.out;
}

TEST(Cli, ScoreBadFilesExitTwoWithOneLine) {
  const std::string path = TempPath("bad.json");
  const std::pair<std::string, std::string> cases[] = {
      {"{\"units\": \"mm\", \"blocks\": [", "not valid JSON"},
      {"", "not valid JSON"},
      {"{\"blocks\": []}", "units: missing"},
      {"{\"units\": \"mm\", \"blocks\": [{\"name\": \"cube_static1\", \"pose\": "
       "[[1,0.5,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]}]}",
       "blocks[0].pose: rotation is not orthonormal"},
      {"{\"units\": \"mm\", \"blocks\": [{\"name\": \"cube_red\", \"pose\": []}]}",
       "blocks[0].name: unknown block"},
  };
  for (const auto& [text, expected] : cases) {
    WriteFile(path, text);
    const CliResult r = RunCli("score " + path);
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
  }
  const CliResult missing = RunCli("score /nonexistent/state.json");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot open"), std::string::npos);
}

TEST(Cli, WorldIsDeterministicAndScoresToZero) {
  const std::string a = TempPath("world_a.json"), b = TempPath("world_b.json");
  ASSERT_EQ(RunCli("world --seed 7 --resting --out " + a).exit_code, 0);
  ASSERT_EQ(RunCli("world --seed 7 --resting --out " + b).exit_code, 0);
  EXPECT_EQ(ReadAll(a), ReadAll(b));
  EXPECT_NE(ReadAll(a).find("cube_dynamic5"), std::string::npos);
  const CliResult r = RunCli("score " + a + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["winner"], "tie");
  const CliResult j = RunCli("world --seed 7 --json --score");
  ASSERT_EQ(j.exit_code, 0);
  EXPECT_EQ(nlohmann::json::parse(j.out)["blocks"].size(), 13u);
}

// The example states in notebooks_data/states (make_examples.py).
TEST(Cli, ScoresTheExampleStates) {
  const std::string dir = std::string(LYNXSTACK_SOURCE_DIR) + "/notebooks_data/states/";
  nlohmann::json j =
      nlohmann::json::parse(RunCli("score --json " + dir + "max_tower_blue.json").out);
  EXPECT_EQ(j["blue"]["score"], 249);
  EXPECT_EQ(j["winner"], "blue");
  j = nlohmann::json::parse(RunCli("score --json " + dir + "two_towers_tie.json").out);
  EXPECT_EQ(j["red"]["score"], 8);
  EXPECT_EQ(j["blue"]["score"], 8);
  EXPECT_EQ(j["winner"], "tie");
  EXPECT_EQ(j["tiebreak"], "tie");
  j = nlohmann::json::parse(
      RunCli("score --json --rule supported " + dir + "max_tower_blue.json").out);
  EXPECT_EQ(j["blue"]["score"], 249);
}

TEST(Cli, SimRunsTheWorldAndPrintsJson) {
  const std::string replay = TempPath("replay.jsonl"), log = TempPath("log.csv");
  const CliResult r = RunCli("sim --seed 2 --duration 0.5 --sensing exact --json --replay " +
                             replay + " --log " + log);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seed"], 2);
  EXPECT_NEAR(j["sim_time_s"].get<double>(), 0.5, 1e-9);
  EXPECT_GT(j["wall_time_s"].get<double>(), 0.0);
  EXPECT_EQ(j["final_state"]["units"], "m");
  EXPECT_EQ(j["final_state"]["blocks"].size(), 13u);
  EXPECT_EQ(j["score"]["winner"], "tie");
  EXPECT_NE(ReadAll(replay).find("lynxstack-replay"), std::string::npos);
  EXPECT_NE(ReadAll(log).find("t,name,x,y,z,qw,qx,qy,qz"), std::string::npos);
  // The JSON's final state is a state file 'score' reads.
  WriteFile(TempPath("sim.json"), r.out);
  EXPECT_EQ(RunCli("score " + TempPath("sim.json")).exit_code, 0);
  // Same seed, same world.
  const CliResult again = RunCli("sim --seed 2 --duration 0.5 --sensing exact --json");
  EXPECT_EQ(nlohmann::json::parse(again.out)["final_state"], j["final_state"]);
}

TEST(Cli, SimBadFlags) {
  for (const char* args : {"sim --sensing fuzzy", "sim --duration -1", "sim --seed x"}) {
    const CliResult r = RunCli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
  }
  const CliResult r = RunCli("sim --duration 0.1 --replay /nonexistent/dir/r.jsonl");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
}

TEST(Cli, CalibrateRecoversTheTruthOfASyntheticLog) {
  const std::string log = TempPath("synth.csv");
  ASSERT_EQ(
      RunCli("synthlog --out " + log + " --omega 0.7 --cx 0.003 --seed 4 --outliers 0.1").exit_code,
      0);
  const CliResult r = RunCli("calibrate --json " + log);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  EXPECT_NEAR(j["omega"].get<double>(), 0.7, 5 * j["omega_std"].get<double>());
  EXPECT_NEAR(j["center"][0].get<double>(), 0.003, 5 * j["center_std"][0].get<double>());
  EXPECT_EQ(j["blocks"].size(), 5u);
  EXPECT_GT(j["outliers"].get<int>(), 0);
  for (const char* key :
       {"omega", "omega_std", "center", "center_std", "blocks", "residual_rms", "status"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  EXPECT_TRUE(j["blocks"][0].contains("radius") && j["blocks"][0].contains("samples"));
  // A fixed centre, in the log's units (metres here).
  const CliResult fixed = RunCli("calibrate --json --fix-center 0.003,0 " + log);
  ASSERT_EQ(fixed.exit_code, 0) << fixed.err;
  const nlohmann::json jf = nlohmann::json::parse(fixed.out);
  EXPECT_EQ(jf["center"][0], 0.003);
  EXPECT_TRUE(jf["center_fixed"].get<bool>());
  const CliResult text = RunCli("calibrate " + log);
  EXPECT_NE(text.out.find("omega"), std::string::npos);
}

TEST(Cli, CalibrateBadLogsSayWhatAndWhere) {
  const std::string path = TempPath("bad_log.csv");
  const std::string header = "t,name,x,y,z,qw,qx,qy,qz\n";
  const std::string row = "0.0,cube_dynamic1,0.06,0,0.06,1,0,0,0\n";
  const std::pair<std::string, std::string> cases[] = {
      {"", ":1: empty log"},
      {"t,name,x,y,z,qw,qx,qy\n" + row, ":1: header: missing column 'qz'"},
      {"t,nmae,x,y,z,qw,qx,qy,qz\n" + row, ":1: header: unknown column 'nmae'"},
      {header + "0.0,cube_dynamic1,abc,0,0.06,1,0,0,0\n", ":2: field 'x': not a number"},
      {header + "0.0,cube_dynamic1,nan,0,0.06,1,0,0,0\n", ":2: field 'x': not finite"},
      {header + "0.0,cube_dynamic1,inf,0,0.06,1,0,0,0\n", ":2: field 'x': not finite"},
      {header + "0.0,cube_dynamic1,0.06,0,0.06,0.9,0,0,0\n",
       ":2: quaternion is not a unit quaternion"},
      {header + row + "-1.0,cube_dynamic1,0.06,0,0.06,1,0,0,0\n", ":3: time goes backwards"},
  };
  for (const auto& [text, expected] : cases) {
    WriteFile(path, text);
    const CliResult r = RunCli("calibrate " + path);
    EXPECT_EQ(r.exit_code, 2) << text;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(path + expected), std::string::npos) << r.err;
  }
  // Duplicated rows: a warning, then the fit.
  const std::string synth = TempPath("dup.csv");
  ASSERT_EQ(RunCli("synthlog --out " + synth + " --duration 5").exit_code, 0);
  std::string text = ReadAll(synth);
  const std::size_t last_line = text.rfind('\n', text.size() - 2);
  text += text.substr(last_line + 1);
  WriteFile(synth, text);
  CliResult r = RunCli("calibrate " + synth);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("duplicate of line"), std::string::npos) << r.err;
  // Too few samples; an arc too short to identify the rate: exit 1 with the
  // reason.
  ASSERT_EQ(RunCli("synthlog --out " + synth + " --duration 0.1").exit_code, 0);
  r = RunCli("calibrate " + synth);
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(CountLines(r.err), 1) << r.err;
  // A log drawn with `synth_args` under 3 mm and 5 degrees of noise, fitted
  // with those sigmas: refused on one line naming `status`.
  const auto refused_as = [&](const std::string& synth_args, const std::string& status) {
    ASSERT_EQ(RunCli("synthlog --out " + synth + " " + synth_args +
                     " --rate 40 --sigma-pos 0.003 --sigma-yaw-deg 5")
                  .exit_code,
              0);
    const CliResult refused = RunCli("calibrate --sigma-pos 0.003 --sigma-yaw-deg 5 " + synth);
    EXPECT_EQ(refused.exit_code, 1) << synth_args;
    EXPECT_EQ(CountLines(refused.err), 1) << refused.err;
    EXPECT_NE(refused.err.find(status), std::string::npos) << refused.err;
  };
  // 0.27 rad of arc in 0.4 s: the blocks move, but the rate's deviation is
  // 0.1 rad/s.
  refused_as("--duration 0.4 --omega 0.6", "not_identifiable");
  // At 0.02 rad/s they travel 1 mm, which the noise hides (3 mm spreads a
  // still block by 13 mm; 6 sigmas are needed): no block moves.
  refused_as("--duration 0.5 --omega 0.02", "no_moving_blocks");
  EXPECT_EQ(RunCli("calibrate --fix-center 1 " + synth).exit_code, 2);
  EXPECT_EQ(RunCli("calibrate /nonexistent/log.csv").exit_code, 2);
}

TEST(Cli, BenchOcpPrintsEverySolver) {
  const CliResult r = RunCli("bench ocp --problems 4 --seed 3 --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["problems"], 4);
  for (const char* solver : {"ipopt", "slsqp"}) {
    for (const char* key : {"success_rate", "cold_ms", "iterations"}) {
      EXPECT_TRUE(j[solver].contains(key)) << solver << " " << key;
    }
    EXPECT_TRUE(j[solver]["cold_ms"].contains("p99"));
  }
  EXPECT_TRUE(j["ipopt"].contains("warm_ms"));
  EXPECT_EQ(j["hessian"], "forward");
  EXPECT_EQ(j["point_to_point"]["problems"], 4);
  for (const char* solver : {"ipopt", "closed_form_first", "slsqp"}) {
    EXPECT_TRUE(j["point_to_point"][solver]["cold_ms"].contains("median")) << solver;
    EXPECT_TRUE(j["point_to_point"][solver]["duration_s"].contains("median")) << solver;
    EXPECT_TRUE(j["point_to_point"][solver].contains("least_clearance_m")) << solver;
  }
  // Ipopt alone never takes the closed form, the default does; the closed
  // form is a point of the NLP, so its objective is no better than Ipopt's
  // optimum.
  const auto& p2p = j["point_to_point"];
  EXPECT_EQ(p2p["ipopt"]["closed_form"], 0);
  EXPECT_GE(p2p["closed_form_first"]["closed_form"].get<int>(), 1);
  EXPECT_GE(p2p["objective_ratio"]["median"].get<double>(), 1.0 - 1e-6);
  EXPECT_TRUE(p2p["duration_ratio"].contains("median"));
  // The other arm's: the same problems, each planner alone and with it.
  const auto& other = j["other_arm"];
  EXPECT_EQ(other["problems"], 4);
  EXPECT_EQ(other["capsules_per_step"], 12);
  EXPECT_EQ(other["steps"], 31);
  EXPECT_EQ(other["no_other_arm"], 0);
  for (const char* planner : {"interception", "point_to_point"}) {
    const auto& s = other[planner];
    EXPECT_LE(s["attempted"].get<int>(), 4) << planner;
    EXPECT_LE(s["solved_alone"].get<int>(), s["attempted"].get<int>()) << planner;
    EXPECT_LE(s["solved_with"].get<int>() + s["blocked"].get<int>(), s["attempted"].get<int>())
        << planner;
    EXPECT_TRUE(s["ratio"].contains("median")) << planner;
  }
  EXPECT_EQ(RunCli("bench ocp --problems 0").exit_code, 2);
  EXPECT_EQ(RunCli("bench ocp --problems 2 --hessian newton").exit_code, 2);
}

TEST(Cli, MatchPlaysAndPrintsTheScoreboardAndStatistics) {
  const std::string replay = TempPath("match.jsonl");
  const CliResult r =
      RunCli("match --seed 4 --duration 12 --sensing exact --json --replay " + replay);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["seed"], 4);
  EXPECT_EQ(j["duration_s"], 12.0);
  EXPECT_EQ(j["sensing"], "exact");
  for (const char* team : {"red", "blue"}) {
    for (const char* key :
         {"policy", "score", "picks_attempted", "picks_succeeded", "interceptions_attempted",
          "interceptions_closed", "interceptions_succeeded", "drops", "blocks"}) {
      EXPECT_TRUE(j[team].contains(key)) << team << "." << key;
    }
  }
  EXPECT_EQ(j["red"]["policy"], "optimal");
  EXPECT_EQ(j["blue"]["policy"], "seed");
  // Twelve seconds is enough for both to score.
  EXPECT_GT(j["red"]["score"].get<int>(), 0);
  EXPECT_GT(j["blue"]["score"].get<int>(), 0);
  int sum = 0;
  for (const auto& b : j["red"]["blocks"]) sum += b["points"].get<int>();
  EXPECT_EQ(sum, j["red"]["score"].get<int>());
  EXPECT_TRUE(j["winner"] == "red" || j["winner"] == "blue" || j["winner"] == "tie");
  EXPECT_GT(j["wall_time_s"].get<double>(), 0.0);
  EXPECT_NE(ReadAll(replay).find("lynxstack-replay"), std::string::npos);
  // The text scoreboard names the winner and each team's statistics.
  const CliResult text = RunCli("match --seed 4 --duration 2 --red none --blue none");
  ASSERT_EQ(text.exit_code, 0) << text.err;
  EXPECT_NE(text.out.find("[[ FINAL SCORES ]]"), std::string::npos);
  EXPECT_NE(text.out.find("red  (none): picks 0/0"), std::string::npos) << text.out;
}

// --verbose lists each skill on a line of its own, its failure whole: a
// failure longer than the line's buffer (200 characters) ran on into the
// next skill's line, without its newline. Seed 303 against the swinger:
// at 14.76 s two interceptions fail at once, each with a reason of more
// than 150 characters.
TEST(Cli, MatchVerboseListsEverySkillOnALineOfItsOwn) {
  const CliResult r =
      RunCli("match --seed 303 --red optimal-forecast --blue swinger --duration 15 --verbose");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::istringstream in(r.out);
  std::string l;
  bool in_skills = false;
  int skills = 0;
  std::size_t longest = 0;
  while (std::getline(in, l)) {
    if (l == "red skills:" || l == "blue skills:") {
      in_skills = true;
      continue;
    }
    if (!in_skills || l.empty()) continue;
    double t0 = 0.0, t1 = 0.0;
    ASSERT_EQ(std::sscanf(l.c_str(), " %lf- %lf", &t0, &t1), 2) << l;
    EXPECT_LE(t0, t1) << l;
    // One time range a line: none of another skill's after it.
    EXPECT_EQ(l.find("- ", l.find("- ") + 2), std::string::npos) << l;
    const bool ok = l.size() >= 2 && l.compare(l.size() - 2, 2, "ok") == 0;
    EXPECT_TRUE(ok || l.find("FAILED: ") != std::string::npos) << l;
    longest = std::max(longest, l.size());
    ++skills;
  }
  EXPECT_GT(skills, 5);
  EXPECT_GT(longest, 200u);
}

TEST(Cli, MatchBadFlags) {
  for (const char* args :
       {"match --red fast", "match --duration 0", "match --sensing fuzzy", "match --seed -3x"}) {
    const CliResult r = RunCli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
  }
}

TEST(Cli, MatchBadScriptFlagsAreNamed) {
  const std::pair<std::string, std::string> cases[] = {
      {"match --red script:/nonexistent/final.py", "match: --red: script: cannot read"},
      {"match --blue script:", "match: --blue: script: names no file"},
      {"match --red script:/tmp", "cannot read '/tmp'"},
      {"match --red bogus",
       "'bogus' is not optimal, seed, none, sweeper, rammer, parker, swinger, hoverer or "
       "script:PATH"},
      {"match --red script:/etc/hostname --python /nonexistent/python3",
       "--python: no executable '/nonexistent/python3'"},
      {"match --clock fast", "--clock"},
      {"match --script-timeout 0", "--script-timeout"},
  };
  for (const auto& [args, message] : cases) {
    const CliResult r = RunCli(args);
    EXPECT_EQ(r.exit_code, 2) << args;
    EXPECT_EQ(CountLines(r.err), 1) << args << ": " << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << args << ": " << r.err;
  }
}

TEST(Cli, CannotWriteOutputIsARuntimeFailure) {
  const CliResult r = RunCli("world --out /nonexistent/dir/w.json");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(CountLines(r.err), 1);
}

}  // namespace
}  // namespace lynxstack
