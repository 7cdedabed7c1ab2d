// A bay's moves and legs: the order rule, and each leg's stacks, masses, directions and
// footprints against the boxes still aboard, computed here from the file on their own.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "stsopt/bay.h"
#include "stsopt/solve.h"

namespace stsopt {
namespace {

using Json = nlohmann::json;

const std::string kSmallBay = std::string(STSOPT_SOURCE_DIR) + "/tests/data/small_bay.json";
constexpr double kWidth = 2.438;  // every cell, lane deck and the spreader of the small bay

Json SmallBayJson() {
  std::ifstream file(kSmallBay);
  std::stringstream text;
  text << file.rdbuf();
  return Json::parse(text.str());
}

Bay ParsedBay(const Json& json) {
  Bay bay;
  std::string error;
  EXPECT_TRUE(ParseBay(json.dump(), &bay, &error)) << error;
  return bay;
}

struct Interval {
  double from, to, height;
};

// The boxes aboard as the file gives them, worked through the legs here on their own.
struct Aboard {
  explicit Aboard(const Json& json) : json(json) {
    for (const Json& row : json["ship"]["rows"]) {
      std::vector<double> heights;
      for (const Json& box : row["boxes"]) heights.push_back(box["height"].get<double>());
      rows.push_back(heights);
    }
  }
  double Top(int row) const {
    double top = json["ship"]["rows"][row]["base"].get<double>();
    for (double h : rows[row]) top += h;
    return top;
  }
  double RowX(int row) const { return json["ship"]["rows"][row]["x"].get<double>(); }
  double LaneX(int lane) const { return json["quay"]["lanes"][lane]["x"].get<double>(); }
  double Surface(int lane) const { return json["quay"]["lanes"][lane]["surface"].get<double>(); }
  // Cells at their tops, the fixed obstacles and the lanes' decks.
  std::vector<Interval> Obstacles() const {
    std::vector<Interval> all;
    for (size_t r = 0; r < rows.size(); ++r)
      all.push_back({RowX(r) - kWidth / 2, RowX(r) + kWidth / 2, Top(r)});
    for (const Json& o : json["obstacles"]) all.push_back({o["from"], o["to"], o["height"]});
    for (size_t j = 0; j < json["quay"]["lanes"].size(); ++j)
      all.push_back({LaneX(j) - kWidth / 2, LaneX(j) + kWidth / 2, Surface(j)});
    return all;
  }
  const Json& json;
  std::vector<std::vector<double>> rows;
};

double HeightAt(const std::vector<Interval>& obstacles, double x) {
  double height = 0.0;
  for (const Interval& o : obstacles)
    if (x >= o.from && x <= o.to) height = std::max(height, o.height);
  return height;
}

// The box's mass and height by its name, "ship.rows[r].boxes[k]", read from the file.
Json BoxOf(const Json& json, const std::string& name) {
  int holder = 0, box = 0;
  if (std::sscanf(name.c_str(), "ship.rows[%d].boxes[%d]", &holder, &box) == 2)
    return json["ship"]["rows"][holder]["boxes"][box];
  EXPECT_EQ(std::sscanf(name.c_str(), "quay.lanes[%d].boxes[%d]", &holder, &box), 2) << name;
  return json["quay"]["lanes"][holder]["boxes"][box];
}

void ExpectProfile(const Scenario& leg, const std::vector<Interval>& expected,
                   const std::string& label) {
  const double half = 0.5 * leg.container->width;
  const double from = std::min(leg.start.x, leg.end.x) - half;
  const double to = std::max(leg.start.x, leg.end.x) + half;
  for (int i = 0; i <= 4000; ++i) {
    const double x = from + (to - from) * i / 4000.0;
    ASSERT_EQ(leg.StackHeightAt(x), HeightAt(expected, x)) << label << " at x = " << x;
  }
}

// Every leg of the small bay's discharge against the boxes aboard, worked here from the file.
TEST(BayLegs, EachLegSeesTheBoxesStillAboard) {
  const Json json = SmallBayJson();
  const Bay bay = ParsedBay(json);
  std::vector<BayLeg> legs;
  std::string error;
  ASSERT_TRUE(PlanLegs(bay, &legs, &error)) << error;
  const double rail = json["rail_height"], spreader = json["spreader"]["mass"];
  const int boxes = 5;
  ASSERT_EQ(legs.size(), 2u * boxes - 1);
  Aboard aboard(json);
  double last_box_height = 0.0;
  for (size_t i = 0; i < legs.size(); ++i) {
    const BayLeg& leg = legs[i];
    const Scenario& s = leg.scenario;
    const std::string label = "leg " + std::to_string(i);
    EXPECT_EQ(leg.kind, i % 2 == 0 ? LegKind::kLaden : LegKind::kEmpty) << label;
    EXPECT_EQ(leg.move, static_cast<int>((i + 1) / 2)) << label;
    EXPECT_TRUE(CheckSolvable(s, &error)) << label << ": " << error;
    const Json box = BoxOf(json, leg.box);
    ASSERT_EQ(leg.from.kind, leg.kind == LegKind::kLaden ? BayPlace::Kind::kRow
                                                         : BayPlace::Kind::kLane);
    const int row = leg.kind == LegKind::kLaden ? leg.from.index : leg.to.index;
    const int lane = leg.kind == LegKind::kLaden ? leg.to.index : leg.from.index;
    if (leg.kind == LegKind::kLaden) {
      aboard.rows[row].pop_back();  // the box carried is no obstacle
      EXPECT_EQ(s.crane.payload_mass, box["mass"].get<double>() + spreader) << label;
      EXPECT_EQ(s.container->width, kWidth) << label;
      EXPECT_EQ(s.container->height, box["height"].get<double>()) << label;
      EXPECT_EQ(s.limits.hoist_speed, 1.5) << label;
      EXPECT_EQ(s.start.x, aboard.RowX(row)) << label;
      EXPECT_NEAR(s.start.depth, rail - aboard.Top(row), 1e-12) << label;
      EXPECT_EQ(s.end.x, aboard.LaneX(lane)) << label;
      EXPECT_NEAR(s.end.depth, rail - aboard.Surface(lane), 1e-12) << label;
      EXPECT_TRUE(s.IsLoadingMove()) << label;  // the quay is toward -x
      ExpectProfile(s, aboard.Obstacles(), label);
      last_box_height = box["height"];
    } else {
      EXPECT_EQ(s.crane.payload_mass, spreader) << label;
      EXPECT_EQ(s.container->width, kWidth) << label;
      EXPECT_EQ(s.container->height, bay.limits.min_depth) << label;  // no spreader height
      EXPECT_EQ(s.limits.hoist_speed, 3.0) << label;  // the empty spreader's own
      EXPECT_EQ(s.start.x, aboard.LaneX(lane)) << label;
      // On the box it has just set down, to the box it is to pick.
      const double box_top = aboard.Surface(lane) + last_box_height;
      EXPECT_NEAR(s.start.depth, rail - box_top, 1e-12) << label;
      EXPECT_EQ(s.end.x, aboard.RowX(row)) << label;
      EXPECT_NEAR(s.end.depth, rail - aboard.Top(row), 1e-12) << label;
      EXPECT_FALSE(s.IsLoadingMove()) << label;
      std::vector<Interval> obstacles = aboard.Obstacles();
      obstacles.push_back({aboard.LaneX(lane) - kWidth / 2, aboard.LaneX(lane) + kWidth / 2,
                           box_top});
      ExpectProfile(s, obstacles, label);
    }
    // Off a stack top and onto one (a cell, a box on a deck, a deck): at least the clearance
    // straight up and down, and no less than the time phases need: a centimetre less is refused.
    EXPECT_GE(s.start.vertical_travel, bay.limits.clearance - 1e-9) << label;
    EXPECT_GE(s.end.vertical_travel, bay.limits.clearance - 1e-9) << label;
    Scenario lower_lift = s;
    lower_lift.start.vertical_travel -= 0.01;
    EXPECT_FALSE(CheckSolvable(lower_lift, nullptr)) << label;
    Scenario lower_lower = s;
    lower_lower.end.vertical_travel -= 0.01;
    EXPECT_FALSE(CheckSolvable(lower_lower, nullptr)) << label;
  }
  for (const std::vector<double>& row : aboard.rows) EXPECT_TRUE(row.empty());
}

// The rule, by hand on the small bay: tops 19.682, 19.987 and 17.1 m; the quay at x = -7.5.
TEST(BayMoveOrder, DischargeTakesTheHighestTopThenTheRowNearestTheQuay) {
  const Bay bay = ParsedBay(SmallBayJson());
  std::vector<ResolvedMove> moves;
  std::string error;
  ASSERT_TRUE(ResolveMoves(bay, &moves, &error)) << error;
  // Row 1's high cube first; then row 0's top; then all three at 17.09-17.1 m, one tier
  // (within 1 cm), nearest the quay first, though row 2's 2.6 m box is 9 mm higher.
  const std::vector<std::string> expected = {"ship.rows[1].boxes[1]", "ship.rows[0].boxes[1]",
                                             "ship.rows[0].boxes[0]", "ship.rows[1].boxes[0]",
                                             "ship.rows[2].boxes[0]"};
  ASSERT_EQ(moves.size(), expected.size());
  for (size_t m = 0; m < moves.size(); ++m) {
    EXPECT_EQ(moves[m].box_name, expected[m]) << m;
    EXPECT_TRUE((moves[m].to == BayPlace{BayPlace::Kind::kLane, static_cast<int>(m % 2)})) << m;
  }
  // Row 2 1 cm higher than the tier: its own tier, taken first of the three.
  Json json = SmallBayJson();
  json["ship"]["rows"][2]["boxes"][0]["height"] = 2.591 + 0.0101;
  ASSERT_TRUE(ResolveMoves(ParsedBay(json), &moves, &error)) << error;
  EXPECT_EQ(moves[2].box_name, "ship.rows[2].boxes[0]");
}

// The same rule checked move by move on a bigger random-looking bay, from the file's numbers.
TEST(BayMoveOrder, EveryDischargeMoveIsTheRuleOnTheBoxesLeft) {
  Json json = SmallBayJson();
  json["ship"]["rows"] = Json::array();
  const double heights[] = {2.591, 2.896, 2.591, 2.6};
  for (int r = 0; r < 6; ++r) {
    Json row = {{"x", 15.0 + 2.5 * r}, {"base", r < 3 ? 14.5 : 14.505}, {"boxes", Json::array()}};
    for (int k = 0; k < (r * 7) % 4 + 1; ++k)
      row["boxes"].push_back({{"mass", 15000.0 + 1000 * k}, {"height", heights[(r + k) % 4]}});
    json["ship"]["rows"].push_back(row);
  }
  json["obstacles"] = Json::array();
  const Bay bay = ParsedBay(json);
  std::vector<ResolvedMove> moves;
  std::string error;
  ASSERT_TRUE(ResolveMoves(bay, &moves, &error)) << error;
  Aboard aboard(json);
  const double quay = (aboard.LaneX(0) + aboard.LaneX(1)) / 2;
  size_t total = 0;
  for (const auto& row : aboard.rows) total += row.size();
  ASSERT_EQ(moves.size(), total);
  for (size_t m = 0; m < moves.size(); ++m) {
    double highest = -1.0;
    for (size_t r = 0; r < aboard.rows.size(); ++r)
      if (!aboard.rows[r].empty()) highest = std::max(highest, aboard.Top(r));
    const int chosen = moves[m].from.index;
    ASSERT_FALSE(aboard.rows[chosen].empty());
    EXPECT_GE(aboard.Top(chosen), highest - 0.01) << m;
    for (size_t r = 0; r < aboard.rows.size(); ++r) {
      if (aboard.rows[r].empty() || aboard.Top(r) < highest - 0.01) continue;
      EXPECT_LE(std::abs(aboard.RowX(chosen) - quay), std::abs(aboard.RowX(r) - quay)) << m;
    }
    EXPECT_EQ(moves[m].box_name, "ship.rows[" + std::to_string(chosen) + "].boxes[" +
                                     std::to_string(aboard.rows[chosen].size() - 1) + "]");
    aboard.rows[chosen].pop_back();
  }
}

// Load: the reverse of the final stowage's discharge order, each box from its own lane.
TEST(BayMoveOrder, LoadIsTheReverseOfTheFinalStowagesDischarge) {
  Json load = SmallBayJson();
  Json final_stowage = SmallBayJson();
  load["sequence"] = "load";
  // Row 2 keeps its box aboard; the others come from the lanes.
  load["ship"]["rows"][0]["boxes"] = Json::array();
  load["ship"]["rows"][1]["boxes"] = Json::array();
  load["quay"]["lanes"][0]["boxes"] = {{{"mass", 20000.0}, {"height", 2.591}, {"row", 0}},
                                       {{"mass", 25000.0}, {"height", 2.591}, {"row", 1}}};
  load["quay"]["lanes"][1]["boxes"] = {{{"mass", 15000.0}, {"height", 2.591}, {"row", 0}},
                                       {{"mass", 12000.0}, {"height", 2.896}, {"row", 1}}};
  std::vector<ResolvedMove> loads, discharges;
  std::string error;
  ASSERT_TRUE(ResolveMoves(ParsedBay(load), &loads, &error)) << error;
  ASSERT_TRUE(ResolveMoves(ParsedBay(final_stowage), &discharges, &error)) << error;
  // The final stowage is the small bay's: the loaded boxes, by mass, in reverse discharge order
  // with row 2's box (aboard throughout) left out.
  std::vector<double> expected;
  for (auto it = discharges.rbegin(); it != discharges.rend(); ++it)
    if (it->from.index != 2) expected.push_back(it->box.mass);
  ASSERT_EQ(loads.size(), expected.size());
  const std::map<double, std::string> names = {{20000.0, "quay.lanes[0].boxes[0]"},
                                               {25000.0, "quay.lanes[0].boxes[1]"},
                                               {15000.0, "quay.lanes[1].boxes[0]"},
                                               {12000.0, "quay.lanes[1].boxes[1]"}};
  for (size_t m = 0; m < loads.size(); ++m) {
    EXPECT_EQ(loads[m].box.mass, expected[m]) << m;
    EXPECT_EQ(loads[m].box_name, names.at(expected[m])) << m;
    EXPECT_EQ(loads[m].from.kind, BayPlace::Kind::kLane);
    EXPECT_EQ(loads[m].to.index, BoxOf(load, loads[m].box_name)["row"].get<int>()) << m;
  }
  // The legs run from quay to ship, toward +x, each on the boxes already loaded.
  std::vector<BayLeg> legs;
  ASSERT_TRUE(PlanLegs(ParsedBay(load), &legs, &error)) << error;
  ASSERT_EQ(legs.size(), 2 * loads.size() - 1);
  Aboard aboard(load);
  for (const BayLeg& leg : legs) {
    if (leg.kind == LegKind::kEmpty) {
      EXPECT_TRUE(leg.scenario.IsLoadingMove());
      continue;
    }
    EXPECT_FALSE(leg.scenario.IsLoadingMove());
    const int row = leg.to.index;
    EXPECT_NEAR(leg.scenario.end.depth, 40.0 - aboard.Top(row), 1e-12);
    ExpectProfile(leg.scenario, aboard.Obstacles(), leg.box);
    aboard.rows[row].push_back(BoxOf(load, leg.box)["height"].get<double>());
  }
}

// In a hold every pick and set-down below the cell guides' top rises or descends to it.
TEST(BayLegs, TheHoldsCellGuidesLiftToTheirTop) {
  Json json = SmallBayJson();
  json["ship"]["hold"] = {{"cell_guide_top", 18.5}};
  std::vector<BayLeg> legs;
  std::string error;
  ASSERT_TRUE(PlanLegs(ParsedBay(json), &legs, &error)) << error;
  int lifted = 0;
  for (const BayLeg& leg : legs) {
    const Scenario& s = leg.scenario;
    const RestPoint& ship = leg.kind == LegKind::kLaden ? s.start : s.end;
    const double bottom = 40.0 - ship.depth;
    if (bottom < 18.5) {
      EXPECT_GE(ship.vertical_travel, 18.5 - bottom - 1e-12) << leg.box;
      EXPECT_LE(ship.MoveDepth(), 40.0 - 18.5 + 1e-12) << leg.box;
      ++lifted;
    }
  }
  // Every leg but the first empty one, which lands on row 0's top box, 19.682 m.
  EXPECT_EQ(lifted, 8);
}

// An explicit list: discharges and loads as given, each load's box the lane's next.
TEST(BayMoveOrder, AnExplicitListIsKeptAsGiven) {
  Json json = SmallBayJson();
  json["quay"]["lanes"][0]["boxes"] = {{{"mass", 30000.0}, {"height", 2.591}}};
  json["sequence"] = {{{"from", {{"row", 1}}}, {"to", {{"lane", 1}}}},
                      {{"from", {{"lane", 0}}}, {"to", {{"row", 2}}}},
                      {{"from", {{"row", 0}}}, {"to", {{"lane", 1}}}}};
  std::vector<BayLeg> legs;
  std::string error;
  ASSERT_TRUE(PlanLegs(ParsedBay(json), &legs, &error)) << error;
  ASSERT_EQ(legs.size(), 5u);
  EXPECT_EQ(legs[0].box, "ship.rows[1].boxes[1]");
  EXPECT_EQ(legs[2].box, "quay.lanes[0].boxes[0]");
  EXPECT_EQ(legs[2].payload_mass, 40000.0);
  EXPECT_EQ(legs[4].box, "ship.rows[0].boxes[1]");
  // The loaded box stands on row 2 (17.1 m) when the spreader leaves it: 19.691 m there.
  EXPECT_EQ(legs[3].scenario.StackHeightAt(25.0), 14.5 + 2.6 + 2.591);
  // The empty leg to the lane ends on the waiting box.
  EXPECT_NEAR(legs[1].scenario.end.depth, 40.0 - 1.5 - 2.591, 1e-12);
}

// The preset bay (bays/deck_16_rows.json, README "A preset bay"): what the issue asks of it,
// checked on the file, and every leg built and accepted by Solve()'s input checks (not solved
// here: 179 legs).
TEST(PresetBay, SixteenRowsOfFourToSevenTiersAndTwoLanesAllBuildAsLegs) {
  Bay bay;
  std::string error;
  ASSERT_TRUE(LoadBay(std::string(STSOPT_SOURCE_DIR) + "/bays/deck_16_rows.json", &bay, &error))
      << error;
  ASSERT_EQ(bay.ship.rows.size(), 16u);
  size_t boxes = 0;
  for (size_t i = 0; i < bay.ship.rows.size(); ++i) {
    const ShipRow& row = bay.ship.rows[i];
    if (i > 0) EXPECT_NEAR(row.x - bay.ship.rows[i - 1].x, 2.5, 1e-12) << i;
    EXPECT_GT(row.base, 0.0) << i;  // on hatch covers
    EXPECT_GE(row.boxes.size(), 4u) << i;
    EXPECT_LE(row.boxes.size(), 7u) << i;
    for (const BayBox& box : row.boxes) {
      EXPECT_EQ(box.height, 2.591);
      EXPECT_GE(box.mass, 10000.0);
      EXPECT_LE(box.mass, 30000.0);
    }
    boxes += row.boxes.size();
  }
  EXPECT_EQ(bay.lanes.size(), 2u);
  std::vector<BayLeg> legs;
  ASSERT_TRUE(PlanLegs(bay, &legs, &error)) << error;
  ASSERT_EQ(legs.size(), 2 * boxes - 1);
  // Every box is carried once, with the spreader's mass on top of its own.
  std::map<std::string, int> carried;
  for (const BayLeg& leg : legs) {
    if (leg.kind != LegKind::kLaden) continue;
    ++carried[leg.box];
    EXPECT_EQ(leg.payload_mass, leg.scenario.crane.payload_mass);
    EXPECT_GE(leg.payload_mass, 10000.0 + bay.spreader.mass);
    EXPECT_LE(leg.payload_mass, 30000.0 + bay.spreader.mass);
  }
  EXPECT_EQ(carried.size(), boxes);
  for (const auto& [box, count] : carried) EXPECT_EQ(count, 1) << box;
}

}  // namespace
}  // namespace stsopt
