// Which shard solves which leg (src/bay/shard.h), and --shard I/N's reading.
#include "bay/shard.h"

#include <cstdlib>
#include <string>

#include "stsopt/plan.h"
#include "util/format.h"
#include "validation_messages.h"

namespace stsopt {

namespace bay {

int ShardOfLeg(int alpha_index, int move, int moves, int shard_count) {
  return static_cast<int>((static_cast<long long>(alpha_index) * moves + move) % shard_count);
}

int TaskIndex(int alpha_index, int leg, int legs_per_alpha) {
  return alpha_index * legs_per_alpha + leg;
}

TaskPlace PlaceOfTask(int task, int legs_per_alpha) {
  return {task / legs_per_alpha, task % legs_per_alpha};
}

}  // namespace bay

namespace {

// A whole non-negative decimal, nothing else ("1", not "+1", " 1" or "1.0").
bool ReadCount(const std::string& text, int* value) {
  if (text.empty() || text.size() > 6 || text.find_first_not_of("0123456789") != std::string::npos)
    return false;
  *value = std::atoi(text.c_str());
  return true;
}

}  // namespace

bool ParsePlanShard(const std::string& text, PlanShard* shard, std::string* error) {
  const size_t slash = text.find('/');
  PlanShard parsed;
  if (slash == std::string::npos || !ReadCount(text.substr(0, slash), &parsed.index) ||
      !ReadCount(text.substr(slash + 1), &parsed.count)) {
    return validation::Fail(error, "shard: must be I/N, shard I of N counting from 0, both "
                                   "whole numbers (got \"" + text + "\")");
  }
  if (!parsed.IsValid(error)) return false;
  *shard = parsed;
  return true;
}

bool PlanShard::IsValid(std::string* error) const {
  if (count < 1)
    return validation::Fail(error, util::Format("shard: N must be >= 1 (got %d/%d)", index, count));
  if (index < 0 || index >= count) {
    return validation::Fail(error, util::Format("shard: I must be in 0..N-1, %d..%d (got %d/%d)",
                                                0, count - 1, index, count));
  }
  return true;
}

}  // namespace stsopt
