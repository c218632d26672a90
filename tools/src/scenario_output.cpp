#include "scenario_output.hpp"

#include <charconv>
#include <cmath>
#include <iostream>
#include <stdexcept>

#include "cecbs/core/atomic_write.hpp"

namespace cecbs::tools {

std::string shortest_number(double value, bool yaml) {
  if (std::isnan(value)) return yaml ? ".nan" : "nan";
  if (std::isinf(value)) return std::string(value < 0 ? "-" : "") + (yaml ? ".inf" : "inf");
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, value);
  return std::string(buf, res.ptr);
}

void write_text_file(const std::string& path, const std::string& text) {
  if (path == "-") {
    std::cout << text << std::flush;
    if (!std::cout) throw std::runtime_error("cannot write to stdout");
    return;
  }
  write_file_atomically(path, text);
}

}  // namespace cecbs::tools
