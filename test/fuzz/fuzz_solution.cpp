// libFuzzer target: YAML solution text -> parse_solution, the reader `cecbs validate` and
// `cecbs render` use, and back through solution_to_yaml (fuzz_round_trip.hpp says what is
// a finding).

#include <cstddef>
#include <cstdint>

#include "cecbs/formats/solution_io.hpp"
#include "fuzz_round_trip.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return cecbs::fuzz::read_and_round_trip(data, size, cecbs::parse_solution, cecbs::solution_to_yaml);
}
