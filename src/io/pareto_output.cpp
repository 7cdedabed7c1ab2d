// The sweep's outputs: pareto.csv, pareto.json, tradeoff.md and the highlighted solutions.
#include <cstdio>
#include <filesystem>

#include "pareto/highlight_units.h"
#include "pareto/point_json.h"
#include "report/energy_shares.h"
#include "stsopt/io.h"
#include "util/format.h"

namespace stsopt {
namespace {

std::string Exact(double value) { return util::ExactNumber(value); }

}  // namespace

std::string AlphaDirectoryName(double alpha) { return "alpha-" + AlphaLabel(alpha); }

std::string ParetoToCsv(const ParetoFront& front) {
  std::string csv =
      "alpha,status,final_time,energy_trolley,energy_hoist,energy_total,objective,iterations,"
      "wall_s,dominated,start,warm_start_alpha\n";
  for (const ParetoPoint& p : front.points) {
    const bool warm = p.start != StartKind::kCold;
    csv += AlphaLabel(p.alpha) + "," + ToString(p.status) + "," + Exact(p.final_time) + "," +
           Exact(p.energy_trolley) + "," + Exact(p.energy_hoist) + "," +
           Exact(p.energy_total()) + "," + Exact(p.objective) + "," +
           std::to_string(p.iterations + p.warm_iterations) + "," +
           util::Format("%.4f", p.wall_time) + "," + (p.dominated ? "true" : "false") + "," +
           ToString(p.start) + "," + (warm ? AlphaLabel(p.warm_start_alpha) : "") + "\n";
  }
  return csv;
}

std::string ParetoToJson(const ParetoFront& front, int indent) {
  pareto::Json json;
  json["scenario"] = pareto::Json::parse(ScenarioToJson(front.scenario, -1));
  json["scenario"].erase("alpha");  // one per point instead
  json["sweep"] = {{"alphas", front.points.size()},
                   {"converged", front.converged_count()},
                   {"jobs", front.jobs},
                   {"chains", front.chains},
                   {"wall_s", front.wall_time}};
  pareto::Json points = pareto::Json::array();
  for (const ParetoPoint& p : front.points) {
    pareto::Json point = pareto::PointToJson(p);
    // The CSV's count: every iteration this alpha cost, a failed warm attempt included.
    point["iterations"] = p.iterations + p.warm_iterations;
    points.push_back(std::move(point));
  }
  json["points"] = std::move(points);
  pareto::Json highlighted = pareto::Json::array();
  for (size_t i = 0; i < front.highlighted.size(); ++i) {
    const Solution& s = front.highlighted[i];
    pareto::Json entry{{"alpha", s.scenario.alpha}, {"status", ToString(s.summary.status)}};
    if (s.summary.converged()) {
      entry["final_time"] = s.final_time;
      entry["energy_end"] = s.energy_total();  // E(x_end) = E_T + E_H at the end
      entry["energy_trolley"] = s.energy_trolley;
      entry["energy_hoist"] = s.energy_hoist;
      // Where it goes (the energy_shares figure's bars): the parts add up to energy_end.
      pareto::Json parts = pareto::Json::object();
      for (const report::EnergyShare& share : report::EnergySharesOf(s))
        parts[share.name] = share.energy;
      entry["energy_parts"] = std::move(parts);
      entry["directory"] = AlphaDirectoryName(s.scenario.alpha);
      const Verification* v = front.verification_of(i);
      if (v != nullptr) {
        entry["verified"] = v->verified();
        if (!v->verified()) entry["verification_reason"] = v->reason;
      }
    }
    highlighted.push_back(std::move(entry));
  }
  json["highlighted"] = std::move(highlighted);
  pareto::Json tradeoffs = pareto::Json::array();
  for (const Tradeoff& t : front.tradeoffs) {
    tradeoffs.push_back({{"alpha", t.alpha},
                         {"reference_alpha", t.reference_alpha},
                         {"energy_saving", t.energy_saving},
                         {"energy_saving_percent", t.energy_saving_percent},
                         {"time_increase_percent", t.time_increase_percent},
                         {"sentence", t.Sentence()}});
  }
  json["tradeoffs"] = std::move(tradeoffs);
  return json.dump(indent, ' ', false, pareto::Json::error_handler_t::replace);
}

namespace {

// Each converged highlight's grid energy by part (EnergySharesOf), as the energy_shares figure
// draws it, with each part's share of what the grid delivers (when that is > 0).
std::string EnergyPartsMarkdown(const ParetoFront& front, const util::Unit& unit) {
  using util::Format;
  std::string md = Format("\n## Where the energy goes\n\nEach part of E(x_end) [%s], and its "
                          "share of it; they add up to E(x_end).\n\n", unit.name);
  for (const Solution& s : front.highlighted) {
    if (!s.summary.converged()) continue;
    const double total = s.energy_total();
    md += "- alpha = " + AlphaLabel(s.scenario.alpha) + ":";
    const char* separator = " ";
    for (const report::EnergyShare& share : report::EnergySharesOf(s)) {
      md += separator + share.name + " " + util::FormatNumberIn(share.energy, unit);
      if (total > 0) md += Format(" (%.1f %%)", 100.0 * share.energy / total);
      separator = ", ";
    }
    md += "\n";
  }
  return md;
}

}  // namespace

std::string TradeoffToMarkdown(const ParetoFront& front) {
  using util::Format;
  const util::Unit unit = pareto::HighlightedEnergyUnit(front);
  const auto energy = [&unit](double joules) { return util::FormatNumberIn(joules, unit); };
  std::string md = "# Time against energy: " + front.scenario.name + "\n\n";
  md += Format("%d alphas, %d converged; %s.\n\n", static_cast<int>(front.points.size()),
               front.converged_count(), DiscretizationLabel(front.scenario.discretization).c_str());
  md += Format("## Highlighted solutions\n\n| alpha | final time [s] | E(x_end) [%s] | E_T [%s] | "
               "E_H [%s] | drive replay |\n|---|---|---|---|---|---|\n", unit.name, unit.name,
               unit.name);
  bool any_not_verified = false;
  for (size_t i = 0; i < front.highlighted.size(); ++i) {
    const Solution& s = front.highlighted[i];
    if (!s.summary.converged()) {
      md += Format("| %s | %s | | | | |\n", AlphaLabel(s.scenario.alpha).c_str(),
                   ToString(s.summary.status));
      continue;
    }
    const Verification* v = front.verification_of(i);
    const bool not_verified = v != nullptr && !v->verified();
    any_not_verified = any_not_verified || not_verified;
    const char* mark = not_verified ? " *" : "";  // on every number the crane does not bear out
    md += Format("| %s | %.4f%s | %s%s | %s%s | %s%s | %s |\n",
                 AlphaLabel(s.scenario.alpha).c_str(), s.final_time, mark,
                 energy(s.energy_total()).c_str(), mark, energy(s.energy_trolley).c_str(), mark,
                 energy(s.energy_hoist).c_str(), mark,
                 v == nullptr ? "not run" : not_verified ? "**NOT verified**" : "verified");
  }
  if (any_not_verified) {
    md += "\n\\* NOT verified: the drive replay does not bear this plan out (see the "
          "verification in its alpha-*/solution.json), so its time and energy are the plan's, "
          "not what the crane does.\n";
  }
  md += EnergyPartsMarkdown(front, unit);
  md += "\n## Trade-offs\n\n";
  if (front.tradeoffs.empty()) md += "Fewer than two highlighted solutions converged.\n";
  for (const Tradeoff& t : front.tradeoffs)
    md += "- " + t.Sentence() + front.NotVerifiedNote(t) + ".\n";
  if (!front.tradeoffs.empty()) {
    md += Format("\n| alpha | against alpha | energy saved [%s] | energy saved [%% of abs(E_ref)] "
                 "| time added [%%] |\n|---|---|---|---|---|\n", unit.name);
    for (const Tradeoff& t : front.tradeoffs) {
      const char* mark = front.NotVerifiedNote(t).empty() ? "" : " *";
      md += Format("| %s | %s | %s%s | %.1f%s | %.1f%s |\n", AlphaLabel(t.alpha).c_str(),
                   AlphaLabel(t.reference_alpha).c_str(), energy(t.energy_saving).c_str(), mark,
                   t.energy_saving_percent, mark, t.time_increase_percent, mark);
    }
  }
  return md;
}

bool WriteParetoResults(const std::string& directory, const ParetoFront& front,
                        std::string* error) {
  if (!CreateOutputDirectory(directory, error)) return false;
  const std::filesystem::path folder = directory.empty() ? "." : directory;
  for (size_t i = 0; i < front.highlighted.size(); ++i) {
    const Solution& s = front.highlighted[i];
    if (!s.summary.converged()) continue;
    if (!WriteSolution((folder / AlphaDirectoryName(s.scenario.alpha)).string(), s,
                       front.verification_of(i), error))
      return false;
  }
  // pareto.json last: when it is there, everything it points to is complete.
  return WriteFileAtomically((folder / "pareto.csv").string(), ParetoToCsv(front), error) &&
         WriteFileAtomically((folder / "tradeoff.md").string(), TradeoffToMarkdown(front),
                             error) &&
         WriteFileAtomically((folder / "pareto.json").string(), ParetoToJson(front) + "\n",
                             error);
}

}  // namespace stsopt
