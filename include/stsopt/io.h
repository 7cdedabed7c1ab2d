// Reading scenarios and writing solutions (JSON and CSV).
#pragma once

#include <string>
#include <vector>

#include "stsopt/convergence.h"
#include "stsopt/pareto.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"

namespace stsopt {

// Parses a scenario from JSON text. Unknown or missing fields, wrong types and non-finite
// numbers are errors; `discretization` (and each of its fields), `limits.clearance` and `alpha`
// are optional. The result is also checked with Scenario::IsValid. On failure returns false and
// names the field in *error.
bool ParseScenario(const std::string& json_text, Scenario* scenario, std::string* error);

// "paper" gives the built-in scenario; anything else is read as a file path.
bool LoadScenario(const std::string& name_or_path, Scenario* scenario, std::string* error);

// The names LoadScenario knows without a file: "paper" and the real-scale presets.
std::vector<std::string> BuiltInScenarioNames();

// The scenario in the schema ParseScenario reads.
std::string ScenarioToJson(const Scenario& scenario, int indent = 2);

// The trajectory's column names, in the order of solution.json and trajectory.csv.
const char* const* TrajectoryColumns(int* count);

// solution.json: status, objective, final time, energies, timing, scenario, the verification
// (null when `verification` is nullptr, i.e. not verified), the trajectory, and the NLP's
// primal and dual point ("nlp_solution"). The README documents every field.
std::string SolutionToJson(const Solution& solution, const Verification* verification,
                           int indent = 2);
std::string SolutionToJson(const Solution& solution, int indent = 2);  // "verification": null
std::string TrajectoryToCsv(const Solution& solution);

// Writes DIR/solution.json and DIR/trajectory.csv, creating DIR; each file appears whole or
// not at all (written beside, flushed to disk, then renamed). trajectory.csv goes first, and
// solution.json records its SHA-256, so an interrupted write leaves the old pair or a pair that
// ReadSolution refuses, never one it takes for matching. Only a converged solution is written.
bool WriteSolution(const std::string& directory, const Solution& solution,
                   const Verification* verification, std::string* error);
bool WriteSolution(const std::string& directory, const Solution& solution, std::string* error);

// pareto.csv: one row per alpha (ascending): alpha, status, final_time, energy_trolley,
// energy_hoist, energy_total, objective, iterations, wall_s, dominated, start, warm_start_alpha.
std::string ParetoToCsv(const ParetoFront& front);
// pareto.json: the same points, the highlighted solutions' end energy and time, the
// trade-offs between them, and how the sweep ran.
std::string ParetoToJson(const ParetoFront& front, int indent = 2);
// tradeoff.md: the trade-offs in words and as a table.
std::string TradeoffToMarkdown(const ParetoFront& front);
// The folder of the highlighted alpha: "alpha-0.50".
std::string AlphaDirectoryName(double alpha);

// Writes DIR/pareto.csv, DIR/pareto.json, DIR/tradeoff.md and, for every converged
// highlighted alpha, DIR/alpha-X.XX/{solution.json, trajectory.csv}; each file atomically.
bool WriteParetoResults(const std::string& directory, const ParetoFront& front,
                        std::string* error);

// Replaces DIR/solution.json alone, atomically (e.g. with a new verification); DIR must exist.
// It records the SHA-256 of TrajectoryToCsv(solution): DIR/trajectory.csv must already be that
// (as it is for a solution that ReadSolution read from DIR, unless DIR's files are from before
// the phase column: WriteSolution then writes both).
bool WriteSolutionJson(const std::string& directory, const Solution& solution,
                       const Verification* verification, std::string* error);

// DIR/solution.json and DIR/trajectory.csv, as the functions here spell them.
std::string SolutionJsonPath(const std::string& directory);
std::string TrajectoryCsvPath(const std::string& directory);
// The folder a path to a solution names: its folder when it names a solution.json file ("."
// for a bare name), else the path itself (a solution's folder, or a pareto folder of them).
// What `stsopt verify --write` writes, so what it locks.
std::string SolutionFolderOf(const std::string& path);

// Reads a solution.json written by SolutionToJson back: the scenario (through ParseScenario,
// so it must still validate), the summary, final time, energies and the NLP point, whose sizes
// must fit the scenario's transcription. The trajectory is rebuilt from nlp_solution.x and
// must agree with the file's (whose numbers are kept), and trajectory_csv_sha256 must be that
// of its CSV; the "verification" object is not read (Verify recomputes it). A file written
// before the time phases (issue 9), without the trajectory's "phase" column, is read too: every
// row is then the spatial phase, and the recorded SHA-256 is that of its CSV without the column.
// On failure returns false and names the field in *error.
bool ParseSolution(const std::string& json_text, Solution* solution, std::string* error);

// ParseSolution of DIR/solution.json; errors start with the file's path. DIR/trajectory.csv
// must be there and be the one solution.json records (its SHA-256), else it is refused.
bool ReadSolution(const std::string& directory, Solution* solution, std::string* error);

// convergence.csv: one row per case, SI units, every number exact.
std::string ConvergenceToCsv(const ConvergenceStudy& study);
// convergence.md: the table in mm, mm/s and %, and the study's answers: how many intervals
// each setting needs, and whether the linear z estimates energy better than the constant one.
std::string ConvergenceToMarkdown(const ConvergenceStudy& study);
// Writes DIR/convergence.csv and DIR/convergence.md, each atomically.
bool WriteConvergenceResults(const std::string& directory, const ConvergenceStudy& study,
                             std::string* error);

// Whether `directory` could be written, without creating anything: it is a writable folder, or
// the nearest part of its path that exists is one (where the rest would be created). For a
// check before a long solve; on failure names the folder, the part at fault and the OS reason.
bool CheckOutputDirectory(const std::string& directory, std::string* error);

// CheckOutputDirectory for a folder that `solve` and `pareto` replace as a whole. An existing
// one must hold only what stsopt writes (its files, figures, alpha-*/, gnuplot/, convergence/),
// must not hold the working folder, and its parent must be writable (the new contents are made
// beside it). Creates nothing; on failure names the folder and what is in the way.
bool CheckReplaceableOutputDirectory(const std::string& directory, std::string* error);

// An output folder replaced as a whole. Begin() creates a fresh sibling DIR.tmp-XXXXXX (and
// DIR's parents); everything is written into staging(); Commit() swaps it in for DIR with one
// rename (renameat2 RENAME_EXCHANGE; two renames where the file system cannot exchange) and
// then removes the old contents. A run that stops before Commit() leaves DIR as it was; without
// Commit() the destructor removes the staging folder. A link to a folder is followed.
class StagedOutputDirectory {
 public:
  explicit StagedOutputDirectory(const std::string& directory);
  ~StagedOutputDirectory();
  StagedOutputDirectory(const StagedOutputDirectory&) = delete;
  StagedOutputDirectory& operator=(const StagedOutputDirectory&) = delete;

  bool Begin(std::string* error);
  const std::string& staging() const { return staging_; }
  bool Commit(std::string* error);

 private:
  std::string directory_;  // absolute, links resolved
  std::string shown_;      // as the user gave it, for messages
  std::string staging_;
  bool committed_ = false;
};

// Creates `directory` and its parents as needed ("" is the working folder); names the folder
// and the reason on failure.
bool CreateOutputDirectory(const std::string& directory, std::string* error);

// Writes `contents` to `path` atomically and durably: a temporary file in the same folder,
// fsync, rename, fsync of the folder. On failure names the path, the step and the OS reason.
bool WriteFileAtomically(const std::string& path, const std::string& contents, std::string* error);

}  // namespace stsopt
