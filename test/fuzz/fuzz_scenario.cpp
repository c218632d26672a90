// libFuzzer target: YAML scenario text -> parse_scenario, the reader `cecbs solve` uses,
// and back through scenario_to_yaml (fuzz_round_trip.hpp says what is a finding).

#include <cstddef>
#include <cstdint>

#include "cecbs/formats/scenario_io.hpp"
#include "fuzz_round_trip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cecbs::fuzz::read_and_round_trip(data, size, cecbs::parse_scenario, cecbs::scenario_to_yaml);
}
