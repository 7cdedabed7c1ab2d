// Which shard solves which leg (README, "Shards"): the rule `stsopt plan --shard I/N` and
// `stsopt plan merge` agree on.
#pragma once

namespace stsopt::bay {

// A plan's tasks are its legs at each alpha, task t = alpha index * legs + leg index (the files'
// order). The unit of sharding is a move at an alpha: unit = alpha index * moves + move, and
// unit u goes to shard u mod N. A move's laden leg and the empty leg that goes to its pick stay
// together, so every shard gets laden and empty legs alike and the shards balance to one move.
int ShardOfLeg(int alpha_index, int move, int moves, int shard_count);

}  // namespace stsopt::bay
