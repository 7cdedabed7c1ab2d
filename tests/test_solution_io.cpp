// Reading solution.json back (ReadSolution, ParseSolution): the round trip keeps every number,
// and every bad file is refused with the field named.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "stsopt/io.h"
#include "stsopt/scenario.h"
#include "stsopt/solve.h"
#include "stsopt/verify.h"
#include "util/format.h"
#include "util/sha256.h"

namespace stsopt {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

// The paper at N = 10 (a tenth of a second), solved once for every test here.
const Solution& PaperSolution() {
  static const Solution solution = [] {
    Scenario scenario = PaperScenario(kSpatialPhases);
    scenario.discretization.intervals = 10;
    return Solve(scenario, SolveOptions{});
  }();
  return solution;
}

// Another solution of the same grid, as a second run into the same folder would write.
const Solution& FasterSolution() {
  static const Solution solution = [] {
    Scenario scenario = PaperScenario(kSpatialPhases);
    scenario.discretization.intervals = 10;
    scenario.alpha = 0.9;
    return Solve(scenario, SolveOptions{});
  }();
  return solution;
}

// A slow move under the automatic resolution bound: the 40 t case without an `objective`
// block at alpha 0.1, N 20 (measured: 186 iterations, 5 s, 10 intervals at the bound).
const Solution& BoundedSolution() {
  static const Solution solution = [] {
    Scenario scenario;
    std::string error;
    EXPECT_TRUE(LoadScenario(STSOPT_SOURCE_DIR "/tests/data/real40t-unit.json", &scenario, &error))
        << error;
    scenario.alpha = 0.1;
    scenario.discretization.intervals = 20;
    return Solve(scenario, SolveOptions{});
  }();
  return solution;
}

const Verification& PaperVerification() {
  static const Verification verification = Verify(PaperSolution());
  return verification;
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

class SolutionFile : public testing::Test {
 protected:
  void SetUp() override {
    ASSERT_TRUE(PaperSolution().summary.converged()) << PaperSolution().summary.FullReport();
    std::random_device entropy;
    directory_ = fs::temp_directory_path() / ("stsopt_test_solution_" + std::to_string(getpid()) +
                                              "_" + std::to_string(entropy()));
    ASSERT_TRUE(fs::create_directories(directory_));
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(directory_, ignored);
  }
  fs::path directory_;
};

TEST_F(SolutionFile, RoundTripKeepsEveryNumber) {
  const Solution& solved = PaperSolution();
  std::string error;
  ASSERT_TRUE(WriteSolution(directory_.string(), solved, &PaperVerification(), &error)) << error;
  Solution read;
  ASSERT_TRUE(ReadSolution(directory_.string(), &read, &error)) << error;

  // Bit for bit: the NLP point is what the replay and a warm start continue from.
  EXPECT_EQ(read.iterate.x, solved.iterate.x);
  EXPECT_EQ(read.iterate.bound_multipliers_lower, solved.iterate.bound_multipliers_lower);
  EXPECT_EQ(read.iterate.bound_multipliers_upper, solved.iterate.bound_multipliers_upper);
  EXPECT_EQ(read.iterate.constraint_multipliers, solved.iterate.constraint_multipliers);
  EXPECT_FALSE(read.iterate.constraint_multipliers.empty());
  EXPECT_EQ(ScenarioToJson(read.scenario), ScenarioToJson(solved.scenario));
  EXPECT_EQ(read.scenario.discretization.intervals, 10);
  EXPECT_EQ(read.scenario.stacks.size(), solved.scenario.stacks.size());

  const SolveSummary &a = read.summary, &b = solved.summary;
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.solver_status, b.solver_status);
  EXPECT_EQ(a.message, b.message);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.objective, b.objective);
  EXPECT_EQ(a.wall_time, b.wall_time);
  EXPECT_EQ(a.evaluation_time, b.evaluation_time);
  EXPECT_EQ(a.solver_time, b.solver_time);
  EXPECT_EQ(a.num_variables, b.num_variables);
  EXPECT_EQ(a.num_constraints, b.num_constraints);
  EXPECT_EQ(a.jacobian_nonzeros, b.jacobian_nonzeros);
  EXPECT_EQ(a.hessian_nonzeros, b.hessian_nonzeros);
  EXPECT_EQ(read.final_time, solved.final_time);
  EXPECT_EQ(read.energy_trolley, solved.energy_trolley);
  EXPECT_EQ(read.energy_hoist, solved.energy_hoist);

  ASSERT_EQ(read.trajectory.size(), solved.trajectory.size());
  EXPECT_EQ(TrajectoryToCsv(read), TrajectoryToCsv(solved));  // every column, 17 digits
  for (size_t i = 0; i < read.trajectory.size(); ++i) {       // and what only x tells
    EXPECT_EQ(read.trajectory[i].interval, solved.trajectory[i].interval) << "row " << i;
    EXPECT_EQ(read.trajectory[i].is_interval_end, solved.trajectory[i].is_interval_end)
        << "row " << i;
  }

  // Written again, with a verification of its own, it is the same file to the byte: the
  // replay of the read solution gives the same numbers as that of the solved one.
  const std::string file = ReadFile(directory_ / "solution.json");
  const Verification again = Verify(read);
  EXPECT_EQ(SolutionToJson(read, &again) + "\n", file);
  EXPECT_FALSE(again.verified());  // the paper at N = 10 hits the stack; a real report, then
}

// --- the pair solution.json + trajectory.csv ----------------------------------------------

TEST_F(SolutionFile, SolutionJsonRecordsTheSha256OfTheTrajectoryCsvBesideIt) {
  std::string error;
  ASSERT_TRUE(WriteSolution(directory_.string(), PaperSolution(), &error)) << error;
  const Json document = Json::parse(ReadFile(directory_ / "solution.json"));
  EXPECT_EQ(document.at("trajectory_csv_sha256"),
            util::Sha256Hex(ReadFile(directory_ / "trajectory.csv")));
  Solution read;
  EXPECT_TRUE(ReadSolution(directory_.string(), &read, &error)) << error;
}

// What a crash between the two renames leaves: the new trajectory.csv, the old solution.json.
TEST_F(SolutionFile, RefusesATrajectoryCsvFromAnotherRun) {
  ASSERT_TRUE(FasterSolution().summary.converged());
  std::string error;
  ASSERT_TRUE(WriteSolution(directory_.string(), PaperSolution(), &error)) << error;
  const std::string csv_path = TrajectoryCsvPath(directory_.string());
  ASSERT_TRUE(WriteFileAtomically(csv_path, TrajectoryToCsv(FasterSolution()), &error)) << error;
  ASSERT_NE(TrajectoryToCsv(FasterSolution()), TrajectoryToCsv(PaperSolution()));

  Solution read;
  read.scenario.name = "untouched";
  EXPECT_FALSE(ReadSolution(directory_.string(), &read, &error));
  EXPECT_EQ(error.rfind(csv_path + ": not the trajectory of " +
                            SolutionJsonPath(directory_.string()), 0), 0u) << error;
  EXPECT_NE(error.find("interrupted"), std::string::npos) << error;
  EXPECT_EQ(read.scenario.name, "untouched");

  // Completing the interrupted write (the new solution.json) makes a pair again.
  ASSERT_TRUE(WriteSolutionJson(directory_.string(), FasterSolution(), nullptr, &error)) << error;
  ASSERT_TRUE(ReadSolution(directory_.string(), &read, &error)) << error;
  EXPECT_EQ(read.scenario.alpha, 0.9);
}

TEST_F(SolutionFile, RefusesASolutionJsonWithoutItsTrajectoryCsv) {
  std::string error;
  ASSERT_TRUE(WriteSolution(directory_.string(), PaperSolution(), &error)) << error;
  fs::remove(directory_ / "trajectory.csv");
  Solution read;
  EXPECT_FALSE(ReadSolution(directory_.string(), &read, &error));
  EXPECT_NE(error.find("cannot read trajectory file \"" +
                       TrajectoryCsvPath(directory_.string()) + "\""),
            std::string::npos) << error;
}

// A crash before a rename leaves the temporary beside the file: readers and the next write
// ignore it.
TEST_F(SolutionFile, LeftoverTemporariesChangeNothing) {
  std::string error;
  ASSERT_TRUE(WriteSolution(directory_.string(), PaperSolution(), &error)) << error;
  std::ofstream(directory_ / "trajectory.csv.tmp-a1b2c3") << TrajectoryToCsv(FasterSolution());
  std::ofstream(directory_ / "solution.json.tmp-d4e5f6") << "{\"status\": \"conv";
  Solution read;
  ASSERT_TRUE(ReadSolution(directory_.string(), &read, &error)) << error;
  EXPECT_EQ(read.scenario.alpha, 0.5);
  ASSERT_TRUE(WriteSolution(directory_.string(), FasterSolution(), &error)) << error;
  ASSERT_TRUE(ReadSolution(directory_.string(), &read, &error)) << error;
  EXPECT_EQ(read.scenario.alpha, 0.9);
  EXPECT_EQ(ReadFile(directory_ / "solution.json.tmp-d4e5f6"), "{\"status\": \"conv");
}

// verify --write: solution.json alone is replaced, and still names the trajectory.csv beside it.
TEST_F(SolutionFile, RewritingSolutionJsonOfAReadSolutionKeepsThePair) {
  std::string error;
  ASSERT_TRUE(WriteSolution(directory_.string(), PaperSolution(), &error)) << error;
  const std::string csv = ReadFile(directory_ / "trajectory.csv");
  Solution read;
  ASSERT_TRUE(ReadSolution(directory_.string(), &read, &error)) << error;
  ASSERT_TRUE(WriteSolutionJson(directory_.string(), read, &PaperVerification(), &error)) << error;
  EXPECT_EQ(ReadFile(directory_ / "trajectory.csv"), csv);
  EXPECT_FALSE(Json::parse(ReadFile(directory_ / "solution.json")).at("verification").is_null());
  EXPECT_TRUE(ReadSolution(directory_.string(), &read, &error)) << error;
}

// The previous release's files (no "phase" column) read: every row is the spatial phase, the
// other columns are kept to the bit, and the replay verifies as it did there.
TEST(OldSolutionFile, WithoutThePhaseColumnReadsAsTheSpatialPhase) {
  const std::string folder = STSOPT_SOURCE_DIR "/tests/data/solution-before-phase-column";
  Solution read;
  std::string error;
  ASSERT_TRUE(ReadSolution(folder, &read, &error)) << error;
  EXPECT_EQ(read.scenario.discretization.phases, kSpatialPhases);
  const Json file = Json::parse(ReadFile(fs::path(folder) / "solution.json"));
  const Json& rows = file.at("trajectory").at("rows");
  ASSERT_EQ(read.trajectory.size(), rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    EXPECT_EQ(read.trajectory[i].phase, 1.0) << i;
    EXPECT_EQ(read.trajectory[i].x_p, rows[i][0].get<double>()) << i;
    EXPECT_EQ(read.trajectory[i].P_grid, rows[i][20].get<double>()) << i;
  }
  EXPECT_TRUE(Verify(read).verified());
}

// Files from before the DC-bus store (issue 12) end their rows at "phase": they read, with no
// store's columns, and their digest is that of their own 22 columns.
TEST_F(SolutionFile, FromBeforeTheStoreWithoutItsColumnsReads) {
  Json document = Json::parse(SolutionToJson(PaperSolution()));
  Json& trajectory = document.at("trajectory");
  const size_t before_store = trajectory.at("columns").size() - 2;
  ASSERT_EQ(trajectory.at("columns")[before_store - 1], "phase");
  const auto drop_store = [before_store](Json& array) {
    array.erase(array.begin() + before_store, array.end());
  };
  drop_store(trajectory.at("columns"));
  for (Json& row : trajectory.at("rows")) drop_store(row);
  std::string csv;
  for (const std::string& line : [&] {
         std::vector<std::string> lines;
         std::istringstream in(TrajectoryToCsv(PaperSolution()));
         for (std::string l; std::getline(in, l);) lines.push_back(l);
         return lines;
       }()) {
    std::string kept = line;
    for (int drop = 0; drop < 2; ++drop) kept.erase(kept.rfind(','));
    csv += kept + "\n";
  }
  document["trajectory_csv_sha256"] = util::Sha256Hex(csv);
  std::ofstream(directory_ / "solution.json") << document.dump(1);
  std::ofstream(directory_ / "trajectory.csv") << csv;
  Solution read;
  std::string error;
  ASSERT_TRUE(ReadSolution(directory_.string(), &read, &error)) << error;
  ASSERT_EQ(read.trajectory.size(), PaperSolution().trajectory.size());
  EXPECT_EQ(read.trajectory.back().P_grid, PaperSolution().trajectory.back().P_grid);
  EXPECT_EQ(read.storage.energy, 0.0);
}

TEST_F(SolutionFile, MissingFileNamesThePath) {
  Solution read;
  std::string error;
  EXPECT_FALSE(ReadSolution((directory_ / "nowhere").string(), &read, &error));
  EXPECT_NE(error.find((directory_ / "nowhere" / "solution.json").string()), std::string::npos)
      << error;
  EXPECT_NE(error.find("No such file"), std::string::npos) << error;

  fs::create_directory(directory_ / "solution.json");  // there, but a folder
  EXPECT_FALSE(ReadSolution(directory_.string(), &read, &error));
  EXPECT_NE(error.find("solution.json"), std::string::npos) << error;
}

TEST_F(SolutionFile, ParseErrorsStartWithThePath) {
  std::ofstream(directory_ / "solution.json") << "{\"status\": ";
  Solution read;
  std::string error;
  EXPECT_FALSE(ReadSolution(directory_.string(), &read, &error));
  EXPECT_EQ(error.rfind((directory_ / "solution.json").string() + ": invalid JSON", 0), 0u)
      << error;
}

// A good solution.json, changed in one way.
struct BadSolution {
  const char* label;
  std::function<void(Json&)> change;
  std::vector<std::string> mentions;  // what the error must name
};

void PrintTo(const BadSolution& bad, std::ostream* out) { *out << bad.label; }

class ParseBadSolution : public testing::TestWithParam<BadSolution> {};

TEST_P(ParseBadSolution, NamesTheFieldAndLeavesTheSolutionAlone) {
  ASSERT_TRUE(PaperSolution().summary.converged());
  Json document = Json::parse(SolutionToJson(PaperSolution()));
  GetParam().change(document);
  Solution read;
  read.scenario.name = "untouched";
  std::string error;
  EXPECT_FALSE(ParseSolution(document.dump(), &read, &error));
  for (const std::string& mention : GetParam().mentions)
    EXPECT_NE(error.find(mention), std::string::npos) << "'" << mention << "' not in: " << error;
  EXPECT_EQ(read.scenario.name, "untouched");
  EXPECT_TRUE(read.iterate.empty());
}

Json& X(Json& d) { return d.at("nlp_solution").at("x"); }

const BadSolution kBadSolutions[] = {
    {"MissingStatus", [](Json& d) { d.erase("status"); }, {"status: missing"}},
    {"UnknownStatus", [](Json& d) { d["status"] = "great"; }, {"status", "great", "converged"}},
    {"MissingNlpSolution", [](Json& d) { d.erase("nlp_solution"); }, {"nlp_solution: missing"}},
    {"MissingX", [](Json& d) { d.at("nlp_solution").erase("x"); }, {"nlp_solution.x: missing"}},
    {"ShortX", [](Json& d) { X(d).erase(X(d).size() - 1); }, {"nlp_solution.x", "variables"}},
    {"LongX", [](Json& d) { X(d).push_back(0.0); }, {"nlp_solution.x", "variables"}},
    {"XNotNumbers", [](Json& d) { X(d) = "many"; }, {"nlp_solution.x", "array"}},
    {"XElementNull", [](Json& d) { X(d)[7] = nullptr; }, {"nlp_solution.x[7]", "number"}},
    {"ShortConstraintMultipliers",
     [](Json& d) { d.at("nlp_solution").at("constraint_multipliers").erase(0); },
     {"nlp_solution.constraint_multipliers", "constraints"}},
    // Some multipliers without the others warm-start neither way: refused, the empty one named.
    {"EmptyUpperMultipliersOnly",
     [](Json& d) { d.at("nlp_solution")["bound_multipliers_upper"] = Json::array(); },
     {"nlp_solution.bound_multipliers_upper", "empty", "all three"}},
    {"EmptyConstraintMultipliersOnly",
     [](Json& d) { d.at("nlp_solution")["constraint_multipliers"] = Json::array(); },
     {"nlp_solution.constraint_multipliers", "empty"}},
    {"OnlyLowerMultipliers",
     [](Json& d) {
       d.at("nlp_solution")["bound_multipliers_upper"] = Json::array();
       d.at("nlp_solution")["constraint_multipliers"] = Json::array();
     },
     {"nlp_solution.bound_multipliers_upper", "bound_multipliers_lower"}},
    {"MissingScenarioField",
     [](Json& d) { d.at("scenario").erase("limits"); },
     {"scenario: limits: missing"}},
    {"ScenarioNoLongerValid",
     [](Json& d) { d.at("scenario").at("limits")["sway_angle"] = -0.1; },
     {"scenario: limits.sway_angle"}},
    // The scenario of another grid does not hold this x.
    {"ScenarioOfAnotherGrid",
     [](Json& d) { d.at("scenario").at("discretization")["intervals"] = 11; },
     {"nlp_solution.x", "N 11"}},
    {"AlphaContradictsTheScenario", [](Json& d) { d["alpha"] = 0.3; }, {"alpha", "0.3"}},
    {"FinalTimeNotTheSolutions", [](Json& d) { d["final_time"] = 3.0; }, {"final_time"}},
    {"EnergyNotTheSolutions",
     [](Json& d) {
       Json& energy = d.at("energy");
       energy["hoist"] = 0.0;
       energy["total"] = energy.at("trolley");  // still its own sum
     },
     {"energy.hoist", "nlp_solution.x"}},
    {"TrajectoryNotTheSolutions",
     [](Json& d) { d.at("trajectory").at("rows")[3][3] = 0.5; },
     {"trajectory.rows[3][3] (y_p)"}},
    {"TrajectoryRowMissing",
     [](Json& d) { d.at("trajectory").at("rows").erase(0); },
     {"trajectory.rows"}},
    {"MissingTrajectoryDigest",
     [](Json& d) { d.erase("trajectory_csv_sha256"); },
     {"trajectory_csv_sha256: missing"}},
    {"TrajectoryDigestNotHex",
     [](Json& d) { d["trajectory_csv_sha256"] = "not a digest"; },
     {"trajectory_csv_sha256", "64 lowercase hex digits"}},
    {"TrajectoryDigestOfAnotherTrajectory",
     [](Json& d) { d["trajectory_csv_sha256"] = util::Sha256Hex("another trajectory"); },
     {"trajectory_csv_sha256", "but the trajectory gives"}},
    // Within the tolerance against x, but no longer the trajectory.csv it was written with.
    {"TrajectoryChangedInTheLastBit",
     [](Json& d) {
       Json& y = d.at("trajectory").at("rows")[3][3];
       y = std::nextafter(y.get<double>(), 1e300);
     },
     {"trajectory_csv_sha256", "but the trajectory gives"}},
    {"MissingIterations", [](Json& d) { d.erase("iterations"); }, {"iterations: missing"}},
    {"UnknownBackend", [](Json& d) { d["backend"] = "ma57"; }, {"backend", "ma57", "ipopt-ldl"}},
    {"UnknownField", [](Json& d) { d["colour"] = "blue"; }, {"colour", "unknown"}},
    {"VerificationNotAnObject", [](Json& d) { d["verification"] = 1; }, {"verification"}},
    // The paper has no bound: a file that claims one is not this transcription's.
    {"ResolutionBoundNotTheTranscriptions",
     [](Json& d) { d.at("resolution_bound")["max_interval_periods"] = 0.5; },
     {"resolution_bound.max_interval_periods", "0.5", "none"}},
    {"ResolutionBoundNotPositive",
     [](Json& d) { d.at("resolution_bound")["max_interval_periods"] = 0.0; },
     {"resolution_bound.max_interval_periods", "> 0"}},
    {"ResolutionBoundCalledAutomatic",
     [](Json& d) { d.at("resolution_bound")["automatic"] = true; },
     {"resolution_bound.automatic", "true"}},
    {"ResolutionBoundAutomaticNotABoolean",
     [](Json& d) { d.at("resolution_bound")["automatic"] = "yes"; },
     {"resolution_bound.automatic", "true or false"}},
    {"ResolutionBoundAutomaticMissing",
     [](Json& d) { d.at("resolution_bound").erase("automatic"); },
     {"resolution_bound.automatic: missing"}},
    {"IntervalsAtBoundNotTheSolutions",
     [](Json& d) { d.at("resolution_bound")["intervals_at_bound"] = 2; },
     {"resolution_bound.intervals_at_bound", "2", "nlp_solution.x gives 0"}},
    {"ResolutionBoundUnknownField",
     [](Json& d) { d.at("resolution_bound")["colour"] = "blue"; },
     {"colour", "unknown"}},
};

INSTANTIATE_TEST_SUITE_P(SolutionJson, ParseBadSolution, testing::ValuesIn(kBadSolutions),
                         [](const testing::TestParamInfo<BadSolution>& info) {
                           return std::string(info.param.label);
                         });

// The files' numbers: exact, and no longer than they need to be (0.07, not
// 0.070000000000000007, the %.17g spelling).
TEST(ExactNumber, IsTheShortestSpellingThatReadsBackExactly) {
  EXPECT_EQ(util::ExactNumber(0.07), "0.07");
  EXPECT_EQ(util::ExactNumber(0.1 + 0.2), "0.30000000000000004");
  EXPECT_EQ(util::ExactNumber(-2.5e-12), "-2.5e-12");
  EXPECT_EQ(util::ExactNumber(3e5), "3e+05");  // shorter than 300000
  EXPECT_EQ(util::ExactNumber(123456.0), "123456");
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> exponent(-30.0, 30.0), mantissa(-1.0, 1.0);
  for (int i = 0; i < 10000; ++i) {
    const double value = mantissa(random) * std::pow(10.0, exponent(random));
    const std::string text = util::ExactNumber(value);
    EXPECT_EQ(std::strtod(text.c_str(), nullptr), value) << text;
    char longest[32];
    std::snprintf(longest, sizeof(longest), "%.17g", value);
    EXPECT_LE(text.size(), std::string(longest).size()) << text << " vs " << longest;
  }
}

TEST(ParseSolution, MalformedJsonNamesLineAndColumn) {
  Solution read;
  std::string error;
  EXPECT_FALSE(ParseSolution("{\n  \"status\": converged\n}", &read, &error));
  EXPECT_NE(error.find("line 2"), std::string::npos) << error;
  EXPECT_NE(error.find("column 13"), std::string::npos) << error;
  EXPECT_FALSE(ParseSolution("", &read, &error));
  EXPECT_NE(error.find("invalid JSON"), std::string::npos) << error;
}

TEST(ParseSolution, TakesAFileWithoutVerificationOrMultipliers) {
  // --no-verify writes "verification": null; a solver without multipliers would write [].
  ASSERT_TRUE(PaperSolution().summary.converged());
  Solution solved = PaperSolution();
  solved.iterate.bound_multipliers_lower.clear();
  solved.iterate.bound_multipliers_upper.clear();
  solved.iterate.constraint_multipliers.clear();
  Json document = Json::parse(SolutionToJson(solved));
  ASSERT_TRUE(document.at("verification").is_null());
  Solution read;
  std::string error;
  ASSERT_TRUE(ParseSolution(document.dump(), &read, &error)) << error;
  EXPECT_EQ(read.iterate.x, solved.iterate.x);
  EXPECT_TRUE(read.iterate.constraint_multipliers.empty());
  document.erase("verification");
  EXPECT_TRUE(ParseSolution(document.dump(), &read, &error)) << error;
}

// What bound the NLP had, and whether the solve chose it, read back as written; a file from
// before the field reads as the transcription gives it.
TEST(ParseSolution, RecordsTheResolutionBoundAndWhetherItWasAutomatic) {
  const Solution& solved = BoundedSolution();
  ASSERT_TRUE(solved.summary.converged()) << solved.summary.FullReport();
  ASSERT_GT(solved.intervals_at_resolution_bound, 0);  // else the count below proves little
  Json document = Json::parse(SolutionToJson(solved));
  const Json& bound = document.at("resolution_bound");
  EXPECT_EQ(bound.at("max_interval_periods"), 0.25);
  EXPECT_EQ(bound.at("automatic"), true);
  EXPECT_EQ(bound.at("intervals_at_bound"), solved.intervals_at_resolution_bound);
  Solution read;
  std::string error;
  ASSERT_TRUE(ParseSolution(document.dump(), &read, &error)) << error;
  EXPECT_EQ(read.resolution_bound, 0.25);
  EXPECT_TRUE(read.resolution_bound_automatic);
  EXPECT_EQ(read.intervals_at_resolution_bound, solved.intervals_at_resolution_bound);
  // The summary of the read solution says what the solve's said.
  EXPECT_EQ(ResultReport(read), ResultReport(solved));
  // Said not automatic, or another bound, the file is refused, the field named.
  Json manual = document;
  manual.at("resolution_bound")["automatic"] = false;
  EXPECT_FALSE(ParseSolution(manual.dump(), &read, &error));
  EXPECT_NE(error.find("resolution_bound.automatic"), std::string::npos) << error;
  Json other = document;
  other.at("resolution_bound")["max_interval_periods"] = nullptr;
  EXPECT_FALSE(ParseSolution(other.dump(), &read, &error));
  EXPECT_NE(error.find("resolution_bound.max_interval_periods: null"), std::string::npos) << error;
  // Before the field: the transcription's bound, which the reader's own rows are built with.
  document.erase("resolution_bound");
  Solution old;
  ASSERT_TRUE(ParseSolution(document.dump(), &old, &error)) << error;
  EXPECT_EQ(old.resolution_bound, 0.25);
  EXPECT_TRUE(old.resolution_bound_automatic);
  EXPECT_EQ(old.intervals_at_resolution_bound, solved.intervals_at_resolution_bound);

  // Without a bound: null, not automatic, none at it.
  const Json paper = Json::parse(SolutionToJson(PaperSolution()));
  EXPECT_TRUE(paper.at("resolution_bound").at("max_interval_periods").is_null());
  EXPECT_EQ(paper.at("resolution_bound").at("automatic"), false);
  EXPECT_EQ(paper.at("resolution_bound").at("intervals_at_bound"), 0);
}

TEST(ParseSolution, RecordsTheBackendThatSolvedIt) {
  ASSERT_TRUE(PaperSolution().summary.converged());
  Solution solved = PaperSolution();
  solved.summary.backend = Backend::kIpoptLdl;
  Json document = Json::parse(SolutionToJson(solved));
  EXPECT_EQ(document.at("backend"), "ipopt-ldl");
  Solution read;
  std::string error;
  ASSERT_TRUE(ParseSolution(document.dump(), &read, &error)) << error;
  EXPECT_EQ(read.summary.backend, Backend::kIpoptLdl);
  // Files from before the field read as the default backend.
  document.erase("backend");
  read.summary.backend = Backend::kIpoptLdl;
  ASSERT_TRUE(ParseSolution(document.dump(), &read, &error)) << error;
  EXPECT_EQ(read.summary.backend, Backend::kIpoptMumps);
}

}  // namespace
}  // namespace stsopt
