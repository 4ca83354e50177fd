// settings.json as trials merge reads it back: every field checked, each
// problem named with the file.
#include "lynxstack/trials/shard_settings.h"

#include <gtest/gtest.h>

#include <string>

namespace lynxstack::trials {
namespace {

const char* kGood = R"({"lynxstack": "0.1.0", "test": "match", "trials": 50, "first_seed": 2001,
  "policy": "optimal", "opponent": "seed", "sensing": "default", "fault": "none",
  "intercept_time_s": 20.0, "time_limit_s": 300.0, "shard": [2, 3], "range": [17, 34]})";

std::string With(const std::string& key, const std::string& value) {
  nlohmann::ordered_json j = nlohmann::ordered_json::parse(kGood);
  if (value.empty()) {
    j.erase(key);
  } else {
    j[key] = nlohmann::ordered_json::parse(value);
  }
  return j.dump();
}

TEST(ShardSettings, ReadsWhatTrialsWrites) {
  ShardSettings s;
  std::string why;
  ASSERT_TRUE(ParseShardSettings(kGood, "a/settings.json", &s, &why)) << why;
  EXPECT_EQ(s.test, "match");
  EXPECT_EQ(s.trials, 50);
  EXPECT_EQ(s.shard, 2);
  EXPECT_EQ(s.shards, 3);
  EXPECT_EQ(s.range_begin, 17);
  EXPECT_EQ(s.range_end, 34);
  EXPECT_FALSE(s.batch.contains("shard"));
  EXPECT_FALSE(s.batch.contains("range"));
  EXPECT_EQ(s.batch["fault"], "none");
}

TEST(ShardSettings, EachBadFieldIsNamed) {
  const std::pair<std::string, std::string> cases[] = {
      {"test", ""},     {"test", "\"marathon\""},     {"trials", "\"50\""},
      {"trials", "-1"}, {"trials", "2000000"},        {"first_seed", "-3"},
      {"policy", "7"},  {"time_limit_s", "\"long\""}, {"shard", "[3, 2]"},
      {"shard", "[1]"}, {"range", "[10, 60]"},        {"range", "[5, 4]"}};
  for (const auto& [key, value] : cases) {
    ShardSettings s;
    std::string why;
    EXPECT_FALSE(ParseShardSettings(With(key, value), "a/settings.json", &s, &why))
        << key << " = " << value;
    EXPECT_EQ(why.rfind("a/settings.json: ", 0), 0u) << why;
    EXPECT_NE(why.find(key), std::string::npos) << key << ": " << why;
  }
  ShardSettings s;
  std::string why;
  EXPECT_FALSE(ParseShardSettings("{\"test\": ", "b.json", &s, &why));
  EXPECT_EQ(why, "b.json: not JSON");
  EXPECT_FALSE(ParseShardSettings("[1, 2]", "b.json", &s, &why));
  EXPECT_EQ(why, "b.json: not a JSON object");
}

}  // namespace
}  // namespace lynxstack::trials
