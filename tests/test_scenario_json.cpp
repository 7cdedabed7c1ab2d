// Scenario files in and solution files out: the schema, every bad input, atomic writes.
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>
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

namespace stsopt {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

void ExpectScenariosEqual(const Scenario& a, const Scenario& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.crane.trolley_mass, b.crane.trolley_mass);
  EXPECT_EQ(a.crane.payload_mass, b.crane.payload_mass);
  EXPECT_EQ(a.crane.gravity, b.crane.gravity);
  EXPECT_EQ(a.regeneration.trolley, b.regeneration.trolley);
  EXPECT_EQ(a.regeneration.hoist, b.regeneration.hoist);
  EXPECT_EQ(a.rail_height, b.rail_height);
  EXPECT_EQ(a.start.x, b.start.x);
  EXPECT_EQ(a.start.depth, b.start.depth);
  EXPECT_EQ(a.end.x, b.end.x);
  EXPECT_EQ(a.end.depth, b.end.depth);
  ASSERT_EQ(a.stacks.size(), b.stacks.size());
  for (size_t i = 0; i < a.stacks.size(); ++i) {
    EXPECT_EQ(a.stacks[i].from, b.stacks[i].from) << "stack " << i;
    EXPECT_EQ(a.stacks[i].to, b.stacks[i].to) << "stack " << i;
    EXPECT_EQ(a.stacks[i].height, b.stacks[i].height) << "stack " << i;
  }
  EXPECT_EQ(a.limits.min_depth, b.limits.min_depth);
  EXPECT_EQ(a.limits.rope_length.min, b.limits.rope_length.min);
  EXPECT_EQ(a.limits.rope_length.max, b.limits.rope_length.max);
  EXPECT_EQ(a.limits.sway_angle, b.limits.sway_angle);
  EXPECT_EQ(a.limits.trolley_force.min, b.limits.trolley_force.min);
  EXPECT_EQ(a.limits.trolley_force.max, b.limits.trolley_force.max);
  EXPECT_EQ(a.limits.hoist_force.min, b.limits.hoist_force.min);
  EXPECT_EQ(a.limits.hoist_force.max, b.limits.hoist_force.max);
  EXPECT_EQ(a.limits.clearance, b.limits.clearance);
  EXPECT_EQ(a.limits.trolley_speed, b.limits.trolley_speed);
  EXPECT_EQ(a.limits.hoist_speed, b.limits.hoist_speed);
  EXPECT_EQ(a.limits.trolley_power, b.limits.trolley_power);
  EXPECT_EQ(a.limits.hoist_power, b.limits.hoist_power);
  EXPECT_EQ(a.limits.grid_power, b.limits.grid_power);
  ASSERT_EQ(a.container.has_value(), b.container.has_value());
  if (a.container.has_value()) {
    EXPECT_EQ(a.container->width, b.container->width);
    EXPECT_EQ(a.container->height, b.container->height);
  }
  EXPECT_EQ(a.discretization.intervals, b.discretization.intervals);
  EXPECT_EQ(a.discretization.degree, b.discretization.degree);
  EXPECT_EQ(a.discretization.aux_degree, b.discretization.aux_degree);
  EXPECT_EQ(a.discretization.grid, b.discretization.grid);
  EXPECT_EQ(a.discretization.grading, b.discretization.grading);
  EXPECT_EQ(a.discretization.phases, b.discretization.phases);
  EXPECT_EQ(a.discretization.time_intervals, b.discretization.time_intervals);
  EXPECT_EQ(a.objective.peak_weight, b.objective.peak_weight);
  EXPECT_EQ(a.drives.speed_loop_bandwidth, b.drives.speed_loop_bandwidth);
  EXPECT_EQ(a.drives.auxiliary_power, b.drives.auxiliary_power);
  for (int d = 0; d < 2; ++d) {
    const DriveTrain &x = a.drives.train(d), &y = b.drives.train(d);
    EXPECT_EQ(x.motoring_efficiency, y.motoring_efficiency) << "drive " << d;
    EXPECT_EQ(x.copper_loss, y.copper_loss) << "drive " << d;
    EXPECT_EQ(x.friction.coulomb, y.friction.coulomb) << "drive " << d;
    EXPECT_EQ(x.friction.viscous, y.friction.viscous) << "drive " << d;
    EXPECT_EQ(x.friction.smoothing_speed, y.friction.smoothing_speed) << "drive " << d;
    EXPECT_EQ(x.inertia, y.inertia) << "drive " << d;
  }
  EXPECT_EQ(a.alpha, b.alpha);
}

std::string ReadFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A fresh directory per test, removed afterwards.
class TemporaryDirectoryTest : public testing::Test {
 protected:
  void SetUp() override {
    std::random_device entropy;
    directory_ = fs::temp_directory_path() /
                 ("stsopt_test_" + std::to_string(getpid()) + "_" + std::to_string(entropy()));
    ASSERT_TRUE(fs::create_directories(directory_));
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(directory_, ignored);
  }
  std::vector<std::string> FileNames(const fs::path& folder) const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(folder)) {
      names.push_back(entry.path().filename().string());
    }
    std::sort(names.begin(), names.end());
    return names;
  }

  fs::path directory_;
};

// ---------------------------------------------------------------------------------------------
// Reading scenarios

TEST(ScenarioJson, ShippedPaperFileEqualsTheBuiltInScenario) {
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(LoadScenario(STSOPT_SOURCE_DIR "/scenarios/paper.json", &scenario, &error))
      << error;
  ExpectScenariosEqual(scenario, PaperScenario());
}

TEST(ScenarioJson, ShippedRecommendedFileIsThePaperWithTheRecommendedDiscretization) {
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(LoadScenario(STSOPT_SOURCE_DIR "/scenarios/paper_recommended.json", &scenario,
                           &error))
      << error;
  Scenario expected = PaperScenario(kSpatialPhases);
  expected.name = "paper_recommended";
  expected.limits.clearance = 0.001;
  expected.discretization = {150, 1, 1, kGradedGrid, 1.0, kSpatialPhases};
  ExpectScenariosEqual(scenario, expected);
}

TEST(ScenarioJson, PaperNameGivesTheBuiltInScenarioWithoutAFile) {
  Scenario scenario;
  scenario.name = "something else";
  std::string error;
  ASSERT_TRUE(LoadScenario("paper", &scenario, &error)) << error;
  ExpectScenariosEqual(scenario, PaperScenario());
}

TEST(ScenarioJson, RoundTripsThroughScenarioToJson) {
  Scenario original = PaperScenario(kSpatialPhases);
  original.name = "round \"trip\" \xc3\xa9";
  original.crane = {2.5, 0.1 + 0.2, 9.80665};  // 0.30000000000000004 must survive
  original.regeneration = {0.0, 1.0};
  original.rail_height = 1.0 / 0.75;
  original.start = {-0.25, 0.3};
  original.end = {1.5, 0.2};
  original.stacks = {{-0.25, 0.1, 0.3}, {0.1, 1.0 / 3.0, 0.0}, {0.6, 1.5, 0.5}};
  original.limits.rope_length = {0.1, 0.9};
  original.limits.hoist_force = {-2.0, 12.0};
  original.limits.clearance = 0.1 / 3.0;
  original.limits.trolley_speed = 0.1 + 0.2;
  original.limits.hoist_power = 1.0 / 7.0;
  original.limits.grid_power = 3e5;  // trolley_power and hoist_speed stay absent
  original.discretization = {37, 4, 3, kGradedGrid, 0.1 + 0.6, kTimedEndsPhases, 7};
  original.drives.speed_loop_bandwidth = 2.0 / 3.0;
  original.drives.trolley = {0.1 + 0.8, 1.0 / 3e5, {1.0 / 7.0, 0.2, 0.01 / 3.0}, 1.0 / 9.0};
  original.drives.hoist.inertia = 0.7;  // only one field: the rest stay the defaults
  original.drives.auxiliary_power = 0.1 + 0.2;
  original.objective.peak_weight = 1.0 / 3.0;
  original.alpha = 1e-3;
  std::string error;
  ASSERT_TRUE(original.IsValid(&error)) << error;
  for (int indent : {-1, 0, 2}) {
    Scenario parsed;
    ASSERT_TRUE(ParseScenario(ScenarioToJson(original, indent), &parsed, &error)) << error;
    ExpectScenariosEqual(parsed, original);
  }
}

TEST(ScenarioJson, ALoadingMoveWithAContainerRoundTrips) {
  Scenario original = PaperScenario(kSpatialPhases);
  original.start = {1.0, 0.3};
  original.end = {0.0, 0.3};
  original.container = Container{0.1 / 3.0, 0.1 + 0.02};
  std::string error;
  ASSERT_TRUE(original.IsValid(&error)) << error;
  Scenario parsed;
  ASSERT_TRUE(ParseScenario(ScenarioToJson(original), &parsed, &error)) << error;
  ExpectScenariosEqual(parsed, original);
  const Json json = Json::parse(ScenarioToJson(original));
  EXPECT_EQ(json.at("container").at("width"), 0.1 / 3.0);
}

TEST(ScenarioJson, WritesTheSchemaFieldsInOrder) {
  const Json json = Json::parse(ScenarioToJson(PaperScenario(kSpatialPhases)));
  EXPECT_EQ(json.at("limits").at("rope_length"), Json::array({0.05, 0.75}));
  EXPECT_EQ(json.at("discretization").at("intervals"), 100);
  EXPECT_TRUE(json.at("discretization").at("degree").is_number_integer());
  EXPECT_EQ(json.at("discretization").at("grid"), "uniform");
  EXPECT_EQ(json.at("discretization").at("grading"), 0.5);
  EXPECT_EQ(json.at("limits").at("clearance"), 0.0);
  const std::string text = ScenarioToJson(PaperScenario(kSpatialPhases), -1);
  EXPECT_LT(text.find("\"name\""), text.find("\"crane\""));
  EXPECT_LT(text.find("\"stacks\""), text.find("\"limits\""));
  EXPECT_LT(text.find("\"limits\""), text.find("\"alpha\""));
}

Json PaperJson() { return Json::parse(ScenarioToJson(PaperScenario(kSpatialPhases))); }

TEST(ScenarioJson, TheContainerIsOptionalAndAPointPayloadWithoutIt) {
  EXPECT_FALSE(PaperJson().contains("container"));
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(PaperJson().dump(), &scenario, &error)) << error;
  EXPECT_FALSE(scenario.container.has_value());
  Json json = PaperJson();
  json["container"] = {{"width", 0.1}, {"height", 0.12}};
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  ASSERT_TRUE(scenario.container.has_value());
  EXPECT_EQ(scenario.container->width, 0.1);
  EXPECT_EQ(scenario.container->height, 0.12);
}

TEST(ScenarioJson, DiscretizationAndAlphaAreOptional) {
  Json json = PaperJson();
  json.erase("discretization");
  json.erase("alpha");
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.alpha, Scenario().alpha);
  EXPECT_EQ(scenario.discretization.intervals, Discretization().intervals);
  EXPECT_EQ(scenario.discretization.degree, Discretization().degree);
  EXPECT_EQ(scenario.discretization.aux_degree, Discretization().aux_degree);
  EXPECT_EQ(scenario.discretization.grid, "uniform");
  EXPECT_EQ(scenario.discretization.grading, Discretization().grading);
}

TEST(ScenarioJson, ClearanceIsOptionalAndNoneByDefault) {
  // Scenario files written before limits.clearance existed read as before.
  Json json = PaperJson();
  json["limits"].erase("clearance");
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.limits.clearance, 0.0);
  json["limits"]["clearance"] = 0.02;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.limits.clearance, 0.02);
}

TEST(ScenarioJson, DriveLimitsAreOptionalAndAbsentByDefault) {
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(PaperJson().dump(), &scenario, &error)) << error;
  EXPECT_FALSE(scenario.limits.trolley_speed.has_value());
  EXPECT_FALSE(scenario.limits.grid_power.has_value());
  // Not written back when absent: "no limit" has no number.
  EXPECT_FALSE(PaperJson().at("limits").contains("trolley_speed"));
  Json json = PaperJson();
  json["limits"]["trolley_speed"] = 4.0;
  json["limits"]["hoist_speed"] = 1.5;
  json["limits"]["trolley_power"] = 3.2e5;
  json["limits"]["hoist_power"] = 1.2e6;
  json["limits"]["grid_power"] = 1.4e6;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.limits.trolley_speed, 4.0);
  EXPECT_EQ(scenario.limits.hoist_speed, 1.5);
  EXPECT_EQ(scenario.limits.trolley_power, 3.2e5);
  EXPECT_EQ(scenario.limits.hoist_power, 1.2e6);
  EXPECT_EQ(scenario.limits.grid_power, 1.4e6);
  EXPECT_EQ(Json::parse(ScenarioToJson(scenario)).at("limits").at("grid_power"), 1.4e6);
}

TEST(ScenarioJson, DrivesAreOptionalWithTheDefaultBandwidth) {
  Json json = PaperJson();
  EXPECT_EQ(json.at("drives").at("speed_loop_bandwidth"), Drives().speed_loop_bandwidth);
  json.erase("drives");
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.drives.speed_loop_bandwidth, 5.0);
  json["drives"] = Json::object();  // its key is optional too
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.drives.speed_loop_bandwidth, 5.0);
  json["drives"]["speed_loop_bandwidth"] = 2.5;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.drives.speed_loop_bandwidth, 2.5);
  json["drives"]["bandwidth"] = 2.5;  // read strictly: an unknown key names the known one
  EXPECT_FALSE(ParseScenario(json.dump(), &scenario, &error));
  EXPECT_NE(error.find("speed_loop_bandwidth"), std::string::npos) << error;
  json["drives"] = 3.0;
  EXPECT_FALSE(ParseScenario(json.dump(), &scenario, &error));
  EXPECT_EQ(error.rfind("drives", 0), 0u) << error;
}

TEST(ScenarioJson, ReadsTheDriveModelAndItsLongFormOfTheRegeneration) {
  Json json = PaperJson();
  json.erase("regeneration");  // optional: the paper's 0.8
  json["drives"]["trolley"] = {{"motoring_efficiency", 0.9}, {"regeneration_efficiency", 0.7},
                               {"friction", {{"coulomb", 0.2}}}};
  json["drives"]["hoist"] = {{"copper_loss", 1e-3}, {"inertia", 0.4}};
  json["drives"]["auxiliary_power"] = 0.05;
  json["objective"] = {{"peak_weight", 2.0}};
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.drives.trolley.motoring_efficiency, 0.9);
  EXPECT_EQ(scenario.regeneration.trolley, 0.7);
  EXPECT_EQ(scenario.regeneration.hoist, 0.8);
  EXPECT_EQ(scenario.drives.trolley.friction.coulomb, 0.2);
  EXPECT_EQ(scenario.drives.trolley.friction.viscous, 0.0);
  EXPECT_EQ(scenario.drives.trolley.friction.smoothing_speed, 0.01);
  EXPECT_EQ(scenario.drives.hoist.copper_loss, 1e-3);
  EXPECT_EQ(scenario.drives.hoist.inertia, 0.4);
  EXPECT_EQ(scenario.drives.hoist.motoring_efficiency, 1.0);
  EXPECT_EQ(scenario.drives.auxiliary_power, 0.05);
  EXPECT_EQ(scenario.objective.peak_weight, 2.0);
  EXPECT_EQ(scenario.objective.time_scale, 1.0);
  // The short form for the hoist beside the long form for the trolley is fine ...
  json["regeneration"] = {{"hoist", 0.6}};
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.regeneration.hoist, 0.6);
  EXPECT_EQ(scenario.regeneration.trolley, 0.7);
  // ... both for one drive is not, and the message names both fields.
  json["regeneration"]["trolley"] = 0.7;
  ASSERT_FALSE(ParseScenario(json.dump(), &scenario, &error));
  EXPECT_EQ(error.rfind("drives.trolley.regeneration_efficiency: regeneration.trolley gives it "
                        "too",
                        0),
            0u)
      << error;
  // The paper's drives write no drive model back: old files stay as they were.
  const Json written = Json::parse(ScenarioToJson(PaperScenario()));
  EXPECT_EQ(written.at("drives"), Json({{"speed_loop_bandwidth", 5.0}}));
  EXPECT_FALSE(written.at("objective").contains("peak_weight"));
}

TEST(ScenarioJson, ReadsTheGradedGrid) {
  Json json = PaperJson();
  json["discretization"] = {{"grid", "graded"}};
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.discretization.grid, "graded");
  EXPECT_EQ(scenario.discretization.grading, 0.5);  // the default grading
  json["discretization"]["grading"] = 1;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.discretization.grading, 1.0);
}

TEST(ScenarioJson, EachDiscretizationKeyIsOptional) {
  Json json = PaperJson();
  json["discretization"] = {{"degree", 3}};
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.discretization.degree, 3);
  EXPECT_EQ(scenario.discretization.intervals, Discretization().intervals);
  EXPECT_EQ(scenario.discretization.aux_degree, Discretization().aux_degree);

  json["discretization"] = Json::object();
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.discretization.degree, Discretization().degree);
}

// The phase kind brings its own defaults: {"phases": "spatial"} alone is the paper's exact
// setting, N 100 of degree 1; without `phases` the rest keeps the timed ends' N 30, d 2, 8.
TEST(ScenarioJson, TheKeysLeftOutTakeTheDefaultsOfTheNamedPhases) {
  Json json = PaperJson();
  json["discretization"] = {{"phases", "spatial"}};
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.discretization.phases, kSpatialPhases);
  EXPECT_EQ(scenario.discretization.intervals, 100);
  EXPECT_EQ(scenario.discretization.degree, 1);
  json["discretization"] = {{"intervals", 40}};
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.discretization.phases, kTimedEndsPhases);
  EXPECT_EQ(scenario.discretization.intervals, 40);
  EXPECT_EQ(scenario.discretization.degree, 2);
  EXPECT_EQ(scenario.discretization.time_intervals, 8);
  json["discretization"] = {{"phases", "spatial"}, {"degree", 3}};
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.discretization.intervals, 100);
  EXPECT_EQ(scenario.discretization.degree, 3);
  // An unknown kind is named, not silently given defaults.
  json["discretization"] = {{"phases", "three"}};
  EXPECT_FALSE(ParseScenario(json.dump(), &scenario, &error));
  EXPECT_EQ(error.rfind("discretization.phases: unknown phases \"three\"", 0), 0u) << error;
}

TEST(DiscretizationLabel, SaysThePhasesAndTheGrid) {
  EXPECT_EQ(DiscretizationLabel(DefaultDiscretization(kTimedEndsPhases)),
            "timed ends (8 time intervals per end), N 30, degree 2, aux_degree 1, uniform grid");
  Discretization paper = DefaultDiscretization(kSpatialPhases);
  paper.grid = kGradedGrid;
  EXPECT_EQ(DiscretizationLabel(paper),
            "spatial phase, N 100, degree 1, aux_degree 1, graded grid (grading 0.5)");
}

TEST(ScenarioJson, IntegralFloatsCountAsIntegersAndIntegersAsNumbers) {
  Json json = PaperJson();
  json["discretization"]["intervals"] = 50.0;
  json["rail_height"] = 1;
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_EQ(scenario.discretization.intervals, 50);
  EXPECT_EQ(scenario.rail_height, 1.0);
}

TEST(ScenarioJson, StacksMayBeEmpty) {
  Json json = PaperJson();
  json["stacks"] = Json::array();
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(json.dump(), &scenario, &error)) << error;
  EXPECT_TRUE(scenario.stacks.empty());
  EXPECT_EQ(scenario.StackHeightAt(0.5), 0.0);
}

TEST(ScenarioJson, LeavesTheScenarioUntouchedOnError) {
  Json json = PaperJson();
  json["crane"]["gravity"] = -1;
  Scenario scenario;
  scenario.name = "untouched";
  std::string error;
  ASSERT_FALSE(ParseScenario(json.dump(), &scenario, &error));
  EXPECT_EQ(scenario.name, "untouched");
}

struct BadInput {
  const char* name;
  std::string text;
  const char* expected;  // the message starts with this
};

void PrintTo(const BadInput& input, std::ostream* os) { *os << input.name; }

// The paper scenario changed by `edit`.
std::string Edited(const std::function<void(Json&)>& edit) {
  Json json = PaperJson();
  edit(json);
  return json.dump(2);
}

// The paper scenario with one value replaced by literal text JSON cannot build (e.g. 1e400).
std::string WithLiteral(const std::function<Json&(Json&)>& field, const std::string& literal) {
  const std::string marker = "\"@literal@\"";
  Json json = PaperJson();
  field(json) = "@literal@";
  std::string text = json.dump(2);
  text.replace(text.find(marker), marker.size(), literal);
  return text;
}

class BadScenarioInput : public testing::TestWithParam<BadInput> {};

TEST_P(BadScenarioInput, IsRejectedWithAClearMessage) {
  const BadInput& input = GetParam();
  Scenario scenario;
  std::string error;
  ASSERT_FALSE(ParseScenario(input.text, &scenario, &error)) << input.text;
  EXPECT_EQ(error.rfind(input.expected, 0), 0u) << "message: " << error;
}

const std::vector<BadInput> kBadInputs = {
    {"SyntaxError", "{\n  \"name\": \"x\",\n  \"crane\": {,\n}",
     "invalid JSON at line 3, column 13"},
    {"Truncated", "{\"name\": \"x\"", "invalid JSON at line 1, column 13"},
    {"Empty", "", "invalid JSON at line 1, column 1"},
    {"TrailingGarbage", Edited([](Json&) {}) + "\n}", "invalid JSON at line "},
    {"NaNLiteral", WithLiteral([](Json& j) -> Json& { return j["alpha"]; }, "NaN"),
     "invalid JSON at line "},
    {"NewlineInString", "{\"name\": \"a\nb\"}", "invalid JSON at line 1, column 12"},
    {"TopLevelArray", "[1, 2]", "top level: expected an object, got array"},
    {"UnknownTopLevelField", Edited([](Json& j) { j["colour"] = "red"; }),
     "colour: unknown field"},
    {"UnknownLimitsField", Edited([](Json& j) { j["limits"]["sway"] = 0.1; }),
     "limits.sway: unknown field"},
    {"UnknownStackField", Edited([](Json& j) { j["stacks"][1]["width"] = 1; }),
     "stacks[1].width: unknown field"},
    {"UnknownDiscretizationField",
     Edited([](Json& j) { j["discretization"]["order"] = 2; }),
     "discretization.order: unknown field"},
    {"GridNumber", Edited([](Json& j) { j["discretization"]["grid"] = 1; }),
     "discretization.grid: expected a string, got number"},
    {"GradingString", Edited([](Json& j) { j["discretization"]["grading"] = "0.5"; }),
     "discretization.grading: expected a number, got string"},
    {"ContainerWithoutHeight", Edited([](Json& j) { j["container"] = {{"width", 0.1}}; }),
     "container.height: missing"},
    {"ContainerUnknownField",
     Edited([](Json& j) { j["container"] = {{"width", 0.1}, {"height", 0.1}, {"depth", 1}}; }),
     "container.depth: unknown field"},
    {"ContainerWidthString",
     Edited([](Json& j) { j["container"] = {{"width", "2.438"}, {"height", 0.1}}; }),
     "container.width: expected a number, got string"},
    {"ContainerFootprintOverlapsAHigherStack",
     Edited([](Json& j) { j["container"] = {{"width", 0.25}, {"height", 0.1}}; }),
     "end.depth: at end.x = 1 the container's footprint [0.875, 1.125] overlaps stacks[4]"},
    {"StartEqualsEnd", Edited([](Json& j) { j["end"]["x"] = 0.0; j["stacks"] = Json::array(); }),
     "end.x: must differ from start.x"},
    {"ClearanceNull", Edited([](Json& j) { j["limits"]["clearance"] = nullptr; }),
     "limits.clearance: expected a number, got null"},
    {"DuplicateField", "{\"name\": \"a\", \"name\": \"b\"}", "name: duplicate field"},
    {"DuplicateNestedField",
     WithLiteral([](Json& j) -> Json& { return j["crane"]["gravity"]; }, "9.81, \"gravity\": 1"),
     "crane.gravity: duplicate field"},
    {"MissingGravity", Edited([](Json& j) { j["crane"].erase("gravity"); }),
     "crane.gravity: missing"},
    {"MissingName", Edited([](Json& j) { j.erase("name"); }), "name: missing"},
    {"MissingLimits", Edited([](Json& j) { j.erase("limits"); }), "limits: missing"},
    {"MissingStacks", Edited([](Json& j) { j.erase("stacks"); }), "stacks: missing"},
    {"MissingStackHeight", Edited([](Json& j) { j["stacks"][4].erase("height"); }),
     "stacks[4].height: missing"},
    {"MissingEndDepth", Edited([](Json& j) { j["end"].erase("depth"); }), "end.depth: missing"},
    {"MissingRopeLength", Edited([](Json& j) { j["limits"].erase("rope_length"); }),
     "limits.rope_length: missing"},
    {"RailHeightString", Edited([](Json& j) { j["rail_height"] = "0.75"; }),
     "rail_height: expected a number, got string"},
    {"AlphaBoolean", Edited([](Json& j) { j["alpha"] = true; }),
     "alpha: expected a number, got boolean"},
    {"GravityNull", Edited([](Json& j) { j["crane"]["gravity"] = nullptr; }),
     "crane.gravity: expected a number, got null"},
    {"NameNumber", Edited([](Json& j) { j["name"] = 3; }), "name: expected a string, got number"},
    {"CraneNotObject", Edited([](Json& j) { j["crane"] = 1.2; }),
     "crane: expected an object, got number"},
    {"StacksNotArray", Edited([](Json& j) { j["stacks"] = Json::object(); }),
     "stacks: expected an array, got object"},
    {"StackNotObject", Edited([](Json& j) { j["stacks"][0] = Json::array({0, 0.1, 0.3}); }),
     "stacks[0]: expected an object, got array"},
    {"RangeOfOne", Edited([](Json& j) { j["limits"]["rope_length"] = {0.0}; }),
     "limits.rope_length: expected an array of two numbers [min, max], got an array of 1"},
    {"RangeOfThree", Edited([](Json& j) { j["limits"]["trolley_force"] = {-1, 0, 1}; }),
     "limits.trolley_force: expected an array of two numbers [min, max], got an array of 3"},
    {"RangeNumber", Edited([](Json& j) { j["limits"]["hoist_force"] = 8.0; }),
     "limits.hoist_force: expected an array of two numbers [min, max], got number"},
    {"RangeOfStrings", Edited([](Json& j) { j["limits"]["rope_length"] = {"0", "1"}; }),
     "limits.rope_length[0]: expected a number, got string"},
    {"IntervalsFractional", Edited([](Json& j) { j["discretization"]["intervals"] = 1.5; }),
     "discretization.intervals: expected an integer, got 1.5"},
    {"DegreeString", Edited([](Json& j) { j["discretization"]["degree"] = "2"; }),
     "discretization.degree: expected an integer, got string"},
    {"AuxDegreeHuge", Edited([](Json& j) { j["discretization"]["aux_degree"] = 10000000000; }),
     "discretization.aux_degree: out of range"},
    {"IntervalsNegativeHuge",
     Edited([](Json& j) { j["discretization"]["intervals"] = -10000000000; }),
     "discretization.intervals: out of range"},
    {"RailHeightOverflows", WithLiteral([](Json& j) -> Json& { return j["rail_height"]; }, "1e400"),
     "rail_height: not a finite number"},
    {"RopeMaxOverflows",
     WithLiteral([](Json& j) -> Json& { return j["limits"]["rope_length"][1]; }, "-1e400"),
     "limits.rope_length[1]: not a finite number"},
    {"StackHeightOverflows",
     WithLiteral([](Json& j) -> Json& { return j["stacks"][2]["height"]; }, "1e999"),
     "stacks[2].height: not a finite number"},
    // Parsed fine, then rejected by Scenario::IsValid.
    {"GravityNegative", Edited([](Json& j) { j["crane"]["gravity"] = -9.81; }),
     "crane.gravity: must be > 0"},
    {"AlphaZero", Edited([](Json& j) { j["alpha"] = 0; }), "alpha: must be in (0, 1]"},
    {"IntervalsOne", Edited([](Json& j) { j["discretization"]["intervals"] = 1; }),
     "discretization.intervals: must be in 2..5000 (got 1)"},
    // A typo that once hung the solve while it built a transcription too large to hold.
    {"IntervalsHundredMillion",
     Edited([](Json& j) { j["discretization"]["intervals"] = 100000000; }),
     "discretization.intervals: must be in 2..5000 (got 100000000)"},
    {"GridUnknown", Edited([](Json& j) { j["discretization"]["grid"] = "chebyshev"; }),
     "discretization.grid: unknown grid \"chebyshev\""},
    {"PhasesUnknown", Edited([](Json& j) { j["discretization"]["phases"] = "three"; }),
     "discretization.phases: unknown phases \"three\" (expected \"timed_ends\" or \"spatial\")"},
    {"PhasesNumber", Edited([](Json& j) { j["discretization"]["phases"] = 3; }),
     "discretization.phases: expected a string, got number"},
    {"TimeIntervalsZero", Edited([](Json& j) { j["discretization"]["time_intervals"] = 0; }),
     "discretization.time_intervals: must be in 1..100"},
    {"TimeIntervalsFractional",
     Edited([](Json& j) { j["discretization"]["time_intervals"] = 2.5; }),
     "discretization.time_intervals: expected an integer, got 2.5"},
    {"GradingAboveOne", Edited([](Json& j) { j["discretization"]["grading"] = 2; }),
     "discretization.grading: must be in [0, 1]"},
    {"TrolleySpeedNull", Edited([](Json& j) { j["limits"]["trolley_speed"] = nullptr; }),
     "limits.trolley_speed: expected a number, got null"},
    {"HoistSpeedText", Edited([](Json& j) { j["limits"]["hoist_speed"] = "1.5 m/s"; }),
     "limits.hoist_speed: expected a number, got string"},
    {"TrolleyPowerNegative", Edited([](Json& j) { j["limits"]["trolley_power"] = -1.0; }),
     "limits.trolley_power: must be > 0 [W] (got -1)"},
    {"GridPowerZero", Edited([](Json& j) { j["limits"]["grid_power"] = 0; }),
     "limits.grid_power: must be > 0 [W] (got 0)"},
    {"ClearanceNegative", Edited([](Json& j) { j["limits"]["clearance"] = -0.5; }),
     "limits.clearance: must be >= 0"},
    {"ClearanceTooLarge", Edited([](Json& j) { j["limits"]["clearance"] = 0.1; }),
     "limits.clearance: leaves the payload no depth to pass over stacks[4]"},
    {"StacksOverlap", Edited([](Json& j) { j["stacks"][1]["from"] = 0.05; }),
     "stacks[1]: overlaps stacks[0]"},
    {"EmptyForceRange", Edited([](Json& j) { j["limits"]["trolley_force"] = {0.5, 0.5}; }),
     "limits.trolley_force: empty range"},
    {"UnknownDriveField",
     Edited([](Json& j) { j["drives"]["hoist"] = {{"efficiency", 0.9}}; }),
     "drives.hoist.efficiency: unknown field"},
    {"UnknownFrictionField",
     Edited([](Json& j) { j["drives"]["trolley"] = {{"friction", {{"static", 1.0}}}}; }),
     "drives.trolley.friction.static: unknown field"},
    {"DriveNotObject", Edited([](Json& j) { j["drives"]["trolley"] = 0.9; }),
     "drives.trolley: expected an object"},
    {"CopperLossString", Edited([](Json& j) { j["drives"]["hoist"] = {{"copper_loss", "1e-3"}}; }),
     "drives.hoist.copper_loss: expected a number, got string"},
    {"RegenerationEfficiencyAboveOne",
     Edited([](Json& j) {
       j.erase("regeneration");
       j["drives"]["hoist"] = {{"regeneration_efficiency", 1.5}};
     }),
     "regeneration.hoist: must be in [0, 1]"},
    {"MotoringEfficiencyNegative",
     Edited([](Json& j) { j["drives"]["trolley"] = {{"motoring_efficiency", -0.9}}; }),
     "drives.trolley.motoring_efficiency: must be in (0, 1]"},
    {"AuxiliaryPowerNegative", Edited([](Json& j) { j["drives"]["auxiliary_power"] = -5.0; }),
     "drives.auxiliary_power: must be a finite number >= 0 [W]"},
    {"PeakWeightNegative", Edited([](Json& j) { j["objective"] = {{"peak_weight", -1.0}}; }),
     "objective.peak_weight: must be a finite number >= 0 [J/W]"},
};

INSTANTIATE_TEST_SUITE_P(EachCase, BadScenarioInput, testing::ValuesIn(kBadInputs),
                         [](const testing::TestParamInfo<BadInput>& info) {
                           return std::string(info.param.name);
                         });

TEST(ScenarioJson, AlphaZeroExplainsWhyThereIsNoOptimum) {
  Scenario scenario;
  std::string error;
  ASSERT_FALSE(ParseScenario(Edited([](Json& j) { j["alpha"] = 0.0; }), &scenario, &error));
  EXPECT_NE(error.find("slower is always cheaper"), std::string::npos) << error;
}

TEST(ScenarioJson, UnknownFieldListsTheKnownOnes) {
  Scenario scenario;
  std::string error;
  ASSERT_FALSE(
      ParseScenario(Edited([](Json& j) { j["limits"]["sway"] = 0.1; }), &scenario, &error));
  EXPECT_NE(error.find("sway_angle"), std::string::npos) << error;
}

class LoadScenarioFile : public TemporaryDirectoryTest {};

TEST_F(LoadScenarioFile, MissingFileNamesThePathAndTheReason) {
  const std::string path = (directory_ / "no_such_scenario.json").string();
  Scenario scenario;
  std::string error;
  ASSERT_FALSE(LoadScenario(path, &scenario, &error));
  EXPECT_NE(error.find(path), std::string::npos) << error;
  EXPECT_NE(error.find(std::strerror(ENOENT)), std::string::npos) << error;
}

TEST_F(LoadScenarioFile, DirectoryIsUnreadable) {
  Scenario scenario;
  std::string error;
  ASSERT_FALSE(LoadScenario(directory_.string(), &scenario, &error));
  EXPECT_NE(error.find(directory_.string()), std::string::npos) << error;
  EXPECT_NE(error.find(std::strerror(EISDIR)), std::string::npos) << error;
}

TEST_F(LoadScenarioFile, ErrorsInAFileStartWithItsPath) {
  const fs::path path = directory_ / "bad.json";
  std::ofstream(path) << "{\n  \"name\": \"bad\"\n  \"crane\": {}\n}\n";
  Scenario scenario;
  std::string error;
  ASSERT_FALSE(LoadScenario(path.string(), &scenario, &error));
  // The missing comma shows at the end of the token after it, the last byte the parser read.
  EXPECT_EQ(error.rfind(path.string() + ": invalid JSON at line 3, column 9", 0), 0u) << error;
}

TEST_F(LoadScenarioFile, ReadsAValidFile) {
  const fs::path path = directory_ / "flat.json";
  Scenario flat = PaperScenario(kSpatialPhases);
  flat.name = "flat";
  flat.stacks.clear();
  std::ofstream(path) << ScenarioToJson(flat);
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(LoadScenario(path.string(), &scenario, &error)) << error;
  ExpectScenariosEqual(scenario, flat);
}

// ---------------------------------------------------------------------------------------------
// Writing files

class AtomicFile : public TemporaryDirectoryTest {};

TEST_F(AtomicFile, WritesAndReplacesLeavingNoTemporaryFile) {
  const fs::path path = directory_ / "out.txt";
  std::string error;
  ASSERT_TRUE(WriteFileAtomically(path.string(), "first version, longer\n", &error)) << error;
  EXPECT_EQ(ReadFile(path), "first version, longer\n");
  ASSERT_TRUE(WriteFileAtomically(path.string(), "second\n", &error)) << error;
  EXPECT_EQ(ReadFile(path), "second\n");
  ASSERT_TRUE(WriteFileAtomically(path.string(), "", &error)) << error;
  EXPECT_EQ(ReadFile(path), "");
  EXPECT_EQ(FileNames(directory_), std::vector<std::string>{"out.txt"});
}

TEST_F(AtomicFile, FailureNamesThePathAndLeavesNothing) {
  const fs::path path = directory_ / "missing_folder" / "out.txt";
  std::string error;
  ASSERT_FALSE(WriteFileAtomically(path.string(), "data", &error));
  EXPECT_NE(error.find(path.string()), std::string::npos) << error;
  EXPECT_NE(error.find(std::strerror(ENOENT)), std::string::npos) << error;
  EXPECT_TRUE(FileNames(directory_).empty());
}

TEST_F(AtomicFile, RenameOntoADirectoryFailsAndRemovesTheTemporaryFile) {
  const fs::path path = directory_ / "taken";
  fs::create_directory(path);
  std::string error;
  ASSERT_FALSE(WriteFileAtomically(path.string(), "data", &error));
  EXPECT_NE(error.find(path.string()), std::string::npos) << error;
  EXPECT_EQ(FileNames(directory_), std::vector<std::string>{"taken"});
}

Solution DummySolution() {
  Solution solution;
  solution.scenario = PaperScenario(kSpatialPhases);
  solution.scenario.discretization.intervals = 2;
  solution.summary.status = SolveStatus::kConverged;
  solution.summary.solver_status = "Solve_Succeeded";
  solution.summary.iterations = 42;
  solution.summary.objective = 1.474;
  solution.summary.wall_time = 0.25;
  solution.summary.evaluation_time = 0.05;
  solution.summary.solver_time = 0.2;
  solution.summary.num_variables = 123;
  solution.summary.num_constraints = 100;
  solution.summary.jacobian_nonzeros = 456;
  solution.summary.hessian_nonzeros = 789;
  solution.final_time = 2.75;
  solution.energy_trolley = 0.125;
  solution.energy_hoist = 0.0703125;
  for (int i = 0; i < 3; ++i) {
    TrajectoryPoint point;
    point.x_p = 0.5 * i;
    point.t = 1.375 * i;
    point.dx_p = i == 1 ? 0.1 + 0.2 : 0.0;  // needs all 17 digits
    point.y_p = 0.3;
    point.l = 0.3;
    point.theta = i == 1 ? -1.0 / 3.0 : 0.0;
    point.E_T = 0.0625 * i;
    point.E_H = 0.03515625 * i;
    point.F_T = 1.0 - i;
    point.F_H = 5.886;
    point.z_T = 1e-300;
    point.stack_height = solution.scenario.StackHeightAt(point.x_p);
    point.clearance = solution.scenario.MaxDepthAt(point.x_p) - point.y_p;
    point.is_interval_end = true;
    point.interval = i < 2 ? i : 1;
    solution.trajectory.push_back(point);
  }
  return solution;
}

const std::vector<std::string> kExpectedColumns = {
    "x_p", "t",   "dx_p", "y_p", "dy_p", "l",   "dl",  "theta",        "dtheta",   "E_T",
    "E_H", "F_T", "F_H",  "P_T", "P_H",  "z_T", "z_H", "stack_height", "clearance",
    "trolley_speed", "P_grid", "phase", "P_storage", "SOC"};

TEST(SolutionJson, ColumnsAreTheDocumentedOnes) {
  int count = 0;
  const char* const* columns = TrajectoryColumns(&count);
  ASSERT_EQ(count, static_cast<int>(kExpectedColumns.size()));
  for (int i = 0; i < count; ++i) EXPECT_EQ(columns[i], kExpectedColumns[i]);
}

TEST(SolutionJson, IsTheSameDocumentAtEveryIndent) {
  Solution solution = DummySolution();
  Solution longer = solution;
  longer.trajectory.resize(10, solution.trajectory.back());
  const auto lines = [](const std::string& text) {
    return std::count(text.begin(), text.end(), '\n');
  };
  const Json compact = Json::parse(SolutionToJson(solution, -1));
  for (int indent : {0, 2, 4}) {
    const std::string text = SolutionToJson(solution, indent);
    EXPECT_EQ(Json::parse(text), compact) << "indent " << indent;
    // One line per trajectory row, not one per number.
    EXPECT_EQ(lines(SolutionToJson(longer, indent)) - lines(text), 7) << text;
  }
  solution.trajectory.clear();
  EXPECT_TRUE(Json::parse(SolutionToJson(solution)).at("trajectory").at("rows").empty());
  EXPECT_EQ(TrajectoryToCsv(solution).find('\n'), TrajectoryToCsv(solution).size() - 1);
}

class WriteSolutionFiles : public TemporaryDirectoryTest {};

TEST_F(WriteSolutionFiles, RefusesASolveThatDidNotConverge) {
  for (SolveStatus status :
       {SolveStatus::kInfeasible, SolveStatus::kIterationLimit, SolveStatus::kFailed,
        SolveStatus::kInvalidInput}) {
    Solution solution = DummySolution();
    solution.summary.status = status;
    const fs::path out = directory_ / "out";
    std::string error;
    EXPECT_FALSE(WriteSolution(out.string(), solution, &error));
    EXPECT_NE(error.find("did not converge"), std::string::npos) << error;
    EXPECT_FALSE(fs::exists(out / "solution.json"));
    EXPECT_FALSE(fs::exists(out / "trajectory.csv"));
  }
  EXPECT_TRUE(FileNames(directory_).empty());
}

TEST_F(WriteSolutionFiles, WritesBothFilesCreatingTheDirectory) {
  const Solution solution = DummySolution();
  const fs::path out = directory_ / "nested" / "run";
  std::string error;
  ASSERT_TRUE(WriteSolution(out.string(), solution, &error)) << error;
  EXPECT_EQ(FileNames(out), (std::vector<std::string>{"solution.json", "trajectory.csv"}));

  // trajectory.csv: the header, then one exactly round-tripping row per point.
  std::istringstream csv(ReadFile(out / "trajectory.csv"));
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  std::string header;
  for (const std::string& column : kExpectedColumns) header += (header.empty() ? "" : ",") + column;
  EXPECT_EQ(line, header);
  size_t rows = 0;
  while (std::getline(csv, line)) {
    ASSERT_LT(rows, solution.trajectory.size());
    std::vector<double> values;
    std::istringstream cells(line);
    std::string cell;
    while (std::getline(cells, cell, ',')) values.push_back(std::strtod(cell.c_str(), nullptr));
    ASSERT_EQ(values.size(), kExpectedColumns.size()) << line;
    const TrajectoryPoint& point = solution.trajectory[rows];
    EXPECT_EQ(values[0], point.x_p);
    EXPECT_EQ(values[2], point.dx_p);
    EXPECT_EQ(values[7], point.theta);
    EXPECT_EQ(values[15], point.z_T);
    EXPECT_EQ(values[18], point.clearance);
    ++rows;
  }
  EXPECT_EQ(rows, solution.trajectory.size());

  const Json json = Json::parse(ReadFile(out / "solution.json"));
  EXPECT_EQ(json.at("status"), ToString(SolveStatus::kConverged));
  EXPECT_EQ(json.at("solver_status"), "Solve_Succeeded");
  EXPECT_EQ(json.at("message"), "");
  EXPECT_EQ(json.at("alpha"), 0.5);
  EXPECT_EQ(json.at("objective"), 1.474);
  EXPECT_EQ(json.at("final_time"), 2.75);
  EXPECT_EQ(json.at("energy").at("trolley"), 0.125);
  EXPECT_EQ(json.at("energy").at("hoist"), 0.0703125);
  EXPECT_EQ(json.at("energy").at("total"), 0.1953125);
  EXPECT_EQ(json.at("iterations"), 42);
  EXPECT_EQ(json.at("timing").at("wall_s"), 0.25);
  EXPECT_EQ(json.at("timing").at("evaluation_s"), 0.05);
  EXPECT_EQ(json.at("timing").at("solver_s"), 0.2);
  EXPECT_EQ(json.at("problem_size").at("variables"), 123);
  EXPECT_EQ(json.at("problem_size").at("constraints"), 100);
  EXPECT_EQ(json.at("problem_size").at("jacobian_nonzeros"), 456);
  EXPECT_EQ(json.at("problem_size").at("hessian_nonzeros"), 789);

  Scenario scenario;
  ASSERT_TRUE(ParseScenario(json.at("scenario").dump(), &scenario, &error)) << error;
  ExpectScenariosEqual(scenario, solution.scenario);

  const Json& trajectory = json.at("trajectory");
  EXPECT_EQ(trajectory.at("columns").get<std::vector<std::string>>(), kExpectedColumns);
  const Json& json_rows = trajectory.at("rows");
  ASSERT_EQ(json_rows.size(), solution.trajectory.size());
  for (size_t i = 0; i < json_rows.size(); ++i) {
    ASSERT_EQ(json_rows[i].size(), kExpectedColumns.size());
    EXPECT_EQ(json_rows[i][0], solution.trajectory[i].x_p);
    EXPECT_EQ(json_rows[i][2], solution.trajectory[i].dx_p);
    EXPECT_EQ(json_rows[i][7], solution.trajectory[i].theta);
    EXPECT_EQ(json_rows[i][12], solution.trajectory[i].F_H);
    EXPECT_EQ(json_rows[i][17], solution.trajectory[i].stack_height);
  }
}

TEST_F(WriteSolutionFiles, OverwritesAnEarlierSolution) {
  const fs::path out = directory_ / "run";
  Solution solution = DummySolution();
  std::string error;
  ASSERT_TRUE(WriteSolution(out.string(), solution, &error)) << error;
  solution.trajectory.resize(1);
  solution.final_time = 3.5;
  ASSERT_TRUE(WriteSolution(out.string(), solution, &error)) << error;
  EXPECT_EQ(Json::parse(ReadFile(out / "solution.json")).at("final_time"), 3.5);
  const std::string csv = ReadFile(out / "trajectory.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 2);
  EXPECT_EQ(FileNames(out), (std::vector<std::string>{"solution.json", "trajectory.csv"}));
}

TEST_F(WriteSolutionFiles, FailsWhenTheDirectoryIsAFile) {
  const fs::path out = directory_ / "occupied";
  std::ofstream(out) << "not a directory";
  std::string error;
  EXPECT_FALSE(WriteSolution(out.string(), DummySolution(), &error));
  EXPECT_NE(error.find(out.string()), std::string::npos) << error;
}

}  // namespace
}  // namespace stsopt
