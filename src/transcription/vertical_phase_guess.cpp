#include "transcription/vertical_phase_guess.h"

#include <cmath>

#include "model/crane_model.h"
#include "model/drive_losses.h"

namespace stsopt::transcription {
namespace {

constexpr double kPi = 3.14159265358979323846;

}  // namespace

Scenario HorizontalMove(const Scenario& scenario) {
  Scenario move = scenario;
  for (RestPoint* point : {&move.start, &move.end}) {
    point->depth = point->MoveDepth();
    point->vertical_travel = 0.0;
  }
  return move;
}

double GuessedHoistSpeed(const Scenario& scenario, const CharacteristicScales& units) {
  return scenario.limits.hoist_speed ? 0.5 * *scenario.limits.hoist_speed : units.speed();
}

GuessEnd SetVerticalGuess(const Scenario& scenario, const TimeStages& stages, double hoist_speed,
                          const GuessEnd& before, std::vector<double>* point) {
  std::vector<double>& x = *point;
  const VariableLayout& layout = stages.layout();
  const bool lift = stages.rest_end() == RestEnd::kFirst;
  const RestPoint& rest = lift ? scenario.start : scenario.end;
  const double from = lift ? rest.depth : rest.MoveDepth();
  const double change = lift ? -rest.vertical_travel : rest.vertical_travel;  // in depth
  const double duration = 2.0 * rest.vertical_travel / hoist_speed;  // peak speed 2x the mean
  const int n = layout.intervals();
  const double h = duration / n;
  const CraneParameters& crane = scenario.crane;
  // Depth, its rate and acceleration at s = t / duration.
  auto depth = [&](double s) { return from + change * (s - std::sin(2 * kPi * s) / (2 * kPi)); };
  auto rate = [&](double s) { return change / duration * (1 - std::cos(2 * kPi * s)); };
  auto acceleration = [&](double s) {
    return change / (duration * duration) * 2 * kPi * std::sin(2 * kPi * s);
  };
  // F_H from ddy_p = g - F_H / m_p (paper eq. 1 with theta = 0), and the hoist's z.
  auto hoist_force = [&](double s) { return crane.payload_mass * (crane.gravity - acceleration(s)); };
  // theta = 0, F_T = 0: the hoist's own grid power, its losses included (drive_losses.h).
  auto supplied = [&](double s) {
    return model::PowerBalanceAt(scenario, 0.0, depth(s), rate(s), 0.0, 0.0, 0.0, hoist_force(s))
        .drive_grid[model::kHoistDrive];
  };
  GuessEnd end = before;
  double energy = before.hoist_energy;
  for (int k = 0; k < n; ++k) {
    x[layout.duration(k)] = h;
    for (int r = (k == 0 ? 0 : 1); r < stages.state_basis().size(); ++r) {
      const double s = (k + stages.state_basis().nodes()[r]) / n;
      const int node = layout.node(k, r);
      double* state = &x[layout.state(node, 0)];
      // Node states are contiguous (variable_layout.h); x_p, speed and sway stay 0 / fixed.
      state[model::kTime] = before.time + s * duration;
      state[model::kSpatialDepth] = state[model::kSpatialRope] = depth(s);
      state[model::kSpatialDepthRate] = state[model::kSpatialRopeRate] = rate(s);
      state[model::kTrolleyEnergy] = before.trolley_energy;
      // The hoist's energy by the trapezoid rule from the previous node.
      const double previous = r == 0 ? s : (k + stages.state_basis().nodes()[r - 1]) / n;
      energy += 0.5 * (supplied(previous) + supplied(s)) * (s - previous) * duration;
      state[model::kHoistEnergy] = energy;
      state[kTimePosition] = rest.x;
    }
    x[layout.input(k, model::kTrolleyForce)] = 0.0;
    x[layout.input(k, model::kHoistForce)] = hoist_force((k + 0.5) / n);
    for (int m = 0; m < stages.aux_basis().size(); ++m) {
      const double s = (k + stages.aux_basis().nodes()[m]) / n;
      x[layout.aux(k, model::kTrolleyDrive, m)] = 0.0;
      x[layout.aux(k, model::kHoistDrive, m)] = supplied(s);
    }
  }
  end.time = before.time + duration;
  end.hoist_energy = energy;
  return end;
}

GuessEnd GuessEndOf(const VariableLayout& layout, const std::vector<double>& x) {
  const int last = layout.num_nodes() - 1;
  GuessEnd end;
  end.time = x[layout.state(last, model::kTime)];
  end.trolley_energy = x[layout.state(last, model::kTrolleyEnergy)];
  end.hoist_energy = x[layout.state(last, model::kHoistEnergy)];
  return end;
}

void ShiftGuess(const VariableLayout& layout, const GuessEnd& by, std::vector<double>* x) {
  for (int node = 0; node < layout.num_nodes(); ++node) {
    (*x)[layout.state(node, model::kTime)] += by.time;
    (*x)[layout.state(node, model::kTrolleyEnergy)] += by.trolley_energy;
    (*x)[layout.state(node, model::kHoistEnergy)] += by.hoist_energy;
  }
}

}  // namespace stsopt::transcription
