// The solve's outputs: solution.json (summary, scenario, verification, trajectory and the NLP
// point) and trajectory.csv.
#include <array>
#include <cstdio>
#include <filesystem>
#include <iterator>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/solution_json.h"
#include "io/verification_json.h"
#include "stsopt/io.h"
#include "util/format.h"
#include "util/sha256.h"

namespace stsopt {

namespace {

using Ordered = nlohmann::ordered_json;  // keeps the documented field order

struct Column {
  const char* name;
  double TrajectoryPoint::*field;
};

// One table for both files, so their columns cannot drift apart.
constexpr Column kColumns[] = {
    {"x_p", &TrajectoryPoint::x_p},
    {"t", &TrajectoryPoint::t},
    {"dx_p", &TrajectoryPoint::dx_p},
    {"y_p", &TrajectoryPoint::y_p},
    {"dy_p", &TrajectoryPoint::dy_p},
    {"l", &TrajectoryPoint::l},
    {"dl", &TrajectoryPoint::dl},
    {"theta", &TrajectoryPoint::theta},
    {"dtheta", &TrajectoryPoint::dtheta},
    {"E_T", &TrajectoryPoint::E_T},
    {"E_H", &TrajectoryPoint::E_H},
    {"F_T", &TrajectoryPoint::F_T},
    {"F_H", &TrajectoryPoint::F_H},
    {"P_T", &TrajectoryPoint::P_T},
    {"P_H", &TrajectoryPoint::P_H},
    {"z_T", &TrajectoryPoint::z_T},
    {"z_H", &TrajectoryPoint::z_H},
    {"stack_height", &TrajectoryPoint::stack_height},
    {"clearance", &TrajectoryPoint::clearance},
    {"trolley_speed", &TrajectoryPoint::trolley_speed},
    {"P_grid", &TrajectoryPoint::P_grid},
    {"phase", &TrajectoryPoint::phase},
    {"P_storage", &TrajectoryPoint::P_storage},
    {"SOC", &TrajectoryPoint::SOC},
};
constexpr int kNumColumns = sizeof(kColumns) / sizeof(kColumns[0]);
static_assert(kNumColumns == io::kTrajectoryColumns && kColumns[io::kColumnsBeforePhase].field ==
                                                        &TrajectoryPoint::phase,
              "files from before the time phases hold the columns before phase, files from "
              "before the store those before P_storage");

// What the grid delivers and where it goes (README, "Output files"). `storage` is the net bus
// energy into the DC-bus store (0 without one); `total` counts it, and `without_storage` (only
// with a store) is the same trajectory's bus demand alone.
Ordered EnergyJson(const Solution& solution) {
  const PowerPeaks peaks = PeakPowersOf(solution);
  const EnergyLosses& losses = solution.losses;
  return {{"trolley", solution.energy_trolley},
          {"hoist", solution.energy_hoist},
          {"total", solution.energy_total()},
          {"auxiliary", solution.energy_auxiliary},
          {"losses",
           {{"copper", losses.copper},
            {"friction", losses.friction},
            {"conversion", losses.conversion}}},
          {"storage", solution.storage.energy},
          {"peak_power",
           {{"trolley", peaks.trolley_grid}, {"hoist", peaks.hoist_grid}, {"grid", peaks.grid}}}};
}

// The store's account (only with drives.storage): the final charge is the next move's
// drives.storage.initial_charge.
Ordered StorageJson(const Solution& solution) {
  const StorageOutcome& storage = solution.storage;
  return {{"initial_charge", storage.initial_charge},
          {"final_charge", storage.final_charge},
          {"lowest_charge", storage.lowest_charge},
          {"highest_charge", storage.highest_charge},
          {"loss", storage.Loss()},
          {"without_storage",
           {{"energy", solution.EnergyWithoutStorage()},
            {"peak_power", PeakPowersOf(solution).grid_without_storage}}}};
}

// Every double reads back exactly, in as few digits as that takes.
void AppendNumber(double value, std::string* out) { *out += util::ExactNumber(value); }

}  // namespace

namespace io {

std::vector<double> TrajectoryRow(const TrajectoryPoint& point) {
  std::vector<double> row;
  row.reserve(kNumColumns);
  for (const Column& column : kColumns) row.push_back(point.*column.field);
  return row;
}

void SetTrajectoryRow(const std::vector<double>& row, TrajectoryPoint* point) {
  // A row from before the phase column: the paper's one spatial phase throughout.
  if (static_cast<int>(row.size()) == kColumnsBeforePhase)
    point->phase = 1.0;  // the spatial phase (TrajectoryPoint::phase)
  for (int i = 0; i < kNumColumns && i < static_cast<int>(row.size()); ++i)
    point->*kColumns[i].field = row[i];
}

std::string TrajectoryCsvSha256(const Solution& solution, int columns) {
  return util::Sha256Hex(TrajectoryToCsv(solution, columns));
}

std::string TrajectoryToCsv(const Solution& solution, int columns) {
  std::string csv;
  for (int i = 0; i < columns; ++i) {
    if (i > 0) csv += ',';
    csv += kColumns[i].name;
  }
  csv += '\n';
  for (const TrajectoryPoint& point : solution.trajectory) {
    for (int i = 0; i < columns; ++i) {
      if (i > 0) csv += ',';
      AppendNumber(point.*kColumns[i].field, &csv);
    }
    csv += '\n';
  }
  return csv;
}

}  // namespace io

const char* const* TrajectoryColumns(int* count) {
  static const std::array<const char*, kNumColumns> names = [] {
    std::array<const char*, kNumColumns> column_names{};
    for (int i = 0; i < kNumColumns; ++i) column_names[i] = kColumns[i].name;
    return column_names;
  }();
  if (count != nullptr) *count = kNumColumns;
  return names.data();
}

std::string SolutionToJson(const Solution& solution, int indent) {
  return SolutionToJson(solution, nullptr, indent);
}

std::string SolutionToJson(const Solution& solution, const Verification* verification,
                           int indent) {
  const SolveSummary& summary = solution.summary;
  Ordered columns = Ordered::array();
  for (const Column& column : kColumns) columns.push_back(column.name);
  Ordered rows = Ordered::array();
  for (const TrajectoryPoint& point : solution.trajectory) {
    Ordered row = Ordered::array();
    for (const Column& column : kColumns) row.push_back(point.*column.field);
    rows.push_back(std::move(row));
  }
  // The NLP's primal and dual point: what `stsopt verify` replays, and a warm start later.
  const NlpIterate& iterate = solution.iterate;
  const std::pair<const char*, const std::vector<double>*> nlp_vectors[] = {
      {"x", &iterate.x},
      {"bound_multipliers_lower", &iterate.bound_multipliers_lower},
      {"bound_multipliers_upper", &iterate.bound_multipliers_upper},
      {"constraint_multipliers", &iterate.constraint_multipliers}};

  Ordered json;
  json["status"] = ToString(summary.status);
  json["solver_status"] = summary.solver_status;
  json["backend"] = ToString(summary.backend);
  json["message"] = summary.message;
  json["alpha"] = solution.scenario.alpha;
  json["objective"] = summary.objective;
  json["final_time"] = solution.final_time;
  // The bound the NLP had on every interval (null for none), whether the solve chose it
  // (no `objective` block at crane scale) or the scenario did, and how many intervals it holds.
  json["resolution_bound"] = {
      {"max_interval_periods",
       solution.resolution_bound > 0.0 ? Ordered(solution.resolution_bound) : Ordered(nullptr)},
      {"automatic", solution.resolution_bound_automatic},
      {"intervals_at_bound", solution.intervals_at_resolution_bound}};
  json["energy"] = EnergyJson(solution);
  if (solution.scenario.drives.storage) json["storage"] = StorageJson(solution);
  json["iterations"] = summary.iterations;
  json["timing"] = {{"wall_s", summary.wall_time},
                    {"evaluation_s", summary.evaluation_time},
                    {"solver_s", summary.solver_time}};
  json["problem_size"] = {{"variables", summary.num_variables},
                          {"constraints", summary.num_constraints},
                          {"jacobian_nonzeros", summary.jacobian_nonzeros},
                          {"hessian_nonzeros", summary.hessian_nonzeros}};
  // Exactly the scenario file schema, so the solution's scenario can be fed back in.
  json["scenario"] = Ordered::parse(ScenarioToJson(solution.scenario, -1));
  // null rather than absent when not verified (--no-verify), so a reader need not guess.
  json["verification"] =
      verification != nullptr ? io::VerificationJson(*verification) : Ordered(nullptr);
  // Ties the pair: trajectory.csv is replaced before solution.json, so a crash in between
  // leaves a trajectory.csv that does not hash to this, which the reader refuses.
  json["trajectory_csv_sha256"] = io::TrajectoryCsvSha256(solution);
  const auto dump = [](const Ordered& value, int spaces) {
    return value.dump(spaces, ' ', false, Ordered::error_handler_t::replace);
  };
  if (indent < 0) {
    json["trajectory"] = {{"columns", std::move(columns)}, {"rows", std::move(rows)}};
    Ordered nlp;
    for (const auto& [name, values] : nlp_vectors) nlp[name] = *values;
    json["nlp_solution"] = std::move(nlp);
    return dump(json, indent);
  }
  // The trajectory and the NLP point go last, a trajectory row or a whole NLP vector per line:
  // nlohmann would put every number on a line of its own, some 10000 lines for the paper's grid.
  std::string text = dump(json, indent);
  text.erase(text.size() - 2);  // the closing "\n}"
  const std::string pad(indent, ' ');
  const std::string pad2 = pad + pad;
  text += ",\n" + pad + "\"trajectory\": {\n" + pad2 + "\"columns\": " + dump(columns, -1) +
          ",\n" + pad2 + "\"rows\": [";
  for (size_t i = 0; i < rows.size(); ++i) {
    text += (i == 0 ? "\n" : ",\n") + pad2 + pad + dump(rows[i], -1);
  }
  text += (rows.empty() ? "]\n" : "\n" + pad2 + "]\n") + pad + "},\n";
  text += pad + "\"nlp_solution\": {";
  for (size_t i = 0; i < std::size(nlp_vectors); ++i) {
    text += std::string(i == 0 ? "\n" : ",\n") + pad2 + "\"" + nlp_vectors[i].first +
            "\": " + dump(Ordered(*nlp_vectors[i].second), -1);
  }
  text += "\n" + pad + "}\n}";
  return text;
}

std::string TrajectoryToCsv(const Solution& solution) {
  return io::TrajectoryToCsv(solution, kNumColumns);
}

bool WriteSolution(const std::string& directory, const Solution& solution, std::string* error) {
  return WriteSolution(directory, solution, nullptr, error);
}

bool WriteSolution(const std::string& directory, const Solution& solution,
                   const Verification* verification, std::string* error) {
  const auto fail = [&](const std::string& message) {
    if (error != nullptr) *error = message;
    return false;
  };
  // A failed solve must never leave behind something that looks like a solution.
  if (!solution.summary.converged()) {
    return fail(std::string("not writing a solution: the solve did not converge (status ") +
                ToString(solution.summary.status) + ")");
  }
  if (!CreateOutputDirectory(directory, error)) return false;
  // The CSV first, then the solution.json that records its SHA-256: an interrupted write
  // leaves the old pair, or a new trajectory.csv that the old solution.json does not name.
  return WriteFileAtomically(TrajectoryCsvPath(directory), TrajectoryToCsv(solution), error) &&
         WriteSolutionJson(directory, solution, verification, error);
}

bool WriteSolutionJson(const std::string& directory, const Solution& solution,
                       const Verification* verification, std::string* error) {
  return WriteFileAtomically(SolutionJsonPath(directory),
                             SolutionToJson(solution, verification) + "\n", error);
}

std::string SolutionJsonPath(const std::string& directory) {
  return (std::filesystem::path(directory.empty() ? "." : directory) / "solution.json").string();
}

std::string TrajectoryCsvPath(const std::string& directory) {
  return (std::filesystem::path(directory.empty() ? "." : directory) / "trajectory.csv").string();
}

std::string SolutionFolderOf(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ignored;
  const fs::path given(path);
  if (given.filename() == "solution.json" && fs::is_regular_file(given, ignored))
    return given.has_parent_path() ? given.parent_path().string() : ".";
  return path;
}

}  // namespace stsopt
