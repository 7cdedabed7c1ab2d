// `stsopt plan merge`: shards back into the plan one unsharded run makes (README, "Shards").
#include <algorithm>
#include <exception>
#include <string>
#include <vector>

#include "bay/leg_outcome_json.h"
#include "bay/plan_totals.h"
#include "bay/shard.h"
#include "io/plan_shard_json.h"
#include "stsopt/plan.h"

namespace stsopt {
namespace {

bool Refuse(std::string* error, const std::string& message) {
  if (error != nullptr) *error = "plan merge: " + message;
  return false;
}

// The fields every shard of one plan shares.
bool SamePlan(const io::ShardPart& a, const io::ShardPart& b) {
  return a.plan_key == b.plan_key && a.bay_source == b.bay_source && a.bay == b.bay &&
         a.moves == b.moves && a.legs_per_alpha == b.legs_per_alpha && a.alphas == b.alphas &&
         a.verify == b.verify;
}

}  // namespace

bool MergePlanShards(const std::vector<std::string>& directories, Bay* bay, BayPlan* plan,
                     std::string* error) {
  if (directories.empty()) return Refuse(error, "no shard folders given");
  std::vector<io::ShardPart> parts(directories.size());
  for (size_t i = 0; i < directories.size(); ++i) {
    std::string read_error;
    if (!io::ReadShardJson(directories[i], &parts[i], &read_error))
      return Refuse(error, read_error);
  }
  const io::ShardPart& first = parts.front();
  std::string bay_error;
  std::vector<BayLeg> legs;
  if (!ParseBay(first.bay_source, bay, &bay_error) || !PlanLegs(*bay, &legs, &bay_error))
    return Refuse(error, "\"" + first.folder + "\": its bay does not read: " + bay_error);
  const int leg_count = static_cast<int>(legs.size());
  if (leg_count != first.legs_per_alpha || legs.back().move + 1 != first.moves)
    return Refuse(error, "\"" + first.folder + "\": its bay has other legs than its plan");
  const int tasks = leg_count * static_cast<int>(first.alphas.size());
  // More shards than legs leaves some empty, which plan allows; but more than legs and than the
  // folders given cannot be a whole plan, and is not trusted to size the check below with.
  const int count = first.shard.count;
  if (count > tasks && count > static_cast<int>(directories.size())) {
    return Refuse(error, "\"" + first.folder + "\": shard.count " + std::to_string(count) +
                             " is more than the plan's " + std::to_string(tasks) +
                             " legs and the " + std::to_string(directories.size()) +
                             " shard folders given (a damaged shard.json?)");
  }
  std::vector<const io::ShardPart*> by_index(count, nullptr);
  for (const io::ShardPart& part : parts) {
    if (!SamePlan(part, first)) {
      return Refuse(error, "\"" + part.folder + "\" is a shard of another plan than \"" +
                               first.folder + "\" (a different bay file or different options: "
                               "alphas, backend, tolerances, verification, stsopt's version)");
    }
    if (part.shard.count != count) {
      return Refuse(error, "\"" + part.folder + "\" is shard " + std::to_string(part.shard.index) +
                               "/" + std::to_string(part.shard.count) + ", \"" + first.folder +
                               "\" one of " + std::to_string(count));
    }
    const io::ShardPart*& slot = by_index[part.shard.index];
    if (slot != nullptr) {
      return Refuse(error, "shard " + std::to_string(part.shard.index) + "/" +
                               std::to_string(count) + " is given twice: \"" + slot->folder +
                               "\" and \"" + part.folder + "\"");
    }
    slot = &part;
  }
  std::string missing;
  for (int i = 0; i < count; ++i)
    if (by_index[i] == nullptr)
      missing += (missing.empty() ? "" : ", ") + std::to_string(i) + "/" + std::to_string(count);
  if (!missing.empty()) return Refuse(error, "shard " + missing + " missing");


  BayPlan merged;
  merged.bay = first.bay;
  merged.moves = first.moves;
  merged.legs_per_alpha = leg_count;
  merged.alphas = first.alphas;
  merged.verify = first.verify;
  merged.plan_key = first.plan_key;
  std::vector<bool> seen(tasks, false);
  merged.legs.resize(tasks);
  for (const io::ShardPart& part : parts) {
    merged.jobs_asked = std::max(merged.jobs_asked, part.jobs);
    merged.wall_time = std::max(merged.wall_time, part.wall_time);  // the slowest shard's
    for (const io::ShardLeg& leg : part.legs) {
      const bool in_plan = leg.task >= 0 && leg.task < tasks;
      const bay::TaskPlace place = bay::PlaceOfTask(in_plan ? leg.task : 0, leg_count);
      if (!in_plan || seen[leg.task] ||
          bay::ShardOfLeg(place.alpha_index, legs[place.leg].move, merged.moves, count) !=
              part.shard.index) {
        return Refuse(error, "\"" + part.folder + "\": leg " + std::to_string(leg.task) +
                                 " is not one its shard solves, or is there twice");
      }
      seen[leg.task] = true;
      merged.legs[leg.task] = bay::LegOutcomeFromJson(
          bay::UnsolvedLeg(legs[place.leg], first.alphas[place.alpha_index]), leg.outcome);
    }
  }
  const int lacking = static_cast<int>(std::count(seen.begin(), seen.end(), false));
  if (lacking > 0)
    return Refuse(error, std::to_string(lacking) + " of " + std::to_string(tasks) +
                             " legs are in no shard (an incomplete shard.json?)");
  merged.jobs = std::max(1, std::min(merged.jobs_asked, tasks));
  bay::UpdatePlanTotals(&merged);
  *plan = std::move(merged);
  return true;
}

}  // namespace stsopt
