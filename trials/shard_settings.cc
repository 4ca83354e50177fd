#include "lynxstack/trials/shard_settings.h"

#include "lynxstack/trials/trial_settings.h"

namespace lynxstack::trials {
namespace {

using json = nlohmann::ordered_json;

bool IntIn(const json& j, long long lo, long long hi, int* out) {
  if (!j.is_number_integer()) return false;
  const long long v = j.get<long long>();
  if (v < lo || v > hi) return false;
  *out = int(v);
  return true;
}

bool IntPair(const json& j, long long lo, long long hi, int* a, int* b) {
  return j.is_array() && j.size() == 2 && IntIn(j[0], lo, hi, a) && IntIn(j[1], lo, hi, b);
}

}  // namespace

bool ParseShardSettings(const std::string& text, const std::string& source, ShardSettings* settings,
                        std::string* why) {
  const auto fail = [&](const std::string& what) {
    *why = source + ": " + what;
    return false;
  };
  json s = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (s.is_discarded()) return fail("not JSON");
  if (!s.is_object()) return fail("not a JSON object");
  for (const char* key : {"test", "trials", "first_seed", "policy", "opponent", "sensing",
                          "intercept_time_s", "time_limit_s", "shard", "range"}) {
    if (!s.contains(key)) return fail(std::string("no field '") + key + "'");
  }
  for (const char* key : {"test", "policy", "opponent", "sensing"}) {
    if (!s[key].is_string()) return fail(std::string(key) + ": not a string");
  }
  for (const char* key : {"intercept_time_s", "time_limit_s"}) {
    if (!s[key].is_number()) return fail(std::string(key) + ": not a number");
  }
  if (!s["first_seed"].is_number_unsigned()) return fail("first_seed: not an unsigned integer");
  ShardSettings out;
  out.test = s["test"].get<std::string>();
  TrialTest test;
  if (!ParseTrialTest(out.test, &test)) return fail("test: not a preset: '" + out.test + "'");
  if (!IntIn(s["trials"], 1, 1000000, &out.trials)) {
    return fail("trials: not an integer in [1, 1000000]");
  }
  if (!IntPair(s["shard"], 1, 1000000, &out.shard, &out.shards) || out.shard > out.shards) {
    return fail("shard: not [K, N] with 1 <= K <= N");
  }
  if (!IntPair(s["range"], 0, out.trials, &out.range_begin, &out.range_end) ||
      out.range_begin > out.range_end) {
    return fail("range: not [begin, end] with 0 <= begin <= end <= trials");
  }
  s.erase("shard");
  s.erase("range");
  out.batch = std::move(s);
  *settings = std::move(out);
  return true;
}

}  // namespace lynxstack::trials
