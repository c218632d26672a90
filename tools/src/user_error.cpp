#include "cecbs/tools/user_error.hpp"

#include <new>
#include <stdexcept>

namespace cecbs::tools {

std::string user_error_message(const std::exception& e, const std::string& input, std::string_view stage) {
  if (!dynamic_cast<const std::bad_alloc*>(&e) && !dynamic_cast<const std::length_error*>(&e))
    return e.what();
  return (input.empty() ? std::string() : input + ": ") + "out of memory while " + std::string(stage) +
         (input.empty() ? "" : " it") + ": the input is too large for this machine (see Limits in README.md)";
}

}  // namespace cecbs::tools
