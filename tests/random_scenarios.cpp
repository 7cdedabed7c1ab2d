#include "random_scenarios.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace stsopt::testing {
namespace {

// Our own draws on top of mt19937_64: the standard fixes the engine's sequence but not the
// distributions', so std::uniform_real_distribution could give another scenario elsewhere.
class Draws {
 public:
  explicit Draws(std::uint64_t seed) : engine_(seed) {}
  double Uniform(double low, double high) {
    return low + (high - low) * static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  bool Chance(double probability) { return Uniform(0.0, 1.0) < probability; }
  int Integer(int low, int high) {  // [low, high]
    return low + static_cast<int>(engine_() % static_cast<std::uint64_t>(high - low + 1));
  }

 private:
  std::mt19937_64 engine_;
};

// The ranges of one scale. Lab: around the paper (0.75 m rail, 1 m travel, 0.6 kg on 1.2 kg).
// Real: around the presets and tests/data/real40t.json (40-55 m rail, 50 t, ISO boxes).
struct ScaleRanges {
  double rail_low, rail_high, travel_low, travel_high, offset;
  double trolley_mass_low, trolley_mass_high, payload_mass_low, payload_mass_high;
  double trolley_acceleration_low, trolley_acceleration_high;  // [m/s^2] F_T max / (m1 + m2)
  double hoist_acceleration_low, hoist_acceleration_high;      // [m/s^2] F_H max / m2 - g
  double clearance_chance, clearance_high;
  double container_chance;
  int max_middle_stacks;
  double trolley_speed_low, trolley_speed_high, hoist_speed_low, hoist_speed_high;
  double speed_limit_chance, lift_chance;
};

constexpr ScaleRanges kLab{0.6,  1.0, 0.5, 1.5, 0.5, 0.8,  2.0,  0.3,  1.0, 0.3, 1.5, 1.0, 5.0,
                           0.5, 0.02, 0.3, 6,   0.4, 1.0, 0.3, 1.0, 0.25, 0.1};
constexpr ScaleRanges kReal{35.0, 55.0, 25.0, 70.0, 20.0, 25e3, 45e3, 15e3, 65e3, 0.4, 1.0,
                            0.4,  1.0,  0.7,  1.0,  0.8,  14,   2.5,  4.5,  1.0,  2.0, 0.5,
                            0.3};
constexpr double kGravity = 9.81;
constexpr double kIsoWidth = 2.438, kIsoHeight = 2.591;  // ISO 668
// The zone around a rest point where no stack is higher than the one it rests on: more than
// the time phase's window (the least grid intervals over 5 % of the travel: 6.7 % on N 30) and
// more than the first interval of any grid stsopt builds by default.
constexpr double kLandingShare = 0.12;

// One end of the move, in the frame where it runs from 0 to L: the stack it rests on.
struct Landing {
  double height = 0.0;  // 0: the ground
  double width = 0.0;   // of the landing stack, or of the bare zone
};

// The deepest rest depth over a top `height` above the ground, rounded so that both checks of
// a rest point hold: depth <= h - height and h - depth >= height (the footprint's).
double DepthOver(double rail_height, double height) {
  double depth = rail_height - height;
  while (rail_height - depth < height) depth = std::nextafter(depth, 0.0);
  return depth;
}

void DrawRestPoint(Draws& draws, const Scenario& scenario, const Landing& landing,
                   bool may_lift, RestPoint* point) {
  const double h = scenario.rail_height, min_depth = scenario.limits.min_depth;
  // Deepest the horizontal move may begin: the clearance above the landing stack.
  const double deepest =
      DepthOver(h, landing.height + (landing.height > 0.0 ? scenario.limits.clearance : 0.0));
  if (may_lift && landing.height > 0.0) {
    // Set down on the stack top, with a lift of more than the clearance first.
    point->depth = DepthOver(h, landing.height);
    const double extra = draws.Uniform(0.2, 0.8) * std::min(0.1 * h, deepest - min_depth);
    point->vertical_travel = point->depth - (deepest - extra);
    return;
  }
  point->depth = draws.Chance(0.5)
                     ? deepest
                     : draws.Uniform(min_depth + 0.1 * (deepest - min_depth), deepest);
}

}  // namespace

std::string RandomScenarioName(std::uint64_t seed, bool real_scale) {
  return std::string(real_scale ? "random-real-" : "random-lab-") + std::to_string(seed);
}

Scenario RandomScenario(std::uint64_t seed, RandomScale scale) {
  Draws draws(seed);
  const bool any_real = draws.Chance(0.5);
  const bool real = scale == RandomScale::kAny ? any_real : scale == RandomScale::kReal;
  const ScaleRanges& r = real ? kReal : kLab;
  Scenario s;
  s.name = RandomScenarioName(seed, real);
  s.stacks.clear();
  s.discretization = DefaultDiscretization(draws.Chance(0.75) ? kTimedEndsPhases : kSpatialPhases);
  const bool timed_ends = s.discretization.phases == kTimedEndsPhases;

  s.crane.gravity = kGravity;
  s.crane.trolley_mass = draws.Uniform(r.trolley_mass_low, r.trolley_mass_high);
  s.crane.payload_mass = draws.Uniform(r.payload_mass_low, r.payload_mass_high);
  s.regeneration.trolley = draws.Uniform(0.5, 0.95);
  s.regeneration.hoist = draws.Uniform(0.5, 0.95);
  s.rail_height = draws.Uniform(r.rail_low, r.rail_high);
  const double h = s.rail_height, length = draws.Uniform(r.travel_low, r.travel_high);

  if (draws.Chance(r.container_chance)) {
    s.container = real ? Container{kIsoWidth, kIsoHeight}
                       : Container{draws.Uniform(0.03, 0.1), draws.Uniform(0.03, 0.1)};
  }
  const double box_height = s.container ? s.container->height : 0.0;
  s.limits.min_depth = real ? box_height + draws.Uniform(1.5, 2.5)
                            : std::max(draws.Uniform(0.15, 0.25) * h, 1.5 * box_height);
  s.limits.clearance = draws.Chance(r.clearance_chance) ? draws.Uniform(0.01, 1.0) * r.clearance_high
                                                        : 0.0;
  // The corridor left above the highest stack, below min_depth plus the clearance.
  const double corridor = draws.Uniform(0.05, 0.3) * h;
  const double highest = h - s.limits.min_depth - s.limits.clearance - corridor;

  // The stack profile on [0, length]: a landing stack (or bare ground) at each end, then the
  // middle stacks with random widths, gaps and heights.
  const double half_box = s.container ? 0.5 * s.container->width : 0.0;
  const double zone = kLandingShare * length + half_box;
  Landing landings[2];
  std::vector<Stack> profile;
  for (Landing& landing : landings) {
    landing.width = zone;
    if (draws.Chance(0.6)) {
      landing.height = draws.Uniform(0.05, 1.0) * highest;
      landing.width = zone + draws.Uniform(0.0, 0.1) * length;
    }
  }
  if (landings[0].height > 0) profile.push_back({0.0, landings[0].width, landings[0].height});
  const double middle_from = landings[0].width, middle_to = length - landings[1].width;
  const int middle_stacks = draws.Integer(real ? 1 : 0, r.max_middle_stacks);
  std::vector<double> weights(middle_stacks);
  double total_weight = 0.0;
  for (double& weight : weights) total_weight += weight = draws.Uniform(0.5, 1.5);
  double slot_from = middle_from;
  for (int i = 0; i < middle_stacks; ++i) {
    // The last slot ends exactly where the end's landing zone begins: no overlap by rounding.
    const double slot_to = i + 1 == middle_stacks
                               ? middle_to
                               : slot_from + (middle_to - middle_from) * weights[i] / total_weight;
    const double slot = slot_to - slot_from;
    const bool gaps = draws.Chance(0.5);
    const double from = gaps ? slot_from + draws.Uniform(0.0, 0.25) * slot : slot_from;
    const double to = gaps ? slot_to - draws.Uniform(0.0, 0.25) * slot : slot_to;
    profile.push_back({from, to, draws.Uniform(0.05, 1.0) * highest});
    slot_from = slot_to;
  }
  if (landings[1].height > 0)
    profile.push_back({length - landings[1].width, length, landings[1].height});

  const double a_t = draws.Uniform(r.trolley_acceleration_low, r.trolley_acceleration_high);
  const double total_mass = s.crane.trolley_mass + s.crane.payload_mass;
  s.limits.trolley_force = {-total_mass * a_t * (draws.Chance(0.5) ? draws.Uniform(0.7, 1.0) : 1.0),
                            total_mass * a_t};
  const double weight = s.crane.payload_mass * kGravity;
  const double a_h = draws.Uniform(r.hoist_acceleration_low, r.hoist_acceleration_high);
  s.limits.hoist_force = {draws.Chance(0.5) ? 0.0 : draws.Uniform(0.0, 0.8) * weight,
                          s.crane.payload_mass * (kGravity + a_h)};
  s.limits.sway_angle = draws.Uniform(0.05, 0.2);
  if (draws.Chance(r.speed_limit_chance))
    s.limits.trolley_speed = draws.Uniform(r.trolley_speed_low, r.trolley_speed_high);
  if (draws.Chance(r.speed_limit_chance))
    s.limits.hoist_speed = draws.Uniform(r.hoist_speed_low, r.hoist_speed_high);
  if (real) s.objective = {draws.Uniform(30.0, 90.0), draws.Uniform(0.5, 3.0) * 3.6e6, 0.0};

  DrawRestPoint(draws, s, landings[0], timed_ends && draws.Chance(r.lift_chance), &s.start);
  DrawRestPoint(draws, s, landings[1], timed_ends && draws.Chance(r.lift_chance), &s.end);
  const double shallowest = std::min({s.limits.min_depth, s.start.MoveDepth(), s.end.MoveDepth()});
  s.limits.rope_length = {draws.Uniform(0.2, 0.9) * shallowest,
                          draws.Chance(0.5) ? h : draws.Uniform(1.0, 1.15) * h};

  // Into the scenario's frame: shifted, and mirrored for a move toward -x.
  const double offset = draws.Uniform(-r.offset, r.offset);
  const bool toward_minus_x = draws.Chance(0.5);
  const auto place = [&](double x) { return toward_minus_x ? offset - x : offset + x; };
  s.start.x = place(0.0);
  s.end.x = place(length);
  for (const Stack& stack : profile) {
    const double a = place(stack.from), b = place(stack.to);
    s.stacks.push_back({std::min(a, b), std::max(a, b), stack.height});
  }
  std::sort(s.stacks.begin(), s.stacks.end(),
            [](const Stack& a, const Stack& b) { return a.from < b.from; });
  return s;
}

}  // namespace stsopt::testing
