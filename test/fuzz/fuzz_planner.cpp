// libFuzzer target: the `planner:` block -> settings_from_scenario, as `cecbs solve` reads
// it. The input is the block's body: each line is indented under `planner:` in a fixed,
// valid one-agent scenario, read with parse_scenario, then turned into SolverSettings.
// InputError is the documented answer to bad input; any other exception, a crash, a leak
// or a hang is a finding.

#include <cstddef>
#include <cstdint>
#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/highlevel/settings_registry.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text =
      "map: {bounds: [[0, 0], [10, 10]]}\n"
      "agents: [{name: a0, start: [1, 1], goal: [9, 9], radius: 0.5, speed: 1}]\n"
      "planner:\n  ";
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    text += c;
    if (c == '\n') text += "  ";
  }
  try {
    cecbs::settings_from_scenario(cecbs::parse_scenario(text, "fuzz.yaml"));
  } catch (const cecbs::InputError&) {
  }
  return 0;
}
