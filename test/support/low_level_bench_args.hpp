#pragma once
// The command line the low-level benchmarks share: [maps] [seeds] [eta_max],
// each defaulting to the benchmark's own value.

#include <algorithm>
#include <cstddef>
#include <cstdlib>

#include "cecbs/lowlevel/low_level_settings.hpp"

namespace cecbs::test {

struct LowLevelBenchArgs {
  int maps = 0;
  int seeds = 0;
  LowLevelSettings settings;  // eta_max from the line; eta_min cut to it, so a small budget is valid
};

// argv[1] maps, argv[2] seeds, argv[3] eta_max; the defaults for those not given.
inline LowLevelBenchArgs low_level_bench_args(int argc, char** argv, int maps, int seeds,
                                              std::size_t eta_max) {
  LowLevelBenchArgs out;
  out.maps = argc > 1 ? std::atoi(argv[1]) : maps;
  out.seeds = argc > 2 ? std::atoi(argv[2]) : seeds;
  out.settings.eta_max = argc > 3 ? static_cast<std::size_t>(std::atol(argv[3])) : eta_max;
  out.settings.eta_min = std::min(out.settings.eta_min, out.settings.eta_max);
  return out;
}

}  // namespace cecbs::test
