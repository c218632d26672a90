// libFuzzer target: MovingAI text -> the readers and the import `cecbs import` runs.
// The input is a .map file, optionally followed by a NUL byte and a .scen file; the map is
// read with parse_movingai_map, the .scen with parse_movingai_scen, and when both read,
// import_movingai_scen turns them into a scenario. InputError is the documented answer to
// bad input (std::invalid_argument too, for a map beyond the scenario limits, which
// grid_to_scenario documents); anything else, a crash, a leak or a hang is a finding.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/movingai.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t nul = text.find('\0');
  try {
    const cecbs::GridMap grid = cecbs::parse_movingai_map(text.substr(0, nul), "fuzz.map");
    if (nul == std::string::npos) return 0;
    const cecbs::ScenFile scen = cecbs::parse_movingai_scen(text.substr(nul + 1), "fuzz.scen");
    cecbs::import_movingai_scen(grid, scen, cecbs::GridImportSettings{});
  } catch (const cecbs::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
