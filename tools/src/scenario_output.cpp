#include "scenario_output.hpp"

#include <cmath>
#include <iostream>
#include <stdexcept>
#include <string>

#include "cecbs/core/input_limits.hpp"
#include "cecbs/formats/atomic_write.hpp"

namespace cecbs::tools {

void write_text_file(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw std::runtime_error("cannot write to stdout");
    return;
  }
  write_file_atomically(path, text);
}

void write_scenario_file(const std::string& path, const std::string& yaml) {
  if (yaml.size() > limits::kMaxInputBytes)
    throw std::runtime_error(
        "the scenario would be " + std::to_string(yaml.size()) + " bytes, more than the " +
        std::to_string(limits::kMaxInputBytes) +
        " bytes a scenario file may have to be read back; use fewer obstacles or agents");
  write_text_file(path, yaml);
}

}  // namespace cecbs::tools
