#pragma once
// Private to cecbs_collision: the first conflict of every pair of agents at
// once, with a sort-and-sweep on x in every time slab (the slab boxes of
// conflict_slabs.hpp), exact checks only inside the candidate windows.

#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "conflict_slabs.hpp"

namespace cecbs::detail {

struct BatchAgent {
  const Trajectory* trajectory;
  const AgentSlabs* slabs;  // built with `grid`
  double radius;
  const Body* body = nullptr;  // when the detector has bodies (PairCheck)
};

// Each conflicting pair's first conflict, with agent_i < agent_j indexing
// `agents`; equal to first_conflict on every pair. Order unspecified.
std::vector<Conflict> all_pairs_first_conflicts(const std::vector<BatchAgent>& agents, AtGoal at_goal,
                                                const SlabGrid& grid);

}  // namespace cecbs::detail
