#include "cecbs/core/status.hpp"

#include <array>
#include <utility>

namespace cecbs {

namespace {
constexpr std::array<std::pair<Status, std::string_view>, 9> kNames{{
    {Status::Solved, "solved"},
    {Status::Timeout, "timeout"},
    {Status::NodeLimit, "node_limit"},
    {Status::Infeasible, "infeasible"},
    {Status::Cancelled, "cancelled"},
    {Status::InvalidInput, "invalid_input"},
    {Status::Error, "error"},
    {Status::SolvedOnGrid, "solved_on_grid"},
    {Status::Failed, "failed"},
}};
}  // namespace

std::string_view to_string(Status s) {
  for (const auto& [status, name] : kNames)
    if (status == s) return name;
  return "unknown";
}

bool has_plan(Status s) {
  return s == Status::Solved || s == Status::SolvedOnGrid;
}

std::optional<Status> status_from_string(std::string_view s) {
  for (const auto& [status, name] : kNames)
    if (name == s) return status;
  return std::nullopt;
}

}  // namespace cecbs
