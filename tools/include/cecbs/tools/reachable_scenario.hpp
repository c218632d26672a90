#pragma once
// What `cecbs generate` makes, for every caller (the command, the Python
// module): a random scenario whose goals pass the lower bound's reachability
// test (highlevel/lower_bound.hpp).

#include <cstdint>

#include "cecbs/core/scenario.hpp"
#include "cecbs/core/scenario_generator.hpp"

namespace cecbs::tools {

// Every goal is checked on a tangent graph that grows with the square of the
// obstacles' corners: past this many rectangles a run would take minutes to
// hours, so more are refused rather than left to run.
inline constexpr int kMaxReachableObstacles = 4000;

// generate_scenario(settings, Rng(seed), make_reachability_check()): the same
// settings and seed give the same scenario. Throws std::invalid_argument as
// GeneratorSettings::validate() and for more than kMaxReachableObstacles
// obstacles, std::runtime_error when an agent cannot be placed.
Scenario generate_reachable_scenario(const GeneratorSettings& settings, std::uint64_t seed);

}  // namespace cecbs::tools
