// Which shard solves which leg (README, "Shards"): the rule `stsopt plan --shard I/N` and
// `stsopt plan merge` agree on.
#pragma once

namespace stsopt::bay {

// A plan's tasks are its legs at each alpha, task t = alpha index * legs + leg index (the files'
// order). The unit of sharding is a move at an alpha: unit = alpha index * moves + move, and
// unit u goes to shard u mod N. A move's laden leg and the empty leg that goes to its pick stay
// together, so every shard gets laden and empty legs alike and the shards balance to one move.
int ShardOfLeg(int alpha_index, int move, int moves, int shard_count);

// A task's place in the plan: the alpha it is solved at and the leg (index into PlanLegs'
// list). TaskIndex and PlaceOfTask are each other's inverse for legs_per_alpha > 0.
struct TaskPlace {
  int alpha_index = 0;
  int leg = 0;
};
int TaskIndex(int alpha_index, int leg, int legs_per_alpha);
TaskPlace PlaceOfTask(int task, int legs_per_alpha);

}  // namespace stsopt::bay
