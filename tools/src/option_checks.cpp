#include "option_checks.hpp"

#include <charconv>
#include <string>
#include <system_error>

namespace cecbs::tools {

const CLI::Validator& output_path_check() {
  static const CLI::Validator check(
      [](std::string& path) { return path.empty() ? std::string("the path is empty") : std::string(); },
      "PATH");
  return check;
}

CLI::Validator unsigned_check(std::uint64_t max) {
  return CLI::Validator(
      [max](std::string& text) -> std::string {
        const std::string range = "a whole number from 0 to " + std::to_string(max);
        if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos)
          return "'" + text + "' is not " + range;
        std::uint64_t value = 0;
        const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
        if (error == std::errc::result_out_of_range || value > max)
          return "'" + text + "' is more than " + std::to_string(max);
        if (error != std::errc() || end != text.data() + text.size()) return "'" + text + "' is not " + range;
        text = std::to_string(value);
        return {};
      },
      "UINT");
}

}  // namespace cecbs::tools
