#pragma once
// What `cecbs generate` makes, for every caller (the command, the Python
// module): a random scenario whose goals pass the lower bound's reachability
// test (free_space/lower_bound.hpp).

#include <cstddef>
#include <cstdint>

#include "cecbs/core/scenario.hpp"
#include "cecbs/free_space/scenario_generator.hpp"

namespace cecbs::tools {

// Up to this many rectangles a goal that the reachable-cell grid cannot confirm
// is decided by the lower bound's tangent graph, which grows with the square of
// the obstacles' corners; past it the graph would take minutes to hours, so
// such a goal is drawn again instead.
inline constexpr std::size_t kMaxExactReachabilityObstacles = 4000;

// generate_scenario(settings, Rng(seed), make_reachability_check(kMaxExactReachabilityObstacles)),
// with ReachabilityRefusal::NotConfirmed past that many obstacles: the same
// settings and seed give the same scenario. Throws std::invalid_argument as
// GeneratorSettings::validate(), std::runtime_error when an agent cannot be placed.
Scenario generate_reachable_scenario(const GeneratorSettings& settings, std::uint64_t seed);

}  // namespace cecbs::tools
