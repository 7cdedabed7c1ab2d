// Reading solution.json back, for `stsopt verify` and anything else that continues from a
// written solution. Strict like the scenario reader: an error names the field and the reason.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "io/json_fields.h"
#include "io/solution_json.h"
#include "stsopt/io.h"
#include "transcription/collocation_problem.h"
#include "transcription/energy_breakdown.h"
#include "transcription/interval_duration_rows.h"
#include "transcription/resolution_bound.h"
#include "transcription/storage_outcome.h"
#include "transcription/solver_frame.h"
#include "util/enum_names.h"
#include "util/format.h"
#include "util/sha256.h"

namespace stsopt {
namespace {

using namespace io;  // the strict field readers
using util::Format;

// The shortest text that reads back as `value` (0.3, not 0.29999999999999999).
std::string Number(double value) { return Json(value).dump(); }

bool ToStatus(const std::string& text, SolveStatus* status, std::string* error) {
  if (SolveStatusFromString(text, status)) return true;
  return Fail(error, "status: unknown status \"" + text + "\" (expected one of: " +
                         util::EnumNames(AllSolveStatuses()) + ")");
}

bool ToNumbers(const Json& value, const std::string& path, std::vector<double>* numbers,
               std::string* error) {
  if (!value.is_array()) {
    return Fail(error, path + ": expected an array of numbers, got " + value.type_name());
  }
  numbers->resize(value.size());
  for (size_t i = 0; i < value.size(); ++i)
    if (!ToNumber(value[i], Index(path, i), &(*numbers)[i], error)) return false;
  return true;
}

bool ReadNumbers(const Json& object, const std::string& path, const char* key,
                 std::vector<double>* numbers, std::string* error) {
  const Json* field = nullptr;
  return FindField(object, path, key, true, &field, error) &&
         ToNumbers(*field, Join(path, key), numbers, error);
}

// The embedded scenario, through the scenario file reader, so it is checked exactly as a file.
// A solution always records its discretization; one without `phases` was written before time
// phases existed, so it is the single spatial phase, whatever today's default.
bool ReadEmbeddedScenario(const Json& root, Scenario* scenario, std::string* error) {
  const Json* field = nullptr;
  if (!FindField(root, "", "scenario", true, &field, error)) return false;
  Json recorded = *field;
  if (recorded.is_object() && recorded.contains("discretization") &&
      recorded["discretization"].is_object() && !recorded["discretization"].contains("phases"))
    recorded["discretization"]["phases"] = kSpatialPhases;
  std::string scenario_error;
  if (!ParseScenario(recorded.dump(), scenario, &scenario_error))
    return Fail(error, "scenario: " + scenario_error);
  return true;
}

// Optional: files written before the field was recorded read as the default backend.
bool ReadBackend(const Json& root, Backend* backend, std::string* error) {
  std::string name = ToString(*backend);
  if (!ReadString(root, "", "backend", &name, error, /*required=*/false)) return false;
  if (BackendFromString(name, backend)) return true;
  return Fail(error, "backend: unknown backend \"" + name + "\" (expected one of: " +
                         util::EnumNames(AllBackends()) + ")");
}

bool ReadSummary(const Json& root, Solution* solution, std::string* error) {
  SolveSummary& summary = solution->summary;
  std::string status;
  const Json *energy = nullptr, *timing = nullptr, *size = nullptr;
  return ReadString(root, "", "status", &status, error) &&
         ToStatus(status, &summary.status, error) &&
         ReadString(root, "", "solver_status", &summary.solver_status, error) &&
         ReadBackend(root, &summary.backend, error) &&
         ReadString(root, "", "message", &summary.message, error) &&
         ReadNumber(root, "", "objective", &summary.objective, error) &&
         ReadNumber(root, "", "final_time", &solution->final_time, error) &&
         ReadObject(root, "energy",
                    {"trolley", "hoist", "total", "auxiliary", "losses", "storage", "peak_power"},
                    true, &energy, error) &&
         ReadNumber(*energy, "energy", "trolley", &solution->energy_trolley, error) &&
         ReadNumber(*energy, "energy", "hoist", &solution->energy_hoist, error) &&
         // Optional: files from before the drive model (issue 12) had no auxiliaries and no
         // store. The losses and peaks are derived from the solution, so not read; the
         // store's energy is checked against the NLP point.
         ReadNumber(*energy, "energy", "auxiliary", &solution->energy_auxiliary, error, false) &&
         ReadNumber(*energy, "energy", "storage", &solution->storage.energy, error, false) &&
         ReadInteger(root, "", "iterations", &summary.iterations, error, /*required=*/true) &&
         ReadObject(root, "timing", {"wall_s", "evaluation_s", "solver_s"}, true, &timing,
                    error) &&
         ReadNumber(*timing, "timing", "wall_s", &summary.wall_time, error) &&
         ReadNumber(*timing, "timing", "evaluation_s", &summary.evaluation_time, error) &&
         ReadNumber(*timing, "timing", "solver_s", &summary.solver_time, error) &&
         ReadObject(root, "problem_size",
                    {"variables", "constraints", "jacobian_nonzeros", "hessian_nonzeros"}, true,
                    &size, error) &&
         ReadInteger(*size, "problem_size", "variables", &summary.num_variables, error, true) &&
         ReadInteger(*size, "problem_size", "constraints", &summary.num_constraints, error,
                     true) &&
         ReadInteger(*size, "problem_size", "jacobian_nonzeros", &summary.jacobian_nonzeros,
                     error, true) &&
         ReadInteger(*size, "problem_size", "hessian_nonzeros", &summary.hessian_nonzeros, error,
                     true);
}

bool ReadIterate(const Json& root, NlpIterate* iterate, std::string* error) {
  const Json* nlp = nullptr;
  return ReadObject(root, "nlp_solution",
                    {"x", "bound_multipliers_lower", "bound_multipliers_upper",
                     "constraint_multipliers"},
                    true, &nlp, error) &&
         ReadNumbers(*nlp, "nlp_solution", "x", &iterate->x, error) &&
         ReadNumbers(*nlp, "nlp_solution", "bound_multipliers_lower",
                     &iterate->bound_multipliers_lower, error) &&
         ReadNumbers(*nlp, "nlp_solution", "bound_multipliers_upper",
                     &iterate->bound_multipliers_upper, error) &&
         ReadNumbers(*nlp, "nlp_solution", "constraint_multipliers",
                     &iterate->constraint_multipliers, error);
}

// The recorded resolution bound, optional (files from before it was recorded): absent, the
// transcription's own is taken. *recorded says whether the file had it.
bool ReadResolutionBound(const Json& root, Solution* solution, bool* recorded,
                         std::string* error) {
  const Json* bound = nullptr;
  *recorded = false;
  if (!ReadObject(root, "resolution_bound", {"max_interval_periods", "automatic",
                                             "intervals_at_bound"},
                  false, &bound, error))
    return false;
  if (bound == nullptr) return true;
  const Json* periods = nullptr;
  const Json* automatic = nullptr;
  if (!FindField(*bound, "resolution_bound", "max_interval_periods", true, &periods, error) ||
      !FindField(*bound, "resolution_bound", "automatic", true, &automatic, error))
    return false;
  solution->resolution_bound = 0.0;
  if (!periods->is_null()) {
    if (!ToNumber(*periods, "resolution_bound.max_interval_periods", &solution->resolution_bound,
                  error))
      return false;
    if (!(solution->resolution_bound > 0.0))
      return Fail(error, "resolution_bound.max_interval_periods: must be > 0 sway periods, or "
                         "null for none (got " + Number(solution->resolution_bound) + ")");
  }
  if (!automatic->is_boolean())
    return Fail(error, std::string("resolution_bound.automatic: expected true or false, got ") +
                           automatic->type_name());
  solution->resolution_bound_automatic = automatic->get<bool>();
  if (!ReadInteger(*bound, "resolution_bound", "intervals_at_bound",
                   &solution->intervals_at_resolution_bound, error, true))
    return false;
  *recorded = true;
  return true;
}

// The trajectory as numbers, its columns checked against ours: all of them, or those before
// the phase column (a file from before the time phases) or before the store's columns (from
// before the DC-bus store); *count says which.
bool ReadTrajectoryRows(const Json& root, std::vector<std::vector<double>>* rows, int* count,
                        std::string* error) {
  const Json* trajectory = nullptr;
  if (!ReadObject(root, "trajectory", {"columns", "rows"}, true, &trajectory, error)) return false;
  const Json* columns = nullptr;
  const Json* array = nullptr;
  if (!FindField(*trajectory, "trajectory", "columns", true, &columns, error) ||
      !FindField(*trajectory, "trajectory", "rows", true, &array, error))
    return false;
  const char* const* names = TrajectoryColumns(count);
  Json expected = Json::array();
  for (int i = 0; i < *count; ++i) expected.push_back(names[i]);
  const auto first = [&expected](int columns) {
    return Json(expected.begin(), expected.begin() + columns);
  };
  if (*columns == first(kColumnsBeforePhase)) {
    *count = kColumnsBeforePhase;
  } else if (*columns == first(kColumnsBeforeStorage)) {
    *count = kColumnsBeforeStorage;
  } else if (*columns != expected) {
    return Fail(error, "trajectory.columns: expected " + expected.dump() + ", got " +
                           columns->dump());
  }
  if (!array->is_array()) {
    return Fail(error, std::string("trajectory.rows: expected an array, got ") +
                           array->type_name());
  }
  rows->resize(array->size());
  for (size_t i = 0; i < array->size(); ++i) {
    const std::string path = Index("trajectory.rows", i);
    if (!ToNumbers((*array)[i], path, &(*rows)[i], error)) return false;
    if ((*rows)[i].size() != static_cast<size_t>(*count)) {
      return Fail(error, Format("%s: expected %d numbers, one per column, got %zu", path.c_str(),
                                *count, (*rows)[i].size()));
    }
  }
  return true;
}

// Recomputed from the same doubles by the same code the values agree exactly; the tolerance
// only forgives a different compiler's rounding.
bool Agrees(double stored, double recomputed) {
  return std::fabs(stored - recomputed) <= 1e-12 * std::max(1.0, std::fabs(recomputed));
}

// The multipliers may be empty: a solver that gives none still gives a replayable x.
bool CheckSize(const std::vector<double>& values, const char* field, size_t expected,
               const char* what, bool may_be_empty, const Discretization& discretization,
               std::string* error) {
  if (values.size() == expected || (may_be_empty && values.empty())) return true;
  return Fail(error, Format("nlp_solution.%s: holds %zu numbers, the scenario's transcription "
                            "(%s) has %zu %s",
                            field, values.size(), DiscretizationLabel(discretization).c_str(),
                            expected, what));
}

// A warm start takes the primal and dual point, or the primal point alone: some multipliers
// without the others start neither.
bool CheckMultipliersAllOrNone(const NlpIterate& iterate, std::string* error) {
  const std::pair<const char*, const std::vector<double>*> arrays[] = {
      {"bound_multipliers_lower", &iterate.bound_multipliers_lower},
      {"bound_multipliers_upper", &iterate.bound_multipliers_upper},
      {"constraint_multipliers", &iterate.constraint_multipliers}};
  const char* given = nullptr;
  for (const auto& [name, values] : arrays)
    if (!values->empty()) given = name;
  if (given == nullptr) return true;
  for (const auto& [name, values] : arrays) {
    if (values->empty()) {
      return Fail(error, Format("nlp_solution.%s: empty, but %s is not; give all three "
                                "multiplier arrays, or none (a primal-only point)", name, given));
    }
  }
  return true;
}

// The NLP point must be one of the scenario's transcription, and everything derived from it
// (final time, energies, trajectory) must be what it gives: a stored solution is replayed from
// x, so a file whose summary says something else would report on a solution it does not hold.
// Sets the trajectory from x, which also gives the fields the file does not hold (interval).
bool CheckAgainstTranscription(const std::vector<std::vector<double>>& rows,
                               bool bound_recorded, Solution* read, std::string* error) {
  const Solution& solution = *read;
  // nlp_solution is in the solver's frame, the trajectory in the scenario's (solver_frame.h).
  const transcription::SolverFrame frame(solution.scenario);
  const transcription::CollocationProblem problem(frame.scenario());
  const size_t n = problem.num_variables(), m = problem.num_constraints();
  const NlpIterate& iterate = solution.iterate;
  const SolveSummary& summary = solution.summary;
  const Discretization& discretization = solution.scenario.discretization;
  if (!CheckSize(iterate.x, "x", n, "variables", false, discretization, error) ||
      !CheckSize(iterate.bound_multipliers_lower, "bound_multipliers_lower", n, "variables", true,
                 discretization, error) ||
      !CheckSize(iterate.bound_multipliers_upper, "bound_multipliers_upper", n, "variables", true,
                 discretization, error) ||
      !CheckSize(iterate.constraint_multipliers, "constraint_multipliers", m, "constraints", true,
                 discretization, error) ||
      !CheckMultipliersAllOrNone(iterate, error))
    return false;
  if (static_cast<size_t>(summary.num_variables) != n ||
      static_cast<size_t>(summary.num_constraints) != m) {
    return Fail(error, Format("problem_size: %d variables and %d constraints, the scenario's "
                              "transcription has %zu and %zu", summary.num_variables,
                              summary.num_constraints, n, m));
  }
  const double* x = iterate.x.data();
  const auto differs = [&](const std::string& field, double stored, double recomputed) {
    return Fail(error, field + ": " + Number(stored) + ", but nlp_solution.x gives " +
                           Number(recomputed));
  };
  const double final_time = problem.FinalTime(x);
  if (!Agrees(solution.final_time, final_time))
    return differs("final_time", solution.final_time, final_time);
  const double trolley = problem.FinalEnergy(x, model::kTrolleyDrive);
  if (!Agrees(solution.energy_trolley, trolley))
    return differs("energy.trolley", solution.energy_trolley, trolley);
  const double hoist = problem.FinalEnergy(x, model::kHoistDrive);
  if (!Agrees(solution.energy_hoist, hoist))
    return differs("energy.hoist", solution.energy_hoist, hoist);
  const double auxiliary = solution.scenario.drives.auxiliary_power * final_time;
  if (!Agrees(solution.energy_auxiliary, auxiliary))
    return differs("energy.auxiliary", solution.energy_auxiliary, auxiliary);
  const double storage = transcription::StorageOf(problem, x).energy;
  if (!Agrees(solution.storage.energy, storage))
    return differs("energy.storage", solution.storage.energy, storage);
  // The bound is part of the transcription (its rows): the file's must be the one it builds.
  const double bound = problem.scenario().discretization.max_interval_periods.value_or(0.0);
  const bool automatic = transcription::HasAutomaticResolutionBound(frame.scenario());
  const int at_bound = transcription::IntervalsAtDurationBound(problem, x);
  if (bound_recorded) {
    if (solution.resolution_bound != bound) {
      return Fail(error, "resolution_bound.max_interval_periods: " +
                             (solution.resolution_bound > 0.0 ? Number(solution.resolution_bound)
                                                              : std::string("null")) +
                             ", but the scenario's transcription has " +
                             (bound > 0.0 ? Number(bound) : std::string("none")));
    }
    if (solution.resolution_bound_automatic != automatic) {
      return Fail(error, std::string("resolution_bound.automatic: ") +
                             (automatic ? "false" : "true") + ", but the scenario's bound is " +
                             (automatic ? "the automatic one" : "not the automatic one"));
    }
    if (solution.intervals_at_resolution_bound != at_bound) {
      return Fail(error, Format("resolution_bound.intervals_at_bound: %d, but nlp_solution.x "
                                "gives %d", solution.intervals_at_resolution_bound, at_bound));
    }
  }
  read->resolution_bound = bound;
  read->resolution_bound_automatic = automatic;
  read->intervals_at_resolution_bound = at_bound;

  std::vector<TrajectoryPoint> trajectory = frame.Trajectory(problem, x);
  if (rows.size() != trajectory.size()) {
    return Fail(error, Format("trajectory.rows: %zu rows, but nlp_solution.x gives %zu",
                              rows.size(), trajectory.size()));
  }
  const char* const* names = TrajectoryColumns(nullptr);
  const int count = rows.empty() ? 0 : static_cast<int>(rows[0].size());
  if (count == kColumnsBeforePhase && problem.timed_ends()) {
    return Fail(error, "trajectory.columns: no \"phase\" column (a file from before the time "
                       "phases, all spatial), but scenario.discretization.phases is \"" +
                           discretization.phases + "\"");
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    const std::vector<double> expected = io::TrajectoryRow(trajectory[i]);
    for (int c = 0; c < count; ++c) {
      if (!Agrees(rows[i][c], expected[c])) {
        return differs(Format("trajectory.rows[%zu][%d] (%s)", i, c, names[c]), rows[i][c],
                       expected[c]);
      }
    }
  }
  // The file's own numbers, not the recomputed ones: they are what trajectory.csv holds, to the
  // bit, so that the pair's SHA-256 can be checked exactly (x still gives `interval`).
  for (size_t i = 0; i < rows.size(); ++i) io::SetTrajectoryRow(rows[i], &trajectory[i]);
  read->trajectory = std::move(trajectory);
  read->losses = transcription::LossesOf(problem, x);  // derived, so recomputed
  read->power_peaks = transcription::PeaksOf(problem, x);
  read->storage = transcription::StorageOf(problem, x);
  return true;
}

bool IsSha256Hex(const std::string& text) {
  return text.size() == 64 && text.find_first_not_of("0123456789abcdef") == std::string::npos;
}

// The recorded SHA-256 of trajectory.csv must be that of the file's own trajectory: a reader
// of the pair can then trust either file's copy.
bool CheckTrajectoryDigest(const std::string& recorded, const Solution& solution, int columns,
                           std::string* error) {
  if (!IsSha256Hex(recorded)) {
    return Fail(error, "trajectory_csv_sha256: expected 64 lowercase hex digits, got \"" +
                           recorded + "\"");
  }
  const std::string digest = io::TrajectoryCsvSha256(solution, columns);
  if (recorded == digest) return true;
  return Fail(error, "trajectory_csv_sha256: " + recorded + ", but the trajectory gives " +
                         digest);
}

// *columns: how many trajectory columns the file holds (kColumnsBeforePhase for an old one).
bool ReadSolutionDocument(const Json& root, Solution* solution, int* columns,
                          std::string* error) {
  if (!CheckObject(root, "",
                   {"status", "solver_status", "backend", "message", "alpha", "objective", "final_time",
                    "resolution_bound", "energy", "storage", "iterations", "timing", "problem_size", "scenario",
                    "verification",
                    "trajectory_csv_sha256", "trajectory", "nlp_solution"},
                   error) ||
      !ReadEmbeddedScenario(root, &solution->scenario, error) ||
      !ReadSummary(root, solution, error)) {
    return false;
  }
  // Written twice (for people, and as part of the scenario); they must not contradict.
  double alpha = 0.0;
  if (!ReadNumber(root, "", "alpha", &alpha, error)) return false;
  if (alpha != solution->scenario.alpha) {
    return Fail(error, "alpha: " + Number(alpha) + " differs from scenario.alpha (" +
                           Number(solution->scenario.alpha) + ")");
  }
  double total = 0.0;
  if (!ReadNumber(*root.find("energy"), "energy", "total", &total, error)) return false;
  if (!Agrees(total, solution->energy_total())) {
    return Fail(error, "energy.total: " + Number(total) +
                           " is not trolley + hoist + auxiliary + storage (" +
                           Number(solution->energy_total()) + ")");
  }
  // Derived from the solution and recomputed by Verify, so not read: an object or null will do.
  const Json* verification = nullptr;
  if (!FindField(root, "", "verification", false, &verification, error)) return false;
  if (verification != nullptr && !verification->is_object() && !verification->is_null()) {
    return Fail(error, std::string("verification: expected an object or null, got ") +
                           verification->type_name());
  }
  std::string digest;
  std::vector<std::vector<double>> rows;
  bool bound_recorded = false;
  return ReadResolutionBound(root, solution, &bound_recorded, error) &&
         ReadString(root, "", "trajectory_csv_sha256", &digest, error) &&
         ReadIterate(root, &solution->iterate, error) &&
         ReadTrajectoryRows(root, &rows, columns, error) &&
         CheckAgainstTranscription(rows, bound_recorded, solution, error) &&
         CheckTrajectoryDigest(digest, *solution, *columns, error);
}

bool ParseSolutionColumns(const std::string& json_text, Solution* solution, int* columns,
                          std::string* error) {
  Json document;
  if (!ParseDocument(json_text, &document, error)) return false;
  Solution parsed;
  if (!ReadSolutionDocument(document, &parsed, columns, error)) return false;
  *solution = std::move(parsed);
  return true;
}

}  // namespace

bool ParseSolution(const std::string& json_text, Solution* solution, std::string* error) {
  int columns = 0;
  return ParseSolutionColumns(json_text, solution, &columns, error);
}

bool ReadSolution(const std::string& directory, Solution* solution, std::string* error) {
  const std::string path = SolutionJsonPath(directory);
  std::string text;
  if (!ReadTextFile(path, "solution file", &text, error)) return false;
  std::string parse_error;
  Solution read;
  int columns = 0;
  if (!ParseSolutionColumns(text, &read, &columns, &parse_error))
    return Fail(error, path + ": " + parse_error);
  // The pair is written one file after the other; a crash in between, or a file copied from
  // another run, leaves a trajectory.csv that is not this solution's.
  const std::string csv_path = TrajectoryCsvPath(directory);
  std::string csv;
  if (!ReadTextFile(csv_path, "trajectory file", &csv, error)) return false;
  const std::string recorded = io::TrajectoryCsvSha256(read, columns);
  const std::string digest = util::Sha256Hex(csv);
  if (digest != recorded) {
    return Fail(error, csv_path + ": not the trajectory of " + path + " (SHA-256 " + digest +
                           ", solution.json records " + recorded +
                           "): the pair is from two runs, or a write was interrupted; solve "
                           "again");
  }
  *solution = std::move(read);
  return true;
}

}  // namespace stsopt
