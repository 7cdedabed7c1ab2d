// The DC-bus store's block, drives.storage (issue 12): read, checked and written back, and
// refused field by field (exit 2 on the command line, nothing written).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli_harness.h"
#include "stsopt/io.h"
#include "stsopt/scenario.h"

namespace stsopt {
namespace {

using Json = nlohmann::json;

// The paper with a store, `edit` applied to its storage block.
std::string WithStorage(const Json& storage) {
  Json json = Json::parse(ScenarioToJson(PaperScenario(kSpatialPhases)));
  json["drives"]["storage"] = storage;
  return json.dump(2);
}

const Json kStore = {{"capacity", 1.0}, {"power", 3.0}, {"efficiency", 0.9},
                     {"initial_charge", 0.25}};

TEST(StorageJson, IsAbsentByDefault) {
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(ScenarioToJson(PaperScenario(kSpatialPhases)), &scenario, &error))
      << error;
  EXPECT_FALSE(scenario.drives.storage.has_value());
  EXPECT_EQ(Json::parse(ScenarioToJson(scenario)).at("drives").count("storage"), 0u);
}

TEST(StorageJson, ReadsEveryFieldAndTheFinalChargeDefaultsToTheInitial) {
  Scenario scenario;
  std::string error;
  ASSERT_TRUE(ParseScenario(WithStorage(kStore), &scenario, &error)) << error;
  ASSERT_TRUE(scenario.drives.storage.has_value());
  const DcBusStorage& store = *scenario.drives.storage;
  EXPECT_EQ(store.capacity, 1.0);
  EXPECT_EQ(store.power, 3.0);
  EXPECT_EQ(store.efficiency, 0.9);
  EXPECT_EQ(store.initial_charge, 0.25);
  EXPECT_FALSE(store.final_charge.has_value());
  EXPECT_EQ(store.RequiredFinalCharge(), 0.25);  // at least what the move found
}

TEST(StorageJson, RoundTripsWithAndWithoutTheFinalCharge) {
  for (const bool with_final : {false, true}) {
    Scenario original = PaperScenario(kSpatialPhases);
    DcBusStorage store;
    store.capacity = 1.0 / 3.0, store.power = 0.1 + 0.2, store.efficiency = 0.81;
    store.initial_charge = 0.1 / 3.0;
    if (with_final) store.final_charge = 0.3 / 7.0;
    original.drives.storage = store;
    std::string error;
    ASSERT_TRUE(original.IsValid(&error)) << error;
    for (int indent : {-1, 2}) {
      Scenario parsed;
      ASSERT_TRUE(ParseScenario(ScenarioToJson(original, indent), &parsed, &error)) << error;
      ASSERT_TRUE(parsed.drives.storage.has_value());
      const DcBusStorage& read = *parsed.drives.storage;
      EXPECT_EQ(read.capacity, store.capacity);
      EXPECT_EQ(read.power, store.power);
      EXPECT_EQ(read.efficiency, store.efficiency);
      EXPECT_EQ(read.initial_charge, store.initial_charge);
      EXPECT_EQ(read.final_charge, store.final_charge);
    }
  }
}

struct BadStorage {
  const char* name;
  Json storage;
  const char* expected;  // the message starts with this
};

void PrintTo(const BadStorage& input, std::ostream* os) { *os << input.name; }

Json StoreWith(const char* key, const Json& value) {
  Json store = kStore;
  store[key] = value;
  return store;
}

Json StoreWithout(const char* key) {
  Json store = kStore;
  store.erase(key);
  return store;
}

const std::vector<BadStorage> kBadStorage = {
    {"NotAnObject", 5.0, "drives.storage: expected an object"},
    {"UnknownField", StoreWith("soc", 0.5), "drives.storage.soc: unknown field"},
    {"CapacityMissing", StoreWithout("capacity"), "drives.storage.capacity: missing"},
    {"PowerMissing", StoreWithout("power"), "drives.storage.power: missing"},
    {"EfficiencyMissing", StoreWithout("efficiency"), "drives.storage.efficiency: missing"},
    {"InitialChargeMissing", StoreWithout("initial_charge"),
     "drives.storage.initial_charge: missing"},
    {"CapacityText", StoreWith("capacity", "1 MJ"),
     "drives.storage.capacity: expected a number, got string"},
    {"CapacityZero", StoreWith("capacity", 0.0),
     "drives.storage.capacity: must be > 0 [J] (got 0)"},
    {"PowerNegative", StoreWith("power", -1.0), "drives.storage.power: must be > 0 [W]"},
    {"EfficiencyZero", StoreWith("efficiency", 0.0),
     "drives.storage.efficiency: must be in (0, 1] (the round trip) (got 0)"},
    {"EfficiencyAboveOne", StoreWith("efficiency", 1.1),
     "drives.storage.efficiency: must be in (0, 1]"},
    {"InitialChargeNegative", StoreWith("initial_charge", -0.1),
     "drives.storage.initial_charge: must be in [0, drives.storage.capacity = 1] [J] (got -0.1)"},
    {"InitialChargeAboveCapacity", StoreWith("initial_charge", 1.5),
     "drives.storage.initial_charge: must be in [0, drives.storage.capacity = 1]"},
    {"FinalChargeAboveCapacity", StoreWith("final_charge", 2.0),
     "drives.storage.final_charge: must be in [0, drives.storage.capacity = 1] [J] (got 2)"},
    {"FinalChargeNull", StoreWith("final_charge", nullptr),
     "drives.storage.final_charge: expected a number, got null"},
};

class BadStorageInput : public ::testing::TestWithParam<BadStorage> {};

TEST_P(BadStorageInput, IsRejectedNamingTheFieldAndTheReason) {
  const BadStorage& input = GetParam();
  Scenario scenario;
  std::string error;
  ASSERT_FALSE(ParseScenario(WithStorage(input.storage), &scenario, &error));
  EXPECT_EQ(error.rfind(input.expected, 0), 0u) << "message: " << error;
}

INSTANTIATE_TEST_SUITE_P(EachCase, BadStorageInput, ::testing::ValuesIn(kBadStorage),
                         [](const ::testing::TestParamInfo<BadStorage>& info) {
                           return std::string(info.param.name);
                         });

TEST(StorageValidation, NamesANonFiniteField) {
  Scenario scenario = PaperScenario(kSpatialPhases);
  DcBusStorage store;
  store.capacity = 1.0, store.power = 1.0, store.initial_charge = 0.0;
  store.final_charge = std::nan("");
  scenario.drives.storage = store;
  std::string error;
  EXPECT_FALSE(scenario.IsValid(&error));
  EXPECT_EQ(error.rfind("drives.storage.final_charge: must be a finite number", 0), 0u) << error;
}

class StorageCli : public testing::CliTest {};

TEST_F(StorageCli, ABadStoreExitsTwoAndWritesNothing) {
  // Beside the working folder, which must stay empty.
  testing::WriteFile(root_ / "store.json", WithStorage(StoreWith("initial_charge", 1.5)));
  const testing::Result result = Run({"solve", (root_ / "store.json").string(), "--out", "out"});
  testing::ExpectBadInput(result, {"drives.storage.initial_charge", "must be in [0"}, work_);
}

}  // namespace
}  // namespace stsopt
