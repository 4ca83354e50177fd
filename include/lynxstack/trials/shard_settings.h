#pragma once

// settings.json of a batch's directory (what `lynxstack trials` ran, written
// beside trials.csv), as `trials merge` reads it back to check that the
// shards it joins come from one batch.
//   {"lynxstack": "...", "test": "match", "trials": 50, "first_seed": 1,
//    "policy": "optimal", "opponent": "seed", "sensing": "default",
//    "intercept_time_s": 20, "time_limit_s": 300, "shard": [1, 2],
//    "range": [0, 25], ...}

#include <nlohmann/json.hpp>
#include <string>

namespace lynxstack::trials {

struct ShardSettings {
  // Everything but "shard" and "range": what every shard of a batch shares.
  nlohmann::ordered_json batch;
  std::string test;
  int trials = 0;
  int shard = 1, shards = 1;           // K of N
  int range_begin = 0, range_end = 0;  // the trials it holds, [begin, end)
};

// Parses and checks the text of a settings.json: every field above present
// with its type ("test" a preset's name, "trials" in [1, 1000000], the shard
// 1 <= K <= N, the range inside [0, trials]). False with "SOURCE: what" in
// *why otherwise; never throws.
bool ParseShardSettings(const std::string& text, const std::string& source, ShardSettings* settings,
                        std::string* why);

}  // namespace lynxstack::trials
