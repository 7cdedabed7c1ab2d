// The rate target's search over alpha (README, "The rate target"): which alpha to solve next,
// and which solved alpha is the cheapest that meets the target.
#pragma once

#include <optional>
#include <vector>

#include "stsopt/plan.h"

namespace stsopt::bay {

// Bisection stops once the bracket is narrower than this: nearer alphas differ by less than the
// solver's own tolerance moves a leg.
inline constexpr double kMinTargetBracket = 1e-3;

// The midpoint of the two adjacent solved alphas (ascending in `totals`, every leg converged in
// both) where the rate first reaches the target: the lower short of it, the upper at or above.
// None when no such pair exists (every alpha meets the target, or none does) or the pair is
// closer than kMinTargetBracket. The midpoint is snapped to ShortAlphaInside.
std::optional<double> NextTargetAlpha(const std::vector<PlanTotals>& totals, double target);

// The decimal with the fewest digits (at most 6) in the middle half of (lower, upper), as the
// double that reads back from it: plan.json and summary.md then spell the alpha that was solved
// as 0.65, not 0.6499999999999999. The midpoint itself when no such decimal exists.
double ShortAlphaInside(double lower, double upper);

// Among the complete alphas whose moves per hour reach the target, the one with the least total
// energy (ties: the lower alpha); met is false when there is none.
TargetChoice ChooseTarget(const std::vector<PlanTotals>& totals, double target);

}  // namespace stsopt::bay
