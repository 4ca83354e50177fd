#pragma once

// The course referee (docs/COURSE.md, "The match and the referee"; the course's
// referee.py), scoring a final world state.
//
// For each block: Value V = 1 (static) or 3 (dynamic); Altitude =
// 10 * round((z - 40) / 10) with z the centre height in mm and round half
// away from zero; SideBonus S = 1 if the block's +z axis has a world-z
// component > 0.9; Points = V (1 + Altitude / 10 + S). A block scores for blue
// if its centre is strictly inside x in (50, 150), y in (450, 550), z > 40
// (mm), for red inside x in (-150, -50), y in (-550, -450), z > 40.
// The winner has the higher score; ties are broken by the higher maximum
// altitude, then more dynamic blocks, then the larger sum of side bonuses.
//
// Rule kCode scores exactly as the code did. Rule kSupported adds the
// handout's rule, which the code never checked: a block must also be
// supported by the goal platform, resting on it or on a supported block.

#include <optional>
#include <string>
#include <vector>

#include "lynxstack/core/course_world.h"

namespace lynxstack {

enum class ScoringRule { kCode, kSupported };

struct RefereeOptions {
  ScoringRule rule = ScoringRule::kCode;
  // kSupported: a block rests on a surface when its lowest corner is within
  // this height of that surface (the top of the plate, or the highest corner
  // of the block under it), and on a block only when their centres are less
  // than one edge apart horizontally (their footprints overlap).
  double support_gap_tolerance_m = 0.003;
};

struct BlockScore {
  std::string name;
  BlockKind kind = BlockKind::kStatic;
  int value = 0;                   // V
  int altitude_mm = 0;             // 10 * round((z - 40) / 10)
  int side_bonus = 0;              // S
  int points = 0;                  // V (1 + Altitude / 10 + S)
  std::optional<Team> scored_for;  // the goal box the centre is in (and, under
                                   // kSupported, only if supported)
  bool in_goal_box = false;
  bool supported = false;  // computed under kSupported only
};

struct TeamScore {
  int score = 0;
  int max_altitude_mm = 0;  // 0 with no block, as the course's code
  int num_dynamic = 0;
  int side_bonus_sum = 0;
  int num_blocks = 0;
};

enum class Winner { kRed, kBlue, kTie };

// What decided the match: the score, one of the tie-breaks in order, or
// nothing (a strict tie).
enum class DecidedBy { kScore, kMaxAltitude, kNumDynamic, kSideBonusSum, kTie };

const char* ToString(Winner winner);
const char* ToString(DecidedBy decided_by);
const char* ToString(ScoringRule rule);

struct MatchScore {
  ScoringRule rule = ScoringRule::kCode;
  std::vector<BlockScore> blocks;  // in the input's order
  TeamScore red;
  TeamScore blue;
  Winner winner = Winner::kTie;
  DecidedBy decided_by = DecidedBy::kTie;

  const TeamScore& team(Team t) const { return t == Team::kRed ? red : blue; }
};

// Whether a block's centre (world frame, mm) is in `team`'s goal box, as the
// course's referee tested it: over the goal plate's footprint, above 40 mm.
bool InGoalBox(Team team, const Eigen::Vector3d& p_mm);

// The points one block would score if it were in a goal box (Points above).
BlockScore ScoreBlock(const BlockState& block);

// Scores a final state. Block names must be course names (ParseBlockName);
// throws std::invalid_argument otherwise, or on a repeated name.
MatchScore ScoreMatch(const std::vector<BlockState>& blocks, const RefereeOptions& options = {});

}  // namespace lynxstack
