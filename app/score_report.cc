#include "score_report.h"

#include <cstdio>

namespace lynxstack::app {

// The course referee's verbose report, one line per scoring block, then the
// totals, the winner and what decided it.
void PrintScoreReport(const MatchScore& match, std::ostream& out) {
  for (const Team team : {Team::kRed, Team::kBlue}) {
    for (const BlockScore& b : match.blocks) {
      if (b.scored_for != team) continue;
      char line[160];
      std::snprintf(line, sizeof line,
                    "[%s] %-14s %-9s Value=%d Altitude=%3d SideBonus=%d -> Points=%d\n",
                    team == Team::kRed ? "RED " : "BLUE", b.name.c_str(),
                    b.kind == BlockKind::kDynamic ? "(Dynamic)" : "(Static)", b.value,
                    b.altitude_mm, b.side_bonus, b.points);
      out << line;
    }
  }
  for (const BlockScore& b : match.blocks) {
    if (b.in_goal_box && !b.scored_for) {
      out << "[----] " << b.name << " is in a goal box but not supported by the goal: no points\n";
    }
  }
  const char* winner = match.winner == Winner::kRed    ? "Red Team"
                       : match.winner == Winner::kBlue ? "Blue Team"
                                                       : "Tie";
  out << "\n[[ FINAL SCORES ]] (rule: " << ToString(match.rule) << ")\n\n"
      << "[RED]: " << match.red.score << "  [BLUE]: " << match.blue.score
      << "  [WINNER]: " << winner << "\n";
  if (match.decided_by != DecidedBy::kScore) {
    out << "scores tied; decided by: " << ToString(match.decided_by) << " (red "
        << "max_altitude=" << match.red.max_altitude_mm << " num_dynamic=" << match.red.num_dynamic
        << " side_bonus_sum=" << match.red.side_bonus_sum
        << "; blue max_altitude=" << match.blue.max_altitude_mm
        << " num_dynamic=" << match.blue.num_dynamic
        << " side_bonus_sum=" << match.blue.side_bonus_sum << ")\n";
  }
}

}  // namespace lynxstack::app
