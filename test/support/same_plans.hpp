#pragma once
// Whether two solutions hold the same plans, bit for bit (positions and times
// of every schedule point), for the determinism tests.

#include "cecbs/core/solution.hpp"

namespace cecbs::test {

inline bool same_plans(const Solution& a, const Solution& b) {
  if (a.agents.size() != b.agents.size()) return false;
  for (std::size_t k = 0; k < a.agents.size(); ++k) {
    const auto& pa = a.agents[k].trajectory.points();
    const auto& pb = b.agents[k].trajectory.points();
    if (pa.size() != pb.size()) return false;
    for (std::size_t i = 0; i < pa.size(); ++i)
      if (pa[i].p != pb[i].p || pa[i].t != pb[i].t) return false;
  }
  return true;
}

}  // namespace cecbs::test
