// A shard's shard.json (README, "Shards"), written by `stsopt plan --shard I/N` and read by
// `stsopt plan merge`.
#pragma once

#include <string>
#include <vector>

#include "stsopt/plan.h"
#include "util/worker_processes.h"

namespace stsopt::io {

inline constexpr int kShardFormat = 1;

struct ShardLeg {
  int task = 0;        // in the whole plan's order
  util::Json outcome;  // bay::LegOutcomeToJson
};

// shard.json as read: what merge checks and assembles.
struct ShardPart {
  std::string folder;
  PlanShard shard;
  std::string plan_key;
  std::string bay_source;
  std::string bay;  // Bay::name
  int moves = 0, legs_per_alpha = 0;
  std::vector<double> alphas;
  bool verify = true;
  int jobs = 1;            // as asked (PlanOptions::jobs, before the clamp to the tasks)
  double wall_time = 0.0;  // [s]
  std::vector<ShardLeg> legs;
};

// DIR/shard.json; false with *error naming the file and what is wrong in it.
bool ReadShardJson(const std::string& folder, ShardPart* part, std::string* error);

}  // namespace stsopt::io
