#pragma once

#include <ostream>

#include "lynxstack/core/referee.h"

namespace lynxstack::app {

// The course referee's verbose report: one line per scoring block, then the
// totals, the winner and, after a tied score, the tie-break that decided.
void PrintScoreReport(const MatchScore& match, std::ostream& out);

}  // namespace lynxstack::app
