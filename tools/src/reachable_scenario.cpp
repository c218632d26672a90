#include "cecbs/tools/reachable_scenario.hpp"

#include <algorithm>

#include "cecbs/core/random.hpp"
#include "cecbs/free_space/lower_bound.hpp"

namespace cecbs::tools {

Scenario generate_reachable_scenario(const GeneratorSettings& settings, std::uint64_t seed) {
  const bool exact =
      static_cast<std::size_t>(std::max(settings.obstacles, 0)) <= kMaxExactReachabilityObstacles;
  Rng rng(seed);
  return generate_scenario(settings, rng, make_reachability_check(kMaxExactReachabilityObstacles),
                           exact ? ReachabilityRefusal::Unreachable : ReachabilityRefusal::NotConfirmed);
}

}  // namespace cecbs::tools
