#include "cecbs/core/agent.hpp"

#include <cstdio>
#include <sstream>

namespace cecbs {

std::optional<std::string> agent_name_problem(std::string_view name) {
  if (name.empty()) return "agent name is empty";
  if (name.size() > kMaxAgentNameBytes)
    return "agent name is " + std::to_string(name.size()) + " bytes long (at most " +
           std::to_string(kMaxAgentNameBytes) + ")";
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7f) {
      char code[8];
      std::snprintf(code, sizeof code, "0x%02x", u);
      return std::string("agent name holds the control character ") + code + " (a name is one line of text)";
    }
  }
  return std::nullopt;
}

std::string default_agent_name(std::size_t index) {
  // Through a stream: GCC 12 gives a false -Wrestrict on "a" + std::to_string(index).
  std::ostringstream out;
  out << 'a' << index;
  return out.str();
}

}  // namespace cecbs
