// lynxstack replay: a match's replay carries what the page's overlays need,
// the page is self-contained, and bad replays are named by file and line.

#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_run.h"

namespace lynxstack {
namespace {

TEST(ReplayCli, AMatchReplayCarriesBeliefsAndSkillsAndBecomesOnePage) {
  const std::string replay = TempPath("match.jsonl"), page = TempPath("page.html");
  ASSERT_EQ(RunCli("match --seed 2 --duration 12 --replay " + replay).exit_code, 0);
  std::istringstream in(ReadAll(replay));
  std::string line;
  int frames = 0, with_rate = 0, with_grasp = 0, skills = 0;
  while (std::getline(in, line)) {
    const nlohmann::json j = nlohmann::json::parse(line);
    if (j.contains("poses")) {
      ++frames;
      if (j.contains("belief") && j["belief"].contains("red")) {
        const nlohmann::json& b = j["belief"]["red"];
        with_rate += b.contains("omega");
        if (b.contains("grasp")) {
          ++with_grasp;
          // On or above the turntable: within its radius of the centre.
          EXPECT_LT(std::hypot(b["grasp"][0].get<double>(), b["grasp"][1].get<double>()), 0.1);
        }
      }
    }
    if (j.contains("skills")) {
      ++skills;
      EXPECT_FALSE(j["skills"]["list"].empty());
    }
  }
  EXPECT_EQ(frames, 601);     // 12 s at 50 Hz and the start
  EXPECT_GT(with_rate, 400);  // the optimal policy's tracker, after its first second
  EXPECT_GT(with_grasp, 10);  // while an interception plan is followed
  EXPECT_EQ(skills, 2);
  const CliResult r = RunCli("replay " + replay + " --html " + page);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string html = ReadAll(page);
  EXPECT_LT(html.size(), ReadAll(replay).size() / 2);
  // Self-contained: no script or style is loaded from elsewhere (the
  // browser test opens it with every host unresolvable).
  for (const std::string needle : {"<script src", "<link", "@import"}) {
    EXPECT_EQ(html.find(needle), std::string::npos) << needle;
  }
  EXPECT_NE(html.find("THREE"), std::string::npos);
}

TEST(ReplayCli, BadReplaysAreNamedByFileAndLine) {
  const std::string good = TempPath("good.jsonl"), bad = TempPath("bad.jsonl"),
                    page = TempPath("bad.html");
  ASSERT_EQ(RunCli("sim --seed 1 --duration 0.1 --replay " + good).exit_code, 0);
  std::istringstream in(ReadAll(good));
  std::string header, frame;
  std::getline(in, header);
  std::getline(in, frame);
  const std::pair<std::string, std::string> cases[] = {
      {"{\"format\": \"other\"}\n", ":1: not a lynxstack replay"},
      {header + "\n" + frame + "\n{\"t\": 1, \"poses\": []}\n", ":3: poses: 0 poses for 29 bodies"},
      {header + "\n" + frame + "\nnot json\n", ":3: not JSON"},
      {header + "\n{\"t\": 0.02, \"poses\": 1}\n", ":2: poses"},
      {header + "\n", ": no frames"},
      {header + "\n{\"mystery\": 1}\n", ":2: neither a frame"},
      // Fields of the wrong type: an escaping nlohmann exception before.
      {"{\"format\": \"lynxstack-replay\", \"version\": \"2\"}\n", ":1: version \"2\""},
      // A number no int holds: undefined behaviour before (the fuzzer).
      {"{\"format\": \"lynxstack-replay\", \"version\": 8.8e52}\n", ":1: version 8.8e+52"},
      {header.substr(0, header.size() - 1) + ", \"seed\": 1e60}\n" + frame + "\n",
       ":1: seed: not an integer"},
      {header + "\n{\"skills\": {\"team\": \"red\", \"list\": [1]}}\n",
       ":2: a field of the wrong type"},
      {header + "\n{\"skills\": {\"team\": 3}}\n", ":2: a field of the wrong type"},
  };
  for (const auto& [text, message] : cases) {
    WriteFile(bad, text);
    const CliResult r = RunCli("replay " + bad + " --html " + page);
    EXPECT_EQ(r.exit_code, 2) << message;
    EXPECT_EQ(CountLines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find(bad + message), std::string::npos) << r.err;
  }
  const CliResult missing = RunCli("replay " + TempPath("none.jsonl") + " --html " + page);
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("cannot be read"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace lynxstack
