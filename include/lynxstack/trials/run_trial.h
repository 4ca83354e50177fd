#pragma once

// Plays one trial in this process (lynxstack trials runs each in a worker
// of its own: worker_pool.h).

#include "lynxstack/trials/trial_row.h"
#include "lynxstack/trials/trial_settings.h"

namespace lynxstack::trials {

// Trial `index` of the batch (seed first_seed + index). Throws
// std::invalid_argument for invalid settings.
TrialRow RunTrial(const TrialSettings& settings, int index);

// A row for a trial that did not end with one of its own (timed out,
// crashed, failed): its index, seed and setting, the status and why.
TrialRow UnfinishedRow(const TrialSettings& settings, int index, TrialStatus status,
                       const std::string& why, double wall_time_s);

// The trials [begin, end) of shard k of n (0-based k): contiguous slices
// of the batch, the first ones a trial longer when n does not divide it.
struct ShardRange {
  int begin = 0, end = 0;
};
ShardRange Shard(int trials, int k, int n);

}  // namespace lynxstack::trials
