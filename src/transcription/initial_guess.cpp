#include "transcription/initial_guess.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include "model/drive_losses.h"

namespace stsopt::transcription {
namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr int kTableSize = 4001;
// The guess keeps each speed and power limit to this share of it, as the force estimate keeps
// its acceleration to 80 % of what the trolley drive gives.
constexpr double kLimitShare = 0.8;

double GuessDepth(const Scenario& s, double lift_slope, double x) {
  const double length = s.end.x - s.start.x;
  const double u = (x - s.start.x) / length;
  double depth = s.start.depth + u * (s.end.depth - s.start.depth);
  // Each stack asks for the middle of the free band above it (below its safety margin, if
  // any), and nearby the depth may fall off from that with a finite slope dy/dx, so the
  // payload is lifted before the stack.
  for (const Stack& stack : s.stacks) {
    const double band_middle = 0.5 * (s.limits.min_depth + s.SafeDepthOver(stack.height));
    const double distance = std::max({stack.from - x, x - stack.to, 0.0});
    depth = std::min(depth, band_middle + lift_slope * distance);
  }
  return std::max(depth, s.limits.min_depth);
}

// The guess at x for a transfer taking T, everything but the integrated energies.
GuessPoint GuessPointAt(const Scenario& s, double T, double lift_slope, double x) {
  const CraneParameters& crane = s.crane;
  const double length = s.end.x - s.start.x;
  const double u = std::clamp((x - s.start.x) / length, 0.0, 1.0);
  // x_p(t) = x_start + L (1 - cos(pi t / T)) / 2, written in x_p.
  const double time = T / kPi * std::acos(1.0 - 2.0 * u);
  const double speed = length * kPi / T * std::sqrt(u * (1.0 - u));
  const double acceleration = length * kPi * kPi / (2.0 * T * T) * (1.0 - 2.0 * u);

  const double h = 1e-6 * length;
  const double depth = GuessDepth(s, lift_slope, x);
  const double depth_slope = (GuessDepth(s, lift_slope, std::min(x + h, s.end.x)) -
                              GuessDepth(s, lift_slope, std::max(x - h, s.start.x))) /
                             (std::min(x + h, s.end.x) - std::max(x - h, s.start.x));
  const double depth_rate = depth_slope * speed;

  // The payload hangs at the quasi-static sway of a pendulum whose pivot accelerates at a:
  // tan(theta) = -a / g, and the drives supply what that steady swing needs.
  const double sway = std::clamp(-std::atan(acceleration / crane.gravity), -s.limits.sway_angle,
                                 s.limits.sway_angle);
  const double jerk = -length * kPi * kPi * kPi / (2.0 * T * T * T) * std::sin(kPi * time / T);
  const double sway_rate = -jerk / crane.gravity / (1.0 + std::pow(acceleration / crane.gravity, 2));
  GuessPoint g{};
  g.state[model::kTime] = time;
  g.state[model::kSpatialSpeed] = speed;
  g.state[model::kSpatialDepth] = depth;
  g.state[model::kSpatialDepthRate] = depth_rate;
  g.state[model::kSpatialRope] = std::clamp(depth / std::cos(sway), s.limits.rope_length.min,
                                            s.limits.rope_length.max);
  g.state[model::kSpatialRopeRate] = depth_rate;
  g.state[model::kSpatialSway] = sway;
  g.state[model::kSpatialSwayRate] = sway_rate;
  g.input[model::kTrolleyForce] =
      std::clamp((crane.trolley_mass + crane.payload_mass) * acceleration,
                 s.limits.trolley_force.min, s.limits.trolley_force.max);
  g.input[model::kHoistForce] =
      std::clamp(crane.payload_mass * std::hypot(crane.gravity, acceleration),
                 s.limits.hoist_force.min, s.limits.hoist_force.max);
  const double* q = g.state;
  const model::PowerBalance balance = model::PowerBalanceAt(
      s, q[model::kSpatialSpeed], q[model::kSpatialRope], q[model::kSpatialRopeRate],
      q[model::kSpatialSway], q[model::kSpatialSwayRate], g.input[model::kTrolleyForce],
      g.input[model::kHoistForce]);
  for (int d = 0; d < model::kNumDrives; ++d) g.aux[d] = balance.drive_grid[d];
  return g;
}

// How far the guess goes past kLimitShare of the speed limits: the larger ratio of a peak to
// its share of the limit (<= 1 when it keeps both, 0 without them).
double SpeedLimitExcess(const Scenario& s, const GuessTiming& timing) {
  const Limits& limits = s.limits;
  if (!limits.trolley_speed && !limits.hoist_speed) return 0.0;
  constexpr int kSamples = 1001;
  double excess = 0.0;
  auto check = [&](const std::optional<double>& limit, double value) {
    if (limit) excess = std::max(excess, value / (kLimitShare * *limit));
  };
  for (int i = 0; i < kSamples; ++i) {
    const double x = s.start.x + (s.end.x - s.start.x) * i / (kSamples - 1);
    const GuessPoint g = GuessPointAt(s, timing.transfer_time, timing.lift_slope, x);
    check(limits.trolley_speed, std::fabs(model::SpatialTrolleySpeed(g.state)));
    check(limits.hoist_speed, std::fabs(g.state[model::kSpatialRopeRate]));
  }
  return excess;
}

// What the scenario's objective charges for the guess's motion stretched to take T:
// alpha T / time_scale + (1 - alpha) (E(T) + peak_weight max P_grid) / energy_scale, E the
// drives' grid energy along it (max(P, gamma P) with the drive losses, as the epigraph bounds
// it) and the auxiliaries' T, P_grid the drives' grid power with the auxiliaries'
// (CollocationProblem::GridPowerAt without a storage).
double GuessObjective(const Scenario& s, double T, double lift_slope) {
  constexpr int kSamples = 400;  // in time: the half-cosine dwells at both rest points
  const double length = s.end.x - s.start.x;
  double energy = 0.0, previous = 0.0, peak = -std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kSamples; ++i) {
    const double u = 0.5 * (1.0 - std::cos(kPi * i / kSamples));
    const GuessPoint g = GuessPointAt(s, T, lift_slope, s.start.x + length * u);
    const double power = g.aux[model::kTrolleyDrive] + g.aux[model::kHoistDrive];
    if (i > 0) energy += 0.5 * (T / kSamples) * (power + previous);
    previous = power;
    peak = std::max(peak, power);
  }
  energy += s.drives.auxiliary_power * T;
  energy += s.objective.peak_weight * (peak + s.drives.auxiliary_power);
  return s.alpha * T / s.objective.time_scale +
         (1.0 - s.alpha) * energy / s.objective.energy_scale;
}

}  // namespace

double ObjectiveTransferTime(const Scenario& scenario, const GuessTiming& timing) {
  // A log scan from the fast move to kLongestStretch times it, refined by golden section
  // around its least point. Along the guess E(T) is the lift's potential energy, which does
  // not depend on T, and kinetic losses that fall like 1 / T^2, so the minimum is unique.
  constexpr double kLongestStretch = 100.0;
  constexpr int kScan = 41;
  const double fast = timing.transfer_time;
  auto cost = [&](double log_stretch) {
    return GuessObjective(scenario, fast * std::exp(log_stretch), timing.lift_slope);
  };
  const double longest = std::log(kLongestStretch);
  int best = 0;
  double best_cost = cost(0.0);
  for (int i = 1; i < kScan; ++i) {
    const double c = cost(longest * i / (kScan - 1));
    if (c < best_cost) best = i, best_cost = c;
  }
  double lo = longest * std::max(best - 1, 0) / (kScan - 1);
  double hi = longest * std::min(best + 1, kScan - 1) / (kScan - 1);
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double a = hi - ratio * (hi - lo), b = lo + ratio * (hi - lo);
  double cost_a = cost(a), cost_b = cost(b);
  while (hi - lo > 1e-6) {
    if (cost_a < cost_b) {
      hi = b, b = a, cost_b = cost_a, a = hi - ratio * (hi - lo), cost_a = cost(a);
    } else {
      lo = a, a = b, cost_a = cost_b, b = lo + ratio * (hi - lo), cost_b = cost(b);
    }
  }
  // The section's bracket never closes on its ends: where the least cost is the fast move's
  // (or the longest's) the scan's end is the answer itself.
  const double section = 0.5 * (lo + hi);
  if (best == 0 && cost(0.0) <= cost(section)) return fast;
  if (best == kScan - 1 && cost(longest) <= cost(section)) return fast * kLongestStretch;
  return fast * std::exp(section);
}

GuessTiming GuessTimingOf(const Scenario& scenario) {
  const double length = std::fabs(scenario.end.x - scenario.start.x);
  const CraneParameters& crane = scenario.crane;
  const Range& force = scenario.limits.trolley_force;
  const double usable_force = std::max(std::min(std::fabs(force.min), std::fabs(force.max)),
                                       0.1 * std::max(std::fabs(force.min), std::fabs(force.max)));
  const double peak_acceleration = 0.8 * usable_force / (crane.trolley_mass + crane.payload_mass);
  GuessTiming timing;
  timing.transfer_time = kPi * std::sqrt(length / (2.0 * peak_acceleration));
  // Steep, so that the payload is lifted just before each stack.
  const double steep = 4.0 * (scenario.rail_height - scenario.limits.min_depth) / length;
  timing.lift_slope = steep;
  // Within the speed limits: the payload lifts more gently (|dl| = |dy/dx| dx_p at most, the
  // peak payload speed being pi L / (2 T)), and the whole move stretches where that is not
  // enough. A stretch by the excess nearly always suffices at once, since every speed of the
  // guess shrinks at least like 1 / T; the loop covers terms that partly cancel. Ratios only,
  // so the time stays in the scenario's own units. The power limits do not slow the guess:
  // its steep lift and quasi-static sway overstate them, and a guess many times slower than
  // the optimum would set the NLP's time scale (characteristic_scales.h) as far off.
  for (int round = 0; round < 50; ++round) {
    if (scenario.limits.hoist_speed) {
      const double peak_speed = kPi * length / (2.0 * timing.transfer_time);
      timing.lift_slope = std::min(steep, kLimitShare * *scenario.limits.hoist_speed / peak_speed);
    }
    const double excess = SpeedLimitExcess(scenario, timing);
    if (excess <= 1.0) break;
    timing.transfer_time *= std::max(excess, 1.01);
  }
  return timing;
}

double EstimatedTransferTime(const Scenario& scenario) {
  return GuessTimingOf(scenario).transfer_time;
}

InitialGuess::InitialGuess(const Scenario& scenario)
    : InitialGuess(scenario, GuessTimingOf(scenario)) {}

InitialGuess::InitialGuess(const Scenario& scenario, const GuessTiming& timing)
    : scenario_(scenario), timing_(timing) {
  const double length = scenario.end.x - scenario.start.x;

  // Energies: integrate max(P, gamma P) in time along the guess.
  table_x_.resize(kTableSize);
  table_trolley_energy_.assign(kTableSize, 0.0);
  table_hoist_energy_.assign(kTableSize, 0.0);
  GuessPoint previous = Pointwise(scenario.start.x);
  table_x_[0] = scenario.start.x;
  for (int i = 1; i < kTableSize; ++i) {
    table_x_[i] = scenario.start.x + length * i / (kTableSize - 1);
    const GuessPoint current = Pointwise(table_x_[i]);
    const double dt = current.state[model::kTime] - previous.state[model::kTime];
    table_trolley_energy_[i] = table_trolley_energy_[i - 1] +
        0.5 * dt * (current.aux[model::kTrolleyDrive] + previous.aux[model::kTrolleyDrive]);
    table_hoist_energy_[i] = table_hoist_energy_[i - 1] +
        0.5 * dt * (current.aux[model::kHoistDrive] + previous.aux[model::kHoistDrive]);
    previous = current;
  }
}

GuessPoint InitialGuess::Pointwise(double x) const {
  return GuessPointAt(scenario_, timing_.transfer_time, timing_.lift_slope, x);
}

GuessPoint InitialGuess::At(double x) const {
  GuessPoint g = Pointwise(x);
  const double length = scenario_.end.x - scenario_.start.x;
  const double position = std::clamp((x - scenario_.start.x) / length, 0.0, 1.0) * (kTableSize - 1);
  const int i = std::min(static_cast<int>(position), kTableSize - 2);
  const double w = position - i;
  g.state[model::kTrolleyEnergy] = (1 - w) * table_trolley_energy_[i] + w * table_trolley_energy_[i + 1];
  g.state[model::kHoistEnergy] = (1 - w) * table_hoist_energy_[i] + w * table_hoist_energy_[i + 1];
  return g;
}

}  // namespace stsopt::transcription
