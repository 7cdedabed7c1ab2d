// A shard's shard.json (src/io/plan_shard_json.h).
#include "io/plan_shard_json.h"

#include <exception>
#include <filesystem>
#include <string>

#include "bay/leg_outcome_json.h"
#include "io/json_fields.h"
#include "stsopt/io.h"
#include "util/sha256.h"

namespace stsopt {

std::string ShardToJson(const BayPlan& plan, const std::string& bay_source) {
  util::Json legs = util::Json::array();
  for (size_t i = 0; i < plan.legs.size(); ++i)
    legs.push_back({{"task", plan.tasks.at(i)}, {"result", bay::LegOutcomeToJson(plan.legs[i])}});
  const util::Json json{
      {"shard_format", io::kShardFormat},
      {"shard", {{"index", plan.shard.index}, {"count", plan.shard.count}}},
      {"plan_key", util::Sha256Hex(plan.plan_key + util::Sha256Hex(bay_source))},
      {"bay", plan.bay},
      {"moves", plan.moves},
      {"legs_per_alpha", plan.legs_per_alpha},
      {"alphas", plan.alphas},
      {"verify", plan.verify},
      {"jobs", plan.jobs_asked},
      {"wall_s", plan.wall_time},
      {"bay_source", bay_source},
      {"legs", std::move(legs)}};
  return json.dump(1);
}

bool WriteShardResults(const std::string& directory, const BayPlan& plan,
                       const std::string& bay_source, std::string* error) {
  if (!CreateOutputDirectory(directory, error)) return false;
  const std::filesystem::path folder = directory.empty() ? "." : directory;
  // shard.json last: when it is there, the shard is complete.
  return WriteFileAtomically((folder / "plan.csv").string(), PlanToCsv(plan), error) &&
         WriteFileAtomically((folder / kShardFileName).string(), ShardToJson(plan, bay_source),
                             error);
}

namespace io {

bool ReadShardJson(const std::string& folder, ShardPart* part, std::string* error) {
  const std::string path = (std::filesystem::path(folder) / kShardFileName).string();
  std::string text;
  if (!ReadTextFile(path, "shard file (from stsopt plan --shard)", &text, error)) return false;
  try {
    const util::Json json = util::Json::parse(text);
    if (json.at("shard_format").get<int>() != kShardFormat) {
      if (error != nullptr)
        *error = path + ": shard_format " + json.at("shard_format").dump() +
                 " is not this stsopt's (" + std::to_string(kShardFormat) + ")";
      return false;
    }
    part->folder = folder;
    part->shard.index = json.at("shard").at("index").get<int>();
    part->shard.count = json.at("shard").at("count").get<int>();
    part->plan_key = json.at("plan_key").get<std::string>();
    part->bay_source = json.at("bay_source").get<std::string>();
    part->bay = json.at("bay").get<std::string>();
    part->moves = json.at("moves").get<int>();
    part->legs_per_alpha = json.at("legs_per_alpha").get<int>();
    part->alphas = json.at("alphas").get<std::vector<double>>();
    part->verify = json.at("verify").get<bool>();
    part->jobs = json.at("jobs").get<int>();
    part->wall_time = json.at("wall_s").get<double>();
    part->legs.clear();
    for (const util::Json& leg : json.at("legs")) {
      ShardLeg read{leg.at("task").get<int>(), leg.at("result")};
      bay::LegOutcomeFromJson(LegResult{}, read.outcome);  // reads whole, or the shard is refused
      part->legs.push_back(std::move(read));
    }
  } catch (const std::exception& e) {
    if (error != nullptr) *error = path + ": does not read as a shard file: " + e.what();
    return false;
  }
  std::string shard_error;
  if (!part->shard.IsValid(&shard_error)) {
    if (error != nullptr) *error = path + ": " + shard_error;
    return false;
  }
  return true;
}

}  // namespace io
}  // namespace stsopt
