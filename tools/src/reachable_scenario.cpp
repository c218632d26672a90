#include "cecbs/tools/reachable_scenario.hpp"

#include <stdexcept>
#include <string>

#include "cecbs/core/random.hpp"
#include "cecbs/highlevel/lower_bound.hpp"

namespace cecbs::tools {

Scenario generate_reachable_scenario(const GeneratorSettings& settings, std::uint64_t seed) {
  settings.validate();
  if (settings.obstacles > kMaxReachableObstacles)
    throw std::invalid_argument("generate: obstacles must be at most " +
                                std::to_string(kMaxReachableObstacles) +
                                " (each goal is checked reachable on a tangent graph that grows with the "
                                "square of the obstacles) (got " +
                                std::to_string(settings.obstacles) + ")");
  Rng rng(seed);
  return generate_scenario(settings, rng, make_reachability_check());
}

}  // namespace cecbs::tools
