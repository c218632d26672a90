#include "option_checks.hpp"

#include <string>

namespace cecbs::tools {

const CLI::Validator& output_path_check() {
  static const CLI::Validator check(
      [](std::string& path) { return path.empty() ? std::string("the path is empty") : std::string(); },
      "PATH");
  return check;
}

}  // namespace cecbs::tools
