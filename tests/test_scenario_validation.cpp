// Scenario::IsValid and SolveOptions::IsValid: every rejected input names its field and why.
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <ostream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "stsopt/scenario.h"
#include "stsopt/solve.h"

namespace stsopt {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(ScenarioValidation, PaperScenarioIsValid) {
  std::string error;
  EXPECT_TRUE(PaperScenario(kSpatialPhases).IsValid(&error)) << error;
}

TEST(ScenarioValidation, DefaultScenarioWithoutStacksIsValid) {
  std::string error;
  EXPECT_TRUE(Scenario().IsValid(&error)) << error;
}

TEST(ScenarioValidation, AcceptsANullErrorPointer) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.crane.gravity = -1;
  EXPECT_FALSE(scenario.IsValid(nullptr));
}

// The documented upper bounds themselves are taken (one past each is refused below).
TEST(ScenarioValidation, UpperBoundsOfTheSizesAreValid) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.discretization.intervals = kMaxIntervals;
  scenario.discretization.degree = kMaxDegree;
  scenario.discretization.aux_degree = kMaxAuxDegree;
  scenario.discretization.time_intervals = kMaxTimeIntervals;
  // kMaxStacks side by side over the travel [0, 1], each 0.30 high (under both rest points).
  scenario.stacks.clear();
  for (int i = 0; i < kMaxStacks; ++i) {
    scenario.stacks.push_back({double(i) / kMaxStacks, double(i + 1) / kMaxStacks, 0.30});
  }
  std::string error;
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
}

TEST(ScenarioValidation, BoundaryValuesAreValid) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.regeneration = {0.0, 1.0};
  scenario.alpha = 1.0;
  scenario.discretization = {2, 5, 0, kUniformGrid, 0.5, kSpatialPhases};
  scenario.limits.min_depth = 0.0;
  std::string error;
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
  scenario.discretization = {2, 1, 3, kUniformGrid, 0.5, kSpatialPhases};
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
  for (double grading : {0.0, 1.0}) {
    scenario.discretization = {2, 1, 1, kGradedGrid, grading, kSpatialPhases};
    EXPECT_TRUE(scenario.IsValid(&error)) << error;
  }
  scenario.limits.clearance = 0.0;
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
  scenario.drives.speed_loop_bandwidth = 0.0;  // no speed loops: the drive replay is open loop
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
  // Zero-height stacks and a depth exactly at the stack top or at the rope bounds are allowed.
  // (Binary-exact numbers, so that "exactly at" holds without rounding.)
  scenario.stacks = {{0.0, 0.5, 0.0}, {0.5, 1.0, 0.5}};
  scenario.end.depth = 0.25;
  scenario.limits.rope_length = {0.25, 0.3};
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
}

struct InvalidCase {
  const char* name;
  std::function<void(Scenario&)> break_it;
  const char* field;   // the message must start with this path
  const char* reason;  // and contain this
};

void PrintTo(const InvalidCase& c, std::ostream* os) { *os << c.name; }

class InvalidScenario : public testing::TestWithParam<InvalidCase> {};

TEST_P(InvalidScenario, IsRejectedNamingTheField) {
  const InvalidCase& c = GetParam();
  Scenario scenario = PaperScenario(kSpatialPhases);
  c.break_it(scenario);
  std::string error;
  ASSERT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind(c.field, 0), 0u) << "message: " << error;
  EXPECT_NE(error.find(c.reason), std::string::npos) << "message: " << error;
}

const std::vector<InvalidCase> kInvalidCases = {
    {"TrolleyMassZero", [](Scenario& s) { s.crane.trolley_mass = 0; }, "crane.trolley_mass",
     "must be > 0 (got 0)"},
    {"TrolleyMassNegative", [](Scenario& s) { s.crane.trolley_mass = -1; }, "crane.trolley_mass",
     "must be > 0 (got -1)"},
    {"PayloadMassZero", [](Scenario& s) { s.crane.payload_mass = 0; }, "crane.payload_mass",
     "must be > 0"},
    {"GravityZero", [](Scenario& s) { s.crane.gravity = 0; }, "crane.gravity", "must be > 0"},
    {"GravityNegative", [](Scenario& s) { s.crane.gravity = -9.81; }, "crane.gravity",
     "must be > 0"},
    {"TrolleyMassNaN", [](Scenario& s) { s.crane.trolley_mass = kNaN; }, "crane.trolley_mass",
     "finite"},
    {"RailHeightInfinite", [](Scenario& s) { s.rail_height = kInf; }, "rail_height", "finite"},
    {"StackHeightNaN", [](Scenario& s) { s.stacks[2].height = kNaN; }, "stacks[2].height",
     "finite"},
    {"RopeMaxInfinite", [](Scenario& s) { s.limits.rope_length.max = kInf; },
     "limits.rope_length[1]", "finite"},
    {"AlphaNaN", [](Scenario& s) { s.alpha = kNaN; }, "alpha", "finite"},
    {"BandwidthInfinite", [](Scenario& s) { s.drives.speed_loop_bandwidth = kInf; },
     "drives.speed_loop_bandwidth", "finite"},
    {"BandwidthNegative", [](Scenario& s) { s.drives.speed_loop_bandwidth = -1.0; },
     "drives.speed_loop_bandwidth", ">= 0"},
    {"StartXNegativeInfinite", [](Scenario& s) { s.start.x = -kInf; }, "start.x", "finite"},
    {"TrolleyGammaNegative", [](Scenario& s) { s.regeneration.trolley = -0.1; },
     "regeneration.trolley", "[0, 1]"},
    {"HoistGammaAboveOne", [](Scenario& s) { s.regeneration.hoist = 1.5; }, "regeneration.hoist",
     "[0, 1]"},
    {"AlphaZero", [](Scenario& s) { s.alpha = 0; }, "alpha", "slower is always cheaper"},
    {"AlphaNegative", [](Scenario& s) { s.alpha = -0.5; }, "alpha", "(0, 1]"},
    {"AlphaAboveOne", [](Scenario& s) { s.alpha = 1.01; }, "alpha", "(0, 1]"},
    {"OneInterval", [](Scenario& s) { s.discretization.intervals = 1; },
     "discretization.intervals", "2..5000 (got 1)"},
    {"NegativeIntervals", [](Scenario& s) { s.discretization.intervals = -4; },
     "discretization.intervals", "2..5000"},
    {"IntervalsAboveTheBound", [](Scenario& s) { s.discretization.intervals = kMaxIntervals + 1; },
     "discretization.intervals", "must be in 2..5000 (got 5001)"},
    {"TimeIntervalsAboveTheBound",
     [](Scenario& s) { s.discretization.time_intervals = kMaxTimeIntervals + 1; },
     "discretization.time_intervals", "must be in 1..100 (got 101)"},
    // Checked before the stacks are walked: 501 copies of one stack overlap, but the count is
    // what is reported.
    {"TooManyStacks",
     [](Scenario& s) { s.stacks.assign(kMaxStacks + 1, s.stacks[0]); }, "stacks",
     "at most 500 stacks (a real bay has about 40; got 501)"},
    {"DegreeZero", [](Scenario& s) { s.discretization.degree = 0; }, "discretization.degree",
     "1..5"},
    {"DegreeSix", [](Scenario& s) { s.discretization.degree = 6; }, "discretization.degree",
     "1..5"},
    {"AuxDegreeNegative", [](Scenario& s) { s.discretization.aux_degree = -1; },
     "discretization.aux_degree", "0..3"},
    {"AuxDegreeFour", [](Scenario& s) { s.discretization.aux_degree = 4; },
     "discretization.aux_degree", "0..3"},
    {"UnknownGrid", [](Scenario& s) { s.discretization.grid = "cosine"; },
     "discretization.grid", "unknown grid \"cosine\" (expected \"uniform\" or \"graded\")"},
    {"GridNameCaseMatters", [](Scenario& s) { s.discretization.grid = "Graded"; },
     "discretization.grid", "unknown grid"},
    {"GradingNegative", [](Scenario& s) { s.discretization.grading = -0.1; },
     "discretization.grading", "[0, 1]"},
    {"GradingAboveOne",
     [](Scenario& s) {
       s.discretization.grid = kGradedGrid;
       s.discretization.grading = 1.5;
     },
     "discretization.grading", "must be in [0, 1] (0 uniform, 1 full cosine) (got 1.5)"},
    {"GradingNaN", [](Scenario& s) { s.discretization.grading = kNaN; },
     "discretization.grading", "finite"},
    {"ClearanceNegative", [](Scenario& s) { s.limits.clearance = -0.01; }, "limits.clearance",
     "must be >= 0 (got -0.01)"},
    {"ClearanceInfinite", [](Scenario& s) { s.limits.clearance = kInf; }, "limits.clearance",
     "finite"},
    // The 0.55 stack leaves 0.20 above min_depth 0.15: a 0.06 margin leaves no corridor.
    {"ClearanceLeavesNoCorridor", [](Scenario& s) { s.limits.clearance = 0.06; },
     "limits.clearance", "no depth to pass over stacks[4]"},
    {"TrolleySpeedZero", [](Scenario& s) { s.limits.trolley_speed = 0.0; },
     "limits.trolley_speed", "must be > 0 [m/s] (got 0)"},
    {"HoistSpeedNegative", [](Scenario& s) { s.limits.hoist_speed = -1.5; },
     "limits.hoist_speed", "must be > 0 [m/s] (got -1.5)"},
    {"TrolleyPowerNegative", [](Scenario& s) { s.limits.trolley_power = -2.0; },
     "limits.trolley_power", "must be > 0 [W] (got -2)"},
    {"HoistPowerNaN", [](Scenario& s) { s.limits.hoist_power = kNaN; }, "limits.hoist_power",
     "finite"},
    // Both drives draw power to start the move: no move keeps their sum <= 0.
    {"GridPowerZero", [](Scenario& s) { s.limits.grid_power = 0.0; }, "limits.grid_power",
     "must be > 0 [W] (got 0)"},
    {"GridPowerInfinite", [](Scenario& s) { s.limits.grid_power = kInf; }, "limits.grid_power",
     "finite"},
    {"RailHeightZero", [](Scenario& s) { s.rail_height = 0; }, "rail_height", "must be > 0"},
    {"EmptyTransfer",
     [](Scenario& s) {
       s.end.x = s.start.x;
       s.stacks.clear();
     },
     "end.x", "must differ from start.x"},
    {"LoadingMoveStackOutsideTheTravel",
     [](Scenario& s) {
       s.start.x = 1.0;
       s.end.x = 0.2;
     },
     "stacks[0]", "outside the travel between start.x and end.x, [0.2, 1]"},
    {"LoadingMoveStacksStillSortedByFrom",
     [](Scenario& s) {
       s.start.x = 1.0;
       s.end.x = 0.0;
       std::reverse(s.stacks.begin(), s.stacks.end());
     },
     "stacks[1].from", "sorted"},
    {"ContainerWidthZero", [](Scenario& s) { s.container = Container{0.0, 0.1}; },
     "container.width", "must be > 0"},
    {"ContainerWidthNaN", [](Scenario& s) { s.container = Container{kNaN, 0.1}; },
     "container.width", "finite"},
    {"ContainerHeightNegative", [](Scenario& s) { s.container = Container{0.1, -0.1}; },
     "container.height", "must be > 0"},
    {"ContainerTallerThanMinDepth", [](Scenario& s) { s.container = Container{0.1, 0.2}; },
     "container.height", "more than limits.min_depth = 0.15, the top of the container"},
    // The 0.55 stack extended to 0.96: at end.x = 1 the 0.1 box reaches back to 0.95, over it.
    {"EndFootprintOverlapsAHigherStack",
     [](Scenario& s) {
       s.container = Container{0.1, 0.1};
       s.stacks[4].to = s.stacks[5].from = 0.96;
       s.end.depth = 0.45;  // on the 0.30 stack under the payload point
     },
     "end.depth", "overlaps stacks[4] (height 0.55), higher than depth 0.45 allows"},
    {"StartFootprintOverlapsAHigherStack",
     [](Scenario& s) {
       s.container = Container{0.25, 0.1};
       s.start.depth = 0.45;  // on the 0.30 stack [0, 0.1]; the box reaches 0.125, over 0.35
     },
     "start.depth", "overlaps stacks[1] (height 0.35)"},
    // Set down at x = 0 on the ground between two stacks 0.08 apart, one of them beyond the
    // travel (but within half the width of it, where it matters): a 0.1 box cannot land there.
    {"ContainerWiderThanItsGap",
     [](Scenario& s) {
       s.stacks = {{-0.05, -0.04, 0.375}, {0.04, 1.0, 0.375}};
       s.start.depth = 0.5;
       s.end.depth = 0.25;
       s.container = Container{0.1, 0.1};
     },
     "container.width", "does not fit the gap it must land in at start.x = 0: stacks[0] and "
     "stacks[1], higher than start.depth allows (rail_height - depth = 0.25), leave [-0.04, "
     "0.04], 0.08 m"},
    {"StackBeyondHalfTheContainerWidth",
     [](Scenario& s) {
       s.stacks.insert(s.stacks.begin(), Stack{-0.1, -0.06, 0.1});
       s.container = Container{0.1, 0.1};
     },
     "stacks[0]", "outside the travel between start.x and end.x widened by half the container's "
     "width, [-0.05, 1.05]"},
    {"StackFromAfterTo", [](Scenario& s) { s.stacks[1] = {0.3, 0.1, 0.35}; }, "stacks[1].to",
     "must be > from"},
    {"StackEmpty", [](Scenario& s) { s.stacks[1].to = s.stacks[1].from; }, "stacks[1].to",
     "must be > from"},
    {"StackHeightNegative", [](Scenario& s) { s.stacks[3].height = -0.1; }, "stacks[3].height",
     "must be >= 0"},
    {"StacksUnsorted", [](Scenario& s) { std::swap(s.stacks[1], s.stacks[2]); },
     "stacks[2].from", "sorted"},
    {"StacksOverlap", [](Scenario& s) { s.stacks[2].from = 0.25; }, "stacks[2]",
     "overlaps stacks[1]"},
    {"StackBeforeStart", [](Scenario& s) { s.stacks[0].from = -0.1; }, "stacks[0]",
     "outside the travel"},
    {"StackAfterEnd", [](Scenario& s) { s.stacks[5].to = 1.2; }, "stacks[5]",
     "outside the travel"},
    {"StackTooTallToPass",
     [](Scenario& s) { s.stacks[3].height = s.rail_height - s.limits.min_depth / 2; },
     "stacks[3].height", "cannot pass"},
    {"MinDepthNegative", [](Scenario& s) { s.limits.min_depth = -0.01; }, "limits.min_depth",
     "must be >= 0"},
    {"RopeMinNegative", [](Scenario& s) { s.limits.rope_length.min = -0.1; },
     "limits.rope_length", "min must be > 0"},
    {"RopeMinZero", [](Scenario& s) { s.limits.rope_length.min = 0.0; }, "limits.rope_length",
     "min must be > 0, the sway dynamics divide by the rope length"},
    {"RopeMinAboveMax", [](Scenario& s) { s.limits.rope_length = {0.8, 0.7}; },
     "limits.rope_length", "min must be <= max"},
    {"SwayAngleZero", [](Scenario& s) { s.limits.sway_angle = 0; }, "limits.sway_angle",
     "must be > 0"},
    {"TrolleyForceEmpty", [](Scenario& s) { s.limits.trolley_force = {1.0, 1.0}; },
     "limits.trolley_force", "empty range"},
    {"TrolleyForceReversed", [](Scenario& s) { s.limits.trolley_force = {1.0, -1.0}; },
     "limits.trolley_force", "empty range"},
    {"HoistForceEmpty", [](Scenario& s) { s.limits.hoist_force = {8.0, 0.0}; },
     "limits.hoist_force", "empty range"},
    // The paper's payload weighs 0.6 kg * 9.81 = 5.886 N.
    {"HoistForceBelowTheWeight", [](Scenario& s) { s.limits.hoist_force = {0.0, 5.8}; },
     "limits.hoist_force", "cannot hold and lift the payload, whose weight m2 g is 5.886 N"},
    // 5 kg x 9.81 is 49.050000000000004 in binary; the message says what a person computes.
    {"HoistForceBelowAHeavierWeight",
     [](Scenario& s) { s.crane.payload_mass = 5.0; },
     "limits.hoist_force", "whose weight m2 g is 49.05 N:"},
    {"HoistForceJustTheWeight", [](Scenario& s) { s.limits.hoist_force = {0.0, 5.886}; },
     "limits.hoist_force", "need min <= m2 g < max"},
    {"HoistForceAlwaysAboveTheWeight", [](Scenario& s) { s.limits.hoist_force = {6.0, 8.0}; },
     "limits.hoist_force", "cannot hold"},
    {"TrolleyForceOnlyForward", [](Scenario& s) { s.limits.trolley_force = {0.0, 1.0}; },
     "limits.trolley_force", "cannot start and stop the trolley"},
    {"TrolleyForceOnlyBackward", [](Scenario& s) { s.limits.trolley_force = {-1.0, -0.1}; },
     "limits.trolley_force", "need min < 0 < max"},
    {"StartDeeperThanStackTop", [](Scenario& s) { s.start.depth = 0.5; }, "start.depth",
     "deeper than the stack top"},
    {"EndDeeperThanStackTop", [](Scenario& s) { s.end.depth = 0.46; }, "end.depth",
     "deeper than the stack top"},
    // 0.75 - 0.55 is 0.19999999999999996 in binary: the computed depth reads 0.2.
    {"EndDeeperThanStackTopSaysItsComputedDepthShort",
     [](Scenario& s) {
       s.stacks.back().height = 0.55;
       s.end.depth = 0.25;
     },
     "end.depth", "depth 0.25 > rail_height - stack height = 0.2"},
    // A depth typed 0.2 over that stack is deeper than 0.19999999999999996: the message then
    // keeps the digits that tell the two apart.
    {"EndJustDeeperThanAComputedStackTopSaysWhereTheyDiffer",
     [](Scenario& s) {
       s.stacks.back().height = 0.55;
       s.end.depth = 0.2;
     },
     "end.depth", "depth 0.2 > rail_height - stack height = 0.19999999999999996"},
    {"StartShallowerThanMinDepth", [](Scenario& s) { s.start.depth = 0.1; }, "start.depth",
     "shallower than limits.min_depth"},
    {"EndShallowerThanMinDepth", [](Scenario& s) { s.end.depth = 0.14; }, "end.depth",
     "shallower than limits.min_depth"},
    {"RopeMaxBelowStartDepth", [](Scenario& s) { s.limits.rope_length.max = 0.25; },
     "limits.rope_length", "rope bounds exclude the start depth"},
    {"RopeMinAboveStartDepth", [](Scenario& s) { s.limits.rope_length.min = 0.35; },
     "limits.rope_length", "rope bounds exclude the start depth"},
    {"RopeExcludesOnlyEnd",
     [](Scenario& s) {
       s.end.depth = 0.2;
       s.limits.rope_length.min = 0.25;
     },
     "limits.rope_length", "rope bounds exclude the end depth"},
    // The drive model (issue 12).
    {"MotoringEfficiencyZero", [](Scenario& s) { s.drives.hoist.motoring_efficiency = 0; },
     "drives.hoist.motoring_efficiency", "must be in (0, 1]"},
    {"MotoringEfficiencyAboveOne",
     [](Scenario& s) { s.drives.trolley.motoring_efficiency = 1.01; },
     "drives.trolley.motoring_efficiency", "must be in (0, 1] (grid to rope) (got 1.01)"},
    {"CopperLossNegative", [](Scenario& s) { s.drives.hoist.copper_loss = -1e-3; },
     "drives.hoist.copper_loss", "must be >= 0 [W/N^2]"},
    {"CoulombFrictionNegative", [](Scenario& s) { s.drives.trolley.friction.coulomb = -0.1; },
     "drives.trolley.friction.coulomb", "must be >= 0 [N]"},
    {"ViscousFrictionNegative", [](Scenario& s) { s.drives.trolley.friction.viscous = -0.1; },
     "drives.trolley.friction.viscous", "must be >= 0 [N s/m]"},
    {"SmoothingSpeedZero", [](Scenario& s) { s.drives.hoist.friction.smoothing_speed = 0; },
     "drives.hoist.friction.smoothing_speed", "must be > 0 [m/s]"},
    {"InertiaNegative", [](Scenario& s) { s.drives.trolley.inertia = -0.5; },
     "drives.trolley.inertia", "must be >= 0 [kg]"},
    {"InertiaNaN", [](Scenario& s) { s.drives.hoist.inertia = kNaN; }, "drives.hoist.inertia",
     "must be a finite number"},
    {"AuxiliaryPowerNegative", [](Scenario& s) { s.drives.auxiliary_power = -1; },
     "drives.auxiliary_power", "must be a finite number >= 0 [W]"},
    {"PeakWeightNegative", [](Scenario& s) { s.objective.peak_weight = -0.1; },
     "objective.peak_weight", "must be a finite number >= 0 [J/W]"},
    // Standing still the crane draws 0.5 W of auxiliaries and the hoist's copper loss holding
    // 0.6 kg at 9.81 m/s^2 through R = 0.01 W/N^2 at eta_m 0.5: 0.01 * 5.886^2 / 0.5 = 0.6929 W.
    {"GridPowerBelowWhatTheCraneDrawsAtRest",
     [](Scenario& s) {
       s.drives.auxiliary_power = 0.5;
       s.drives.hoist.copper_loss = 0.01;
       s.drives.hoist.motoring_efficiency = 0.5;
       s.limits.grid_power = 1.19;
     },
     "limits.grid_power", "must exceed what the crane draws at rest, 1.19289992 W"},
};

INSTANTIATE_TEST_SUITE_P(EachBadField, InvalidScenario, testing::ValuesIn(kInvalidCases),
                         [](const testing::TestParamInfo<InvalidCase>& info) {
                           return std::string(info.param.name);
                         });

TEST(ScenarioValidation, ALoadingMoveIsValid) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.start = {1.0, 0.3};
  scenario.end = {0.0, 0.3};
  std::string error;
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
  EXPECT_TRUE(scenario.IsLoadingMove());
  EXPECT_FALSE(PaperScenario(kSpatialPhases).IsLoadingMove());
}

TEST(ScenarioValidation, AContainerThatFitsItsRestPointsIsValid) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  // Over [-0.0625, 0.0625] at the start and [0.9375, 1.0625] at the end only the 0.30 stacks;
  // the height may reach min_depth exactly.
  scenario.container = Container{0.125, 0.15};
  std::string error;
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
  // A footprint that overlaps a higher stack in a gap wide enough says how it would fit.
  scenario.stacks = {{-0.0625, -0.03125, 0.375}, {0.125, 1.0, 0.375}};
  scenario.start.depth = 0.5;
  scenario.end.depth = 0.25;
  ASSERT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind("start.depth: at start.x = 0 the container's footprint [-0.0625, "
                        "0.0625] overlaps stacks[0] (height 0.375)", 0), 0u) << error;
  EXPECT_NE(error.find("rest at depth <= 0.375 there, or put start.x strictly between 0.03125 "
                       "and 0.0625"), std::string::npos) << error;
  scenario.start.depth = 0.375;  // on top of the stacks beside it
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
}

TEST(ScenarioValidation, TouchingStacksAreValid) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  for (size_t i = 1; i < scenario.stacks.size(); ++i) {
    ASSERT_EQ(scenario.stacks[i].from, scenario.stacks[i - 1].to);
  }
  std::string error;
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
}

TEST(ScenarioValidation, StartDepthUnderATallStackNamesThePlace) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.start.depth = 0.46;  // rail 0.75 - stack 0.30 = 0.45 at x = 0
  std::string error;
  ASSERT_FALSE(scenario.IsValid(&error));
  EXPECT_NE(error.find("at x = 0"), std::string::npos) << error;
  EXPECT_NE(error.find("0.45"), std::string::npos) << error;
}

TEST(ScenarioValidation, DriveLimitsAreOptionalAndAnyPositiveValueIsValid) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  EXPECT_FALSE(scenario.limits.trolley_speed || scenario.limits.hoist_speed ||
               scenario.limits.trolley_power || scenario.limits.hoist_power ||
               scenario.limits.grid_power);
  // However tight: a slower move needs less speed and less power.
  scenario.limits.trolley_speed = 1e-3, scenario.limits.hoist_speed = 1e-3;
  scenario.limits.trolley_power = 1e-3, scenario.limits.hoist_power = 1e-3;
  scenario.limits.grid_power = 1e-3;
  std::string error;
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
}

TEST(ScenarioValidation, ClearanceJustInsideTheCorridorIsValid) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.limits.clearance = 0.04;  // 0.20 - 0.04 = 0.16 > min_depth 0.15 over the 0.55 stack
  std::string error;
  EXPECT_TRUE(scenario.IsValid(&error)) << error;
}

TEST(SafeDepthOver, KeepsTheMarginOverStacksOnly) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  scenario.limits.clearance = 0.0625;
  EXPECT_EQ(scenario.SafeDepthOver(0.25), 0.75 - 0.25 - 0.0625);
  EXPECT_EQ(scenario.SafeDepthOver(0.0), 0.75);  // bare ground
}

TEST(StackHeightAt, OnAnEdgeBetweenStacksTakesTheHigher) {
  const Scenario scenario = PaperScenario(kSpatialPhases);
  EXPECT_EQ(scenario.StackHeightAt(0.1), 0.35);  // 0.30 | 0.35
  EXPECT_EQ(scenario.StackHeightAt(0.5), 0.50);  // 0.40 | 0.50
  EXPECT_EQ(scenario.StackHeightAt(0.9), 0.55);  // 0.55 | 0.30
  EXPECT_EQ(scenario.StackHeightAt(0.05), 0.30);
  EXPECT_EQ(scenario.StackHeightAt(1.0), 0.30);
  EXPECT_DOUBLE_EQ(scenario.MaxDepthAt(0.8), 0.75 - 0.55);
}

TEST(StackHeightAt, IsZeroWhereNoStackIs) {
  Scenario scenario;
  scenario.stacks = {{0.2, 0.4, 0.3}};
  EXPECT_EQ(scenario.StackHeightAt(0.1), 0.0);
  EXPECT_EQ(scenario.StackHeightAt(0.2), 0.3);
  EXPECT_EQ(scenario.StackHeightAt(0.4), 0.3);
  EXPECT_EQ(scenario.StackHeightAt(0.41), 0.0);
  EXPECT_EQ(scenario.MaxDepthAt(0.9), scenario.rail_height);
  scenario.stacks.clear();
  EXPECT_EQ(scenario.StackHeightAt(0.5), 0.0);
}

TEST(SolveOptionsValidation, DefaultsAreValid) {
  std::string error;
  EXPECT_TRUE(SolveOptions().IsValid(&error)) << error;
  SolveOptions options;
  options.max_iterations = 1;
  options.print_level = 12;
  options.ipopt_options = {{"mu_strategy", "adaptive"}, {"acceptable_tol", "1e-6"}};
  EXPECT_TRUE(options.IsValid(&error)) << error;
}

TEST(SolveOptionsValidation, RejectsEachBadSetting) {
  struct Case {
    std::function<void(SolveOptions&)> break_it;
    const char* field;
  };
  const std::vector<Case> cases = {
      {[](SolveOptions& o) { o.max_iterations = 0; }, "max_iterations"},
      {[](SolveOptions& o) { o.tolerance = 0; }, "tolerance"},
      {[](SolveOptions& o) { o.tolerance = -1e-8; }, "tolerance"},
      {[](SolveOptions& o) { o.tolerance = kNaN; }, "tolerance"},
      {[](SolveOptions& o) { o.tolerance = kInf; }, "tolerance"},
      {[](SolveOptions& o) { o.complementarity_tolerance = 0; }, "complementarity_tolerance"},
      {[](SolveOptions& o) { o.complementarity_tolerance = kNaN; }, "complementarity_tolerance"},
      {[](SolveOptions& o) { o.print_level = -1; }, "print_level"},
      {[](SolveOptions& o) { o.print_level = 13; }, "print_level"},
      {[](SolveOptions& o) { o.ipopt_options[""] = "1"; }, "ipopt_options"},
      {[](SolveOptions& o) { o.ipopt_options["mu_init"] = ""; }, "ipopt_options.mu_init"},
  };
  for (const Case& c : cases) {
    SolveOptions options;
    c.break_it(options);
    std::string error;
    EXPECT_FALSE(options.IsValid(&error)) << c.field;
    EXPECT_EQ(error.rfind(c.field, 0), 0u) << "message: " << error;
  }
}

}  // namespace
}  // namespace stsopt
