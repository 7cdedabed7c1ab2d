// A bay plan's outputs: plan.csv, plan.json and summary.md (README, "Bay plans").
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "stsopt/io.h"
#include "stsopt/pareto.h"
#include "stsopt/plan.h"
#include "util/format.h"

namespace stsopt {
namespace {

using Ordered = nlohmann::ordered_json;
using util::ExactNumber;
using util::Format;

constexpr double kJoulesPerKwh = 3.6e6;

// A CSV field: quoted when it holds a separator or a quote.
std::string CsvField(const std::string& text) {
  if (text.find_first_of(",\"\n") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

std::string Verified(const BayPlan& plan, const LegResult& leg) {
  if (!leg.converged()) return "false";
  if (!plan.verify) return "skipped";
  return leg.verified ? "true" : "false";
}

// The complete alphas (every leg converged), the ones the summary compares.
std::vector<PlanTotals> Complete(const BayPlan& plan) {
  std::vector<PlanTotals> complete;
  for (const PlanTotals& t : plan.totals)
    if (t.complete()) complete.push_back(t);
  return complete;
}

// "alpha 0.5 uses 0.12 kWh (18.2 %) less energy per move than alpha 0.95 and loses 1.2 moves
// per hour". The share only where the other's energy is positive: a bay that regenerates more
// than it draws (a discharge with lossless drives) has no meaningful percentage.
std::string Comparison(const PlanTotals& a, const PlanTotals& b) {
  const double difference = (a.energy_per_move - b.energy_per_move) / kJoulesPerKwh;
  const std::string share =
      b.energy_per_move > 0.0
          ? Format(" (%.1f %%)", std::abs(100.0 * difference * kJoulesPerKwh / b.energy_per_move))
          : "";
  const double rate = a.moves_per_hour - b.moves_per_hour;
  return Format("alpha %s uses %.3g kWh%s %s energy per move than alpha %s (%.3g against %.3g "
                "kWh) and %s %.1f moves per hour (%.1f against %.1f).",
                AlphaLabel(a.alpha).c_str(), std::abs(difference), share.c_str(),
                difference <= 0 ? "less" : "more", AlphaLabel(b.alpha).c_str(),
                a.energy_per_move / kJoulesPerKwh, b.energy_per_move / kJoulesPerKwh,
                rate <= 0 ? "loses" : "gains", std::abs(rate), a.moves_per_hour,
                b.moves_per_hour);
}

// The target's sentence: the alpha chosen and what it costs, or that none reaches it; rates as
// in the table (MovesPerHourText).
std::string TargetSentence(const BayPlan& plan) {
  const TargetChoice& t = *plan.target;
  std::string tried;
  for (double alpha : plan.alphas) tried += (tried.empty() ? "" : ", ") + AlphaLabel(alpha);
  std::string bisected;
  for (double alpha : t.bisected) bisected += (bisected.empty() ? "" : ", ") + AlphaLabel(alpha);
  const std::string added =
      bisected.empty() ? "" : "; " + bisected + " added by bisection toward the target";
  if (!t.met) {
    return Format("Target %.2f moves per hour: no alpha tried (%s%s) reaches it with every leg "
                  "converged; the fastest plan here is the most the bay gives at these "
                  "settings.\n",
                  t.target, tried.c_str(), added.c_str());
  }
  return Format("Target %.2f moves per hour: alpha %s is the cheapest plan that meets it, %s "
                "moves per hour at %.3g kWh per move, the least energy among the alphas tried "
                "that reach the target (%s%s).\n",
                t.target, AlphaLabel(t.alpha).c_str(), MovesPerHourText(t.moves_per_hour).c_str(),
                t.energy_per_move / kJoulesPerKwh, tried.c_str(), added.c_str());
}

}  // namespace

// [moves/h] to two decimals, rounded down: a rate just short of a target (128.996 against 129)
// reads as short of it (128.99), never as meeting it. The table and the target's sentence alike.
std::string MovesPerHourText(double moves_per_hour) {
  const std::string nearest = Format("%.2f", moves_per_hour);
  if (std::strtod(nearest.c_str(), nullptr) <= moves_per_hour) return nearest;
  return Format("%.2f", moves_per_hour - 0.005);
}

std::string PlanToCsv(const BayPlan& plan) {
  std::string csv =
      "move,leg,box,mass,from,to,alpha,status,verified,t_s,energy_kWh,peak_kW,iterations\n";
  for (const LegResult& leg : plan.legs) {
    csv += std::to_string(leg.move + 1) + "," + ToString(leg.kind) + "," + CsvField(leg.box) +
           "," + ExactNumber(leg.payload_mass) + "," + leg.from + "," + leg.to + "," +
           ExactNumber(leg.alpha) + "," + ToString(leg.status) + "," + Verified(plan, leg) + ",";
    if (leg.converged()) {
      csv += ExactNumber(leg.time) + "," + ExactNumber(leg.energy / kJoulesPerKwh) + "," +
             ExactNumber(leg.peak_power / 1000.0);
    } else {
      csv += ",,";
    }
    csv += "," + std::to_string(leg.iterations) + "\n";
  }
  return csv;
}

std::string PlanToJson(const BayPlan& plan, int indent) {
  Ordered legs = Ordered::array();
  for (const LegResult& leg : plan.legs) {
    Ordered json{{"move", leg.move + 1},
                 {"leg", ToString(leg.kind)},
                 {"box", leg.box},
                 {"mass_kg", leg.payload_mass},
                 {"from", leg.from},
                 {"to", leg.to},
                 {"alpha", leg.alpha},
                 {"status", ToString(leg.status)},
                 {"solver_status", leg.solver_status}};
    // null: the replay was skipped (--no-verify).
    json["verified"] = plan.verify || !leg.converged() ? Ordered(leg.verified) : Ordered();
    if (leg.converged()) {
      json["time_s"] = leg.time;
      json["energy_J"] = leg.energy;
      json["energy_kWh"] = leg.energy / kJoulesPerKwh;
      json["peak_power_W"] = leg.peak_power;
      json["peak_kW"] = leg.peak_power / 1000.0;
    }
    json["iterations"] = leg.iterations;
    json["wall_s"] = leg.wall_time;
    if (!leg.message.empty()) json["message"] = leg.message;
    if (leg.converged() && plan.verify && !leg.verified) json["not_verified"] = leg.not_verified;
    legs.push_back(std::move(json));
  }
  Ordered totals = Ordered::array();
  for (const PlanTotals& t : plan.totals) {
    Ordered json{{"alpha", t.alpha},         {"legs", t.legs},
                 {"converged", t.converged}, {"verified", t.verified},
                 {"complete", t.complete()}};
    if (t.complete()) {
      json["time_s"] = t.time;
      json["energy_J"] = t.energy;
      json["energy_kWh"] = t.energy / kJoulesPerKwh;
      json["peak_power_W"] = t.peak_power;
      json["moves_per_hour"] = t.moves_per_hour;
      json["energy_per_move_J"] = t.energy_per_move;
      json["kWh_per_move"] = t.energy_per_move / kJoulesPerKwh;
    }
    totals.push_back(std::move(json));
  }
  Ordered json;
  json["bay"] = plan.bay;
  json["moves"] = plan.moves;
  json["legs_per_alpha"] = plan.alphas.empty() ? 0 : plan.legs.size() / plan.alphas.size();
  json["alphas"] = plan.alphas;
  json["jobs"] = plan.jobs;
  json["verify"] = plan.verify;
  json["wall_s"] = plan.wall_time;
  json["totals"] = std::move(totals);
  if (plan.target) {
    const TargetChoice& t = *plan.target;
    Ordered target{{"target", t.target}, {"met", t.met}, {"bisected_alphas", t.bisected}};
    if (t.met) {
      target["alpha"] = t.alpha;
      target["moves_per_hour"] = t.moves_per_hour;
      target["energy_per_move_J"] = t.energy_per_move;
      target["kWh_per_move"] = t.energy_per_move / kJoulesPerKwh;
    }
    json["target"] = std::move(target);
  }
  json["legs"] = std::move(legs);
  return json.dump(indent, ' ', false, Ordered::error_handler_t::replace);
}

std::string PlanSummaryMarkdown(const BayPlan& plan) {
  std::string md = "# Bay plan: " + plan.bay + "\n\n";
  const size_t legs = plan.alphas.empty() ? 0 : plan.legs.size() / plan.alphas.size();
  md += Format("%d moves, %zu legs (laden, and the empty spreader back to the next pick) at "
               "each of %zu alphas; %d of %zu solves converged, %d verified. The totals are "
               "the legs one after the other: the crane's drive motion alone, no time for "
               "locking, unlocking or waiting for a truck.\n\n",
               plan.moves, legs, plan.alphas.size(), plan.converged_count(), plan.legs.size(),
               plan.verified_count());
  md += "| alpha | moves per hour | kWh per move | peak kW | total time | total kWh | "
        "converged | verified |\n| --- | --- | --- | --- | --- | --- | --- | --- |\n";
  for (const PlanTotals& t : plan.totals) {
    const std::string counts = Format("%d of %d | %d of %d", t.converged, t.legs, t.verified,
                                      t.legs);
    if (!t.complete()) {
      md += "| " + AlphaLabel(t.alpha) + " | - | - | - | - | - | " + counts + " |\n";
      continue;
    }
    md += Format("| %s | %s | %.3g | %.0f | %.0f s (%.2f h) | %.4g | %s |\n",
                 AlphaLabel(t.alpha).c_str(), MovesPerHourText(t.moves_per_hour).c_str(),
                 t.energy_per_move / kJoulesPerKwh, t.peak_power / 1000.0, t.time,
                 t.time / 3600.0, t.energy / kJoulesPerKwh, counts.c_str());
  }
  const std::vector<PlanTotals> complete = Complete(plan);
  md += "\n";
  if (plan.target) md += TargetSentence(plan) + "\n";
  if (complete.size() < plan.totals.size()) {
    md += "An alpha with a leg that did not converge has no totals (see plan.csv).\n\n";
  }
  if (complete.size() < 2) {
    md += "One alpha with every leg converged: nothing to compare. `--alphas 0.3,0.5,0.9` "
          "shows what the choice costs.\n";
    return md;
  }
  // Every alpha against the fastest one, the largest.
  const PlanTotals& fastest = complete.back();
  for (size_t i = 0; i + 1 < complete.size(); ++i) md += Comparison(complete[i], fastest) + "\n";
  return md;
}

bool WritePlanResults(const std::string& directory, const BayPlan& plan, std::string* error) {
  if (!CreateOutputDirectory(directory, error)) return false;
  const std::filesystem::path folder = directory.empty() ? "." : directory;
  // plan.json last: when it is there, the rest is complete.
  return WriteFileAtomically((folder / "plan.csv").string(), PlanToCsv(plan), error) &&
         WriteFileAtomically((folder / "summary.md").string(), PlanSummaryMarkdown(plan),
                             error) &&
         WriteFileAtomically((folder / "plan.json").string(), PlanToJson(plan) + "\n", error);
}

}  // namespace stsopt
