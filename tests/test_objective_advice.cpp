// The warning before solving a crane-scale move with the default objective scales (1 s, 1 J):
// on for the 40 t case as a new user writes it, off for the paper and for the same case
// with its `objective` block. The characteristic numbers are checked in closed form.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "stsopt/io.h"
#include "stsopt/objective_advice.h"

namespace stsopt {
namespace {

Scenario Load(const std::string& path) {
  Scenario scenario;
  std::string error;
  EXPECT_TRUE(LoadScenario(path, &scenario, &error)) << error;
  return scenario;
}

std::string Joined(const std::vector<std::string>& lines) {
  std::string text;
  for (const std::string& line : lines) text += line + "\n";
  return text;
}

// The guess's transfer time pi sqrt(L / (2 a)), a = 80 % of the trolley force over m1 + m2.
double GuessTime(double travel, double trolley_force, double total_mass) {
  return M_PI * std::sqrt(travel / (2.0 * 0.8 * trolley_force / total_mass));
}

TEST(ObjectiveAdvice, ThePapersOwnScalesDoNotWarn) {
  const Scenario paper = PaperScenario(kSpatialPhases);
  const CharacteristicObjective c = CharacteristicObjectiveOf(paper);
  // Up 0.1 m from 0.3 m deep over the 0.55 m stack (0.2 m deep) and down 0.1 m again.
  EXPECT_NEAR(c.vertical_travel, 0.2, 1e-12);
  EXPECT_NEAR(c.energy, 0.6 * 9.81 * 0.2, 1e-12);
  EXPECT_NEAR(c.time, GuessTime(1.0, 1.0, 1.8), 1e-9);
  EXPECT_TRUE(ObjectiveScaleWarning(paper, "paper").empty());
}

TEST(ObjectiveAdvice, AFortyTonneMoveWithoutAnObjectiveBlockWarns) {
  const Scenario unit = Load(STSOPT_SOURCE_DIR "/tests/data/real40t-unit.json");
  const CharacteristicObjective c = CharacteristicObjectiveOf(unit);
  // Up 10 m from 35 m deep over the 20 m stack (25 m deep), down 15 m to 40 m: 25 m of 40 t.
  EXPECT_NEAR(c.vertical_travel, 25.0, 1e-12);
  EXPECT_NEAR(c.energy, 40000 * 9.81 * 25.0, 1e-6);
  EXPECT_NEAR(c.time, GuessTime(50.0, 60000.0, 70000.0), 1e-9);  // 18.97 s
  const std::string warning = Joined(ObjectiveScaleWarning(unit, "real40t-unit.json"));
  EXPECT_NE(warning.find("alpha prices 1 J against 1 s"), std::string::npos) << warning;
  EXPECT_NE(warning.find("\"objective\": {\"time_scale\": 19, \"energy_scale\": 9.8e+06}"),
            std::string::npos) << warning;
  EXPECT_NE(warning.find("stsopt alpha real40t-unit.json --time-price"), std::string::npos)
      << warning;
}

TEST(ObjectiveAdvice, TheSameMoveWithItsObjectiveBlockDoesNotWarn) {
  const Scenario scaled = Load(STSOPT_SOURCE_DIR "/tests/data/real40t.json");
  EXPECT_TRUE(ObjectiveScaleWarning(scaled, "real40t.json").empty());
  // Only the scales tell the two apart.
  Scenario unit = scaled;
  unit.objective = ObjectiveScales{};
  EXPECT_FALSE(ObjectiveScaleWarning(unit, "real40t.json").empty());
}

}  // namespace
}  // namespace stsopt
