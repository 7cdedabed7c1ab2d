// Bay files: the schema, and every bad input named by its field before any solve.
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "stsopt/bay.h"
#include "stsopt/io.h"

namespace stsopt {
namespace {

using Json = nlohmann::json;

const std::string kSmallBay = std::string(STSOPT_SOURCE_DIR) + "/tests/data/small_bay.json";

Json SmallBayJson() {
  std::ifstream file(kSmallBay);
  std::stringstream text;
  text << file.rdbuf();
  return Json::parse(text.str());
}

TEST(BayFile, ReadsEveryField) {
  Bay bay;
  std::string error;
  ASSERT_TRUE(LoadBay(kSmallBay, &bay, &error)) << error;
  EXPECT_EQ(bay.name, "small-bay");
  EXPECT_EQ(bay.crane.trolley_mass, 35000.0);
  EXPECT_EQ(bay.rail_height, 40.0);
  EXPECT_EQ(bay.limits.hoist_force.max, 681200.0);
  EXPECT_EQ(bay.limits.hoist_speed, 1.5);
  EXPECT_EQ(bay.limits.clearance, 0.5);
  EXPECT_EQ(bay.discretization.intervals, 12);
  EXPECT_EQ(bay.discretization.time_intervals, 4);
  EXPECT_EQ(bay.objective.energy_scale, 3.6e6);
  EXPECT_EQ(bay.spreader.mass, 10000.0);
  EXPECT_EQ(bay.spreader.hoist_speed, 3.0);
  EXPECT_FALSE(bay.spreader.height.has_value());
  ASSERT_EQ(bay.ship.rows.size(), 3u);
  EXPECT_EQ(bay.ship.rows[1].x, 22.5);
  EXPECT_EQ(bay.ship.rows[1].width, kIsoContainerWidth);  // the default
  ASSERT_EQ(bay.ship.rows[1].boxes.size(), 2u);
  EXPECT_EQ(bay.ship.rows[1].boxes[1].height, 2.896);
  EXPECT_EQ(bay.ship.rows[1].boxes[1].mass, 12000.0);
  EXPECT_FALSE(bay.ship.hold.has_value());
  ASSERT_EQ(bay.obstacles.size(), 1u);
  EXPECT_EQ(bay.obstacles[0].height, 14.5);
  ASSERT_EQ(bay.lanes.size(), 2u);
  EXPECT_EQ(bay.lanes[1].x, -5.0);
  EXPECT_EQ(bay.lanes[1].surface, 1.5);
  EXPECT_EQ(bay.sequence.kind, kDischargeSequence);
  EXPECT_EQ(bay.alpha, 0.5);
}

TEST(BayFile, ReadsHoldLoadAndExplicitSequences) {
  Json json = SmallBayJson();
  json["ship"]["hold"] = {{"cell_guide_top", 17.5}};
  json["spreader"]["height"] = 1.2;
  json["quay"]["lanes"][0]["width"] = 3.0;
  json["sequence"] = Json::array({{{"from", {{"row", 2}}}, {"to", {{"lane", 1}}}}});
  Bay bay;
  std::string error;
  ASSERT_TRUE(ParseBay(json.dump(), &bay, &error)) << error;
  ASSERT_TRUE(bay.ship.hold.has_value());
  EXPECT_EQ(bay.ship.hold->cell_guide_top, 17.5);
  EXPECT_EQ(bay.spreader.height, 1.2);
  EXPECT_EQ(bay.lanes[0].width, 3.0);
  EXPECT_EQ(bay.sequence.kind, kExplicitSequence);
  ASSERT_EQ(bay.sequence.moves.size(), 1u);
  EXPECT_TRUE((bay.sequence.moves[0].from == BayPlace{BayPlace::Kind::kRow, 2}));
  EXPECT_TRUE((bay.sequence.moves[0].to == BayPlace{BayPlace::Kind::kLane, 1}));

  json = SmallBayJson();
  json["sequence"] = "load";
  for (Json& row : json["ship"]["rows"]) row["boxes"] = Json::array();
  json["quay"]["lanes"][0]["boxes"] = {{{"mass", 21000.0}, {"height", 2.591}, {"row", 2}}};
  ASSERT_TRUE(ParseBay(json.dump(), &bay, &error)) << error;
  EXPECT_EQ(bay.sequence.kind, kLoadSequence);
  ASSERT_EQ(bay.lanes[0].boxes.size(), 1u);
  EXPECT_EQ(bay.lanes[0].boxes[0].row, 2);
  EXPECT_EQ(bay.lanes[0].boxes[0].mass, 21000.0);
}

struct BadBay {
  const char* what;
  std::function<void(Json*)> edit;
  const char* message;  // what the error starts with
};

TEST(BayFile, BadInputNamesTheField) {
  const std::vector<BadBay> cases = {
      {"payload mass", [](Json* j) { (*j)["crane"]["payload_mass"] = 40000.0; },
       "crane.payload_mass: not in a bay file: each laden leg carries its box's mass plus "
       "spreader.mass"},
      {"unknown top-level field", [](Json* j) { (*j)["stacks"] = Json::array(); },
       "stacks: unknown field"},
      {"unknown box field", [](Json* j) { (*j)["ship"]["rows"][0]["boxes"][0]["colour"] = "red"; },
       "ship.rows[0].boxes[0].colour: unknown field"},
      {"negative box mass", [](Json* j) { (*j)["ship"]["rows"][1]["boxes"][0]["mass"] = -1.0; },
       "ship.rows[1].boxes[0].mass: must be > 0 [kg] (got -1)"},
      {"box height a string", [](Json* j) { (*j)["ship"]["rows"][2]["boxes"][0]["height"] = "9"; },
       "ship.rows[2].boxes[0].height: expected a number, got string"},
      {"no spreader width", [](Json* j) { (*j)["spreader"].erase("width"); },
       "spreader.width: missing"},
      {"spreader hoist speed 0", [](Json* j) { (*j)["spreader"]["hoist_speed"] = 0.0; },
       "spreader.hoist_speed: must be > 0 [m/s] (got 0)"},
      {"no lanes", [](Json* j) { (*j)["quay"]["lanes"] = Json::array(); },
       "quay.lanes: at least one lane (got none)"},
      {"no rows", [](Json* j) { (*j)["ship"]["rows"] = Json::array(); },
       "ship.rows: at least one row (got none)"},
      {"negative base", [](Json* j) { (*j)["ship"]["rows"][2]["base"] = -0.5; },
       "ship.rows[2].base: must be >= 0 [m] (got -0.5)"},
      {"unknown sequence", [](Json* j) { (*j)["sequence"] = "restow"; },
       "sequence: unknown sequence \"restow\""},
      {"sequence a number", [](Json* j) { (*j)["sequence"] = 3; },
       "sequence: expected \"discharge\", \"load\" or an array of moves, got number"},
      {"lane boxes in a discharge",
       [](Json* j) {
         (*j)["quay"]["lanes"][0]["boxes"] = {{{"mass", 1e4}, {"height", 2.591}}};
       },
       "quay.lanes[0].boxes: only with \"sequence\": \"load\""},
      {"overlapping rows", [](Json* j) { (*j)["ship"]["rows"][1]["x"] = 21.0; },
       "ship.rows[1]: its cell [19.781, 22.219] overlaps ship.rows[0] [18.781, 21.219]"},
      {"obstacle over a row",
       [](Json* j) { (*j)["obstacles"][0] = {{"from", 24.0}, {"to", 24.5}, {"height", 16.0}}; },
       "obstacles[0]: [24, 24.5] overlaps ship.rows[2] [23.781, 26.219]"},
      {"lane under the ship", [](Json* j) { (*j)["quay"]["lanes"][1]["x"] = 22.0; },
       "quay.lanes[1].x: 22 lies in ship.rows[1]'s cell [21.281, 23.719]"},
      {"limits a string", [](Json* j) { (*j)["limits"]["sway_angle"] = "0.1"; },
       "limits.sway_angle: expected a number, got string"},
      {"storage", [](Json* j) {
         (*j)["drives"] = {{"storage", {{"capacity", 1e7}, {"power", 1e6}, {"efficiency", 0.9},
                                        {"initial_charge", 0.0}}}};
       },
       "drives.storage: not in a bay file"},
      {"move from row to row",
       [](Json* j) { (*j)["sequence"] = {{{"from", {{"row", 0}}}, {"to", {{"row", 1}}}}}; },
       "sequence[0]: a move goes from a ship row to a quay lane or from a lane to a row"},
      {"move to a lane that is not there",
       [](Json* j) { (*j)["sequence"] = {{{"from", {{"row", 0}}}, {"to", {{"lane", 2}}}}}; },
       "sequence[0].to: no such lane (2 given; got 2)"},
      {"place with both keys",
       [](Json* j) {
         (*j)["sequence"] = {{{"from", {{"row", 0}, {"lane", 0}}}, {"to", {{"lane", 1}}}}};
       },
       "sequence[0].from: expected {\"row\": index} or {\"lane\": index}"},
      {"row emptied twice",
       [](Json* j) {
         (*j)["sequence"] = {{{"from", {{"row", 2}}}, {"to", {{"lane", 0}}}},
                             {{"from", {{"row", 2}}}, {"to", {{"lane", 1}}}}};
       },
       "sequence[1].from: ship.rows[2] has no box left to discharge"},
      {"empty leg that does not travel",
       [](Json* j) {
         (*j)["quay"]["lanes"][0]["boxes"] = {{{"mass", 1e4}, {"height", 2.591}}};
         (*j)["sequence"] = {{{"from", {{"row", 2}}}, {"to", {{"lane", 0}}}},
                             {{"from", {{"lane", 0}}}, {"to", {{"row", 2}}}}};
       },
       "sequence[1].from: picks at quay.lanes[0], where the move before it set down"},
      {"load box without its row",
       [](Json* j) {
         (*j)["sequence"] = "load";
         (*j)["quay"]["lanes"][0]["boxes"] = {{{"mass", 1e4}, {"height", 2.591}}};
       },
       "quay.lanes[0].boxes[0].row: missing: with \"sequence\": \"load\""},
      {"load onto a row that is not there",
       [](Json* j) {
         (*j)["sequence"] = "load";
         (*j)["quay"]["lanes"][1]["boxes"] = {{{"mass", 1e4}, {"height", 2.591}, {"row", 3}}};
       },
       "quay.lanes[1].boxes[0].row: no such row (ship.rows has 3; got 3)"},
      {"nothing to discharge",
       [](Json* j) {
         for (Json& row : (*j)["ship"]["rows"]) row["boxes"] = Json::array();
       },
       "ship.rows: no box to discharge"},
      {"too many boxes",
       [](Json* j) {
         Json& boxes = (*j)["ship"]["rows"][0]["boxes"];
         while (boxes.size() <= kMaxBayBoxes) boxes.push_back(boxes[0]);
       },
       "ship.rows and quay.lanes: at most 2000 (boxes in all; a mega-max bay holds about 600; "
       "got 2004)"},
      {"too many lanes",
       [](Json* j) {
         Json& lanes = (*j)["quay"]["lanes"];
         for (int k = 0; k < kMaxBayLanes; ++k) lanes.push_back({{"x", -20.0 - 3 * k}, {"surface", 1.5}});
       },
       "quay.lanes: at most 20 (a crane serves a few; got 22)"},
      // A leg's own scenario check, named by its move and leg.
      {"box too heavy to lift",
       [](Json* j) { (*j)["ship"]["rows"][0]["boxes"][1]["mass"] = 70000.0; },
       "move 2, laden leg (ship.rows[0].boxes[1], ship.rows[0] to quay.lanes[1]): "
       "limits.hoist_force: [0, 681200] N cannot hold and lift the payload"},
      {"box taller than the rail allows",
       [](Json* j) { (*j)["ship"]["rows"][2]["boxes"][0]["height"] = 4.6; },
       // 19.1 m high, row 2 is now discharged third.
       "move 3, laden leg (ship.rows[2].boxes[0], ship.rows[2] to quay.lanes[0]): "
       "container.height: 4.6 m is more than limits.min_depth = 4.591"},
      {"rope too short for the lanes", [](Json* j) { (*j)["limits"]["rope_length"][1] = 30.0; },
       "move 1, laden leg (ship.rows[1].boxes[1], ship.rows[1] to quay.lanes[0]): "
       "limits.rope_length: rope bounds exclude the end depth"},
      {"hold on a spatial phase",
       [](Json* j) {
         (*j)["ship"]["hold"] = {{"cell_guide_top", 17.5}};
         (*j)["discretization"] = {{"phases", "spatial"}};
       },
       // The first pick's bottom, 17.091 m, is below the guides' top.
       "move 1, laden leg (ship.rows[1].boxes[1], ship.rows[1] to quay.lanes[0]): start.lift: "
       "a vertical lift or lowering needs"},
      {"cell guides above the rail's reach",
       [](Json* j) { (*j)["ship"]["hold"] = {{"cell_guide_top", 36.0}}; },
       "move 1, laden leg (ship.rows[1].boxes[1], ship.rows[1] to quay.lanes[0]): start.lift: "},
      {"bad discretization",
       [](Json* j) { (*j)["discretization"]["intervals"] = 1; },
       "move 1, laden leg (ship.rows[1].boxes[1], ship.rows[1] to quay.lanes[0]): "
       "discretization.intervals: must be in 2..5000 (got 1)"},
  };
  for (const BadBay& c : cases) {
    Json json = SmallBayJson();
    c.edit(&json);
    Bay bay;
    std::string error;
    EXPECT_FALSE(ParseBay(json.dump(), &bay, &error)) << c.what;
    EXPECT_EQ(error.rfind(c.message, 0), 0u) << c.what << ": " << error;
  }
}

TEST(BayFile, AFileThatIsNotThereIsNamed) {
  Bay bay;
  std::string error;
  EXPECT_FALSE(LoadBay("/nonexistent/bay.json", &bay, &error));
  EXPECT_EQ(error.rfind("cannot read bay file \"/nonexistent/bay.json\"", 0), 0u) << error;
  // A syntax error carries the file's path and where in it.
  const std::string broken = ::testing::TempDir() + "/broken_bay.json";
  std::ofstream(broken) << "{\"name\": \"x\",\n \"crane\": }";
  EXPECT_FALSE(LoadBay(broken, &bay, &error));
  EXPECT_EQ(error.rfind(broken + ": ", 0), 0u) << error;
  EXPECT_NE(error.find("line 2"), std::string::npos) << error;
}

class PlanCommand : public testing::CliTest {};

// `stsopt plan` refuses a bad bay, or a bad option, before any solve: exit 2, nothing written.
TEST_F(PlanCommand, BadInputExitsTwoAndWritesNothing) {
  Json json = SmallBayJson();
  json["ship"]["rows"][0]["boxes"][1]["mass"] = 70000.0;
  const std::string heavy = (root_ / "heavy.json").string();
  testing::WriteFile(heavy, json.dump());
  testing::ExpectBadInput(Run({"plan", heavy, "--out", Out()}),
                          {heavy + ": move 2, laden leg", "limits.hoist_force"}, work_);
  testing::ExpectBadInput(Run({"plan", kSmallBay, "--alphas", "0,0.5", "--out", Out()}),
                          {"--alphas"}, work_);
  testing::ExpectBadInput(Run({"plan", kSmallBay, "--jobs", "0", "--out", Out()}),
                          {"--jobs: must be >= 1"}, work_);
  testing::ExpectBadInput(Run({"plan", (root_ / "missing.json").string(), "--out", Out()}),
                          {"cannot read bay file"}, work_);
}

}  // namespace
}  // namespace stsopt
