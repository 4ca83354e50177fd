// The state file reader (`lynxstack score`, and whatever reads a final
// state) and the referee behind it. The reader throws StateFileError or
// gives course blocks, each named once, with finite poses and proper
// rotations; the referee then scores them without throwing.

#include <cmath>
#include <set>

#include "fuzz_check.h"
#include "lynxstack/core/referee.h"
#include "lynxstack/core/state_file.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace lynxstack;
  using fuzz::Check;
  std::vector<BlockState> blocks;
  try {
    blocks = ParseStateJson(fuzz::Text(data, size), "fuzz.json");
  } catch (const StateFileError&) {
    return 0;
  }
  std::set<std::string> names;
  for (const BlockState& b : blocks) {
    Check(ParseBlockName(b.name).has_value(), "not a course block's name");
    Check(names.insert(b.name).second, "a block named twice");
    Check(b.X_WB.matrix().allFinite(), "a non-finite pose");
    const Eigen::Matrix3d R = b.X_WB.linear();
    Check((R.transpose() * R - Eigen::Matrix3d::Identity()).norm() < 1e-9, "not a rotation");
    Check(R.determinant() > 0.0, "a reflection");
  }
  for (const ScoringRule rule : {ScoringRule::kCode, ScoringRule::kSupported}) {
    RefereeOptions options;
    options.rule = rule;
    const MatchScore score = ScoreMatch(blocks, options);
    Check(score.blocks.size() == blocks.size(), "the referee lost a block");
  }
  return 0;
}
