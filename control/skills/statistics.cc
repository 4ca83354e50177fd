#include "lynxstack/control/skills/statistics.h"

namespace lynxstack::control {

void RecordSolve(PolicyStatistics& stats, const std::string& kind, double ms, bool ok) {
  stats.planner_solve_ms.push_back(ms);
  SolveStatistics& k = stats.solves_by_kind[kind];
  k.ms.push_back(ms);
  if (!ok) {
    ++stats.planner_failures;
    ++k.failures;
  }
}

}  // namespace lynxstack::control
