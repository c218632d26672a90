// libFuzzer target: the YAML instances `cecbs import` reads -> their readers, as it picks
// them: an SI-RRT* instance (parse_sirrt_instance), a CL-CBS instance
// (parse_clcbs_instance), else a libMultiRobotPlanning grid instance
// (parse_libmrp_instance, then import_grid_instance). InputError is the documented answer
// to bad input (std::invalid_argument too, for a grid beyond the scenario limits, which
// grid_to_scenario documents); anything else, a crash, a leak or a hang is a finding.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/clcbs_reader.hpp"
#include "cecbs/formats/grid_instance.hpp"
#include "cecbs/formats/movingai.hpp"
#include "cecbs/formats/sirrt_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    if (cecbs::looks_like_sirrt_instance(text))
      cecbs::parse_sirrt_instance(text, "fuzz.yaml");
    else if (cecbs::looks_like_clcbs_instance(text))
      cecbs::parse_clcbs_instance(text, "fuzz.yaml");
    else
      cecbs::import_grid_instance(cecbs::parse_libmrp_instance(text, "fuzz.yaml"),
                                  cecbs::GridImportSettings{});
  } catch (const cecbs::InputError&) {
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
