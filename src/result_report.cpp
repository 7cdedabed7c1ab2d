#include <algorithm>
#include <cmath>
#include <string>

#include "report/energy_shares.h"
#include "stsopt/solve.h"
#include "util/format.h"
#include "util/human_units.h"

namespace stsopt {

std::string ResultReport(const Solution& s) {
  using util::Format;
  const ObjectiveScales& scales = s.scenario.objective;
  const double alpha = s.scenario.alpha;
  const util::EnergyUnit energy = util::EnergyUnitFor(
      std::max({std::fabs(s.energy_total()), std::fabs(s.energy_trolley), std::fabs(s.energy_hoist)}));
  const util::EnergyUnit scale_unit = util::EnergyUnitFor(scales.energy_scale);
  std::string out;
  const PowerPeaks peaks = PeakPowersOf(s);
  // The peak's energy equivalent, objective.peak_weight * max P_grid, joins the energy term.
  std::string energy_term = util::FormatEnergy(s.energy_total(), energy);
  if (scales.peak_weight > 0.0) {
    energy_term = "(" + energy_term + " + " +
                  util::FormatEnergy(scales.peak_weight * peaks.grid, energy) + ")";
  }
  out += Format("  objective    %.6f = %.4g x %.4f s / %.4g s + %.4g x %s / %s\n",
                s.summary.objective, alpha, s.final_time, scales.time_scale, 1.0 - alpha,
                energy_term.c_str(), util::FormatEnergy(scales.energy_scale, scale_unit).c_str());
  out += Format("  final time   %.4f s\n", s.final_time);
  if (s.resolution_bound > 0.0) {
    if (!s.resolution_bound_automatic) {
      out += Format("  resolution   every interval within %.3g sway periods "
                    "(discretization.max_interval_periods)\n",
                    s.resolution_bound);
    } else if (alpha < 1.0) {
      out += Format("  resolution   every interval within %.3g sway periods, set automatically: "
                    "without an\n"
                    "               `objective` block a second weighs as much as a joule, and "
                    "the optimum\n"
                    "               is a slow move the grid must resolve "
                    "(discretization.max_interval_periods)\n",
                    s.resolution_bound);
    } else {
      // At alpha 1 the energy has no weight: the optimum is the fastest move, not a slow one.
      out += Format("  resolution   every interval within %.3g sway periods, set automatically "
                    "(no `objective`\n"
                    "               block at crane scale); at alpha 1 only time counts and the "
                    "optimum is\n"
                    "               the fastest move (discretization.max_interval_periods)\n",
                    s.resolution_bound);
    }
    if (s.intervals_at_resolution_bound > 0) {
      out += Format("               %d interval%s at that bound: the grid, not the crane, limits "
                    "how slow\n"
                    "               this move is; more intervals may find a slower, cheaper one\n",
                    s.intervals_at_resolution_bound,
                    s.intervals_at_resolution_bound == 1 ? "" : "s");
    }
  }
  std::string auxiliary =
      s.energy_auxiliary != 0.0
          ? Format(", auxiliaries %s", util::FormatEnergy(s.energy_auxiliary, energy).c_str())
          : "";
  if (s.scenario.drives.storage)
    auxiliary += Format(", storage %s", util::FormatEnergy(s.storage.energy, energy).c_str());
  out += Format("  energy       %s  (trolley %s, hoist %s%s)\n",
                util::FormatEnergy(s.energy_total(), energy).c_str(),
                util::FormatEnergy(s.energy_trolley, energy).c_str(),
                util::FormatEnergy(s.energy_hoist, energy).c_str(), auxiliary.c_str());
  // Where it goes, with the drive model beyond the paper's (whose parts are the conversion and
  // the motion alone).
  const Drives& drives = s.scenario.drives;
  if (!drives.trolley.Lossless() || !drives.hoist.Lossless() || drives.auxiliary_power != 0.0 ||
      drives.storage) {
    std::string parts;
    for (const report::EnergyShare& share : report::EnergySharesOf(s)) {
      parts += (parts.empty() ? "" : ", ") + share.name + " " +
               util::FormatEnergy(share.energy, energy);
    }
    out += "  energy parts " + parts + "\n";
  }
  const util::PowerUnit power = util::PowerUnitFor(std::max(
      {peaks.trolley, peaks.hoist, peaks.grid, peaks.grid_without_storage,
       -peaks.trolley_regenerating, -peaks.hoist_regenerating}));
  out += Format("  peak power   grid %s, trolley %s, hoist %s (drawn); trolley %s, hoist %s "
                "(given back)\n",
                util::FormatPower(peaks.grid, power).c_str(),
                util::FormatPower(peaks.trolley, power).c_str(),
                util::FormatPower(peaks.hoist, power).c_str(),
                util::FormatPower(-peaks.trolley_regenerating, power).c_str(),
                util::FormatPower(-peaks.hoist_regenerating, power).c_str());
  if (s.scenario.drives.storage) {
    const StorageOutcome& store = s.storage;
    const util::EnergyUnit charge = util::EnergyUnitFor(s.scenario.drives.storage->capacity);
    out += Format("  storage      %s into the store (its loss %s); charge %s -> %s of %s\n",
                  util::FormatEnergy(store.energy, energy).c_str(),
                  util::FormatEnergy(store.Loss(), energy).c_str(),
                  util::FormatEnergy(store.initial_charge, charge).c_str(),
                  util::FormatEnergy(store.final_charge, charge).c_str(),
                  util::FormatEnergy(s.scenario.drives.storage->capacity, charge).c_str());
    out += Format("  without it   energy %s, peak %s (this trajectory's bus demand)\n",
                  util::FormatEnergy(s.EnergyWithoutStorage(), energy).c_str(),
                  util::FormatPower(peaks.grid_without_storage, power).c_str());
  }
  return out;
}

}  // namespace stsopt
