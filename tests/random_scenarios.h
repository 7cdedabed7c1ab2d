// Seeded random scenarios that are feasible by construction (issue 11, item 4): stack profiles,
// masses, rope lengths, rest depths, limits, containers and lifts across the lab scale (the
// paper's 1 m, 1 kg) and the real scale (the presets' 50 m, 50 t), in both directions. Used by
// the tests and by the random-scenario study (bench/random_study.py, README "Robustness
// checks").
#pragma once

#include <cstdint>
#include <string>

#include "stsopt/scenario.h"

namespace stsopt::testing {

enum class RandomScale { kAny, kLab, kReal };

// The same seed gives the same scenario on every platform (our own draws from std::mt19937_64,
// whose sequence the standard fixes). Feasible by construction:
// - every stack leaves a corridor of at least 5 % of the rail height below limits.min_depth
//   plus the clearance, and the forces exceed what gravity needs (hoist above m2 g, the trolley
//   force both ways);
// - each rest point has a landing zone, 12 % of the travel plus half the container, where no
//   stack is higher than the one it rests on, so the time phase's window and the first grid
//   interval clear their stacks; where it rests on a stack top at the real scale, a start.lift
//   or end.lower of more than the clearance lifts it clear first;
// - real-scale scenarios get an `objective` block (a typical move's time and energy), so that
//   alpha means the same there as at the lab scale.
// alpha is 0.5; the study sets its own.
Scenario RandomScenario(std::uint64_t seed, RandomScale scale = RandomScale::kAny);

// "random-lab-<seed>" or "random-real-<seed>": RandomScenario(seed).name.
std::string RandomScenarioName(std::uint64_t seed, bool real_scale);

}  // namespace stsopt::testing
