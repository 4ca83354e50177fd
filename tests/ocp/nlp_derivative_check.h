#pragma once

// A trajectory NLP's exact derivatives against central differences, shared
// by the NLPs' tests.

#include <cstdint>

#include "trajectory_nlp.h"

namespace lynxstack::test {

// At `points` seeded points (the 20 state variables in [-0.8, 0.8], T in
// [t_lo, t_hi]): entries outside the declared Jacobian structure are exactly
// zero, and the objective's gradient and every Jacobian entry match central
// differences (h = 1e-6; the functions are smooth with O(1) curvature in
// these units, so truncation is ~1e-12 and rounding ~1e-10: tolerance 1e-6
// relative to the entry's scale).
void ExpectExactDerivatives(const ocp::internal::TrajectoryNlp& nlp, std::uint64_t seed, int points,
                            double t_lo, double t_hi);

}  // namespace lynxstack::test
