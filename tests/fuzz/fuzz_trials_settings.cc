// settings.json, the one configuration file lynxstack reads (`trials merge`
// checks shards against it): false with "FILE: what", or settings inside
// their documented ranges.

#include "fuzz_check.h"
#include "lynxstack/trials/shard_settings.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lynxstack;
  using fuzz::Check;
  trials::ShardSettings s;
  std::string why;
  if (!trials::ParseShardSettings(fuzz::Text(data, size), "settings.json", &s, &why)) {
    Check(why.rfind("settings.json: ", 0) == 0, "a reason that does not name the file");
    return 0;
  }
  Check(s.trials >= 1 && s.trials <= 1000000, "trials out of range");
  Check(1 <= s.shard && s.shard <= s.shards, "shard out of range");
  Check(0 <= s.range_begin && s.range_begin <= s.range_end && s.range_end <= s.trials,
        "range out of range");
  Check(!s.batch.contains("shard") && !s.batch.contains("range"), "shard fields in the batch");
  return 0;
}
