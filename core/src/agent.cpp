#include "cecbs/core/agent.hpp"

#include <cstdio>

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

}  // namespace cecbs
