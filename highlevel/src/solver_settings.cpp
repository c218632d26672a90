// validate() of the settings of solver_settings.hpp. The names in the messages
// are the settings' keys (settings_registry.hpp), so a user sees the key they wrote.
#include "cecbs/highlevel/solver_settings.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include "cecbs/highlevel/solve.hpp"

namespace cecbs {

namespace {
template <typename T>
[[noreturn]] void bad(const char* module, const std::string& field, const std::string& rule, T got) {
  std::ostringstream msg;
  msg << module << " setting '" << field << "' " << rule << " (got " << got << ")";
  throw std::invalid_argument(msg.str());
}
template <typename T>
[[noreturn]] void bad(const std::string& field, const std::string& rule, T got) {
  bad("high-level", field, rule, got);
}
}  // namespace

void HighLevelSettings::validate() const {
  if (std::isnan(time_limit_s) || time_limit_s <= 0.0)
    bad("time_limit", "must be > 0 seconds (.inf = none)", time_limit_s);
  if (node_limit < 1) bad("node_limit", "must be at least 1", node_limit);
  if (unsafe_margin && (!std::isfinite(*unsafe_margin) || *unsafe_margin < 0.0))
    bad("unsafe_margin", "must be finite and >= 0 (or auto)", *unsafe_margin);
  if (!std::isfinite(suboptimality) || suboptimality < 1.0)
    bad("suboptimality", "must be finite and >= 1", suboptimality);
  if (conflict_avoidance && (!std::isfinite(*conflict_avoidance) || *conflict_avoidance < 0.0))
    bad("conflict_avoidance", "must be finite and >= 0 (or auto)", *conflict_avoidance);
  if (conflict_avoidance && *conflict_avoidance > suboptimality - 1.0) {
    std::ostringstream rule;
    rule << "must not exceed suboptimality - 1 = " << suboptimality - 1.0
         << " (a preferred plan may cost at most that much more, within the focal bound)";
    bad("conflict_avoidance", rule.str(), *conflict_avoidance);
  }
  if (threads != 1 && threads != 2) bad("threads", "must be 1 or 2", threads);
}

void LnsSettings::validate() const {
  if (neighbourhood < 1) bad("lns_neighbourhood", "must be at least 1", neighbourhood);
}

std::uint64_t LnsSettings::neighbourhood_for(std::size_t agents) const {
  return std::min<std::uint64_t>(neighbourhood, agents > 1 ? agents - 1 : 1);
}

void PpSettings::validate() const {
  if (batch < 1) bad("pp_batch", "must be at least 1", batch);
}

void GridCbsSettings::validate() const {
  if (!std::isfinite(cell) || cell <= 0.0) bad("grid", "cell", "must be finite and > 0", cell);
}

void AutoSettings::validate() const {
  if (!(cecbs_share > 0.0 && cecbs_share <= 1.0))
    bad("auto", "cecbs_share", "must be in (0, 1]", cecbs_share);
}

void SolverSettings::validate() const {
  algorithm_info(algorithm);  // throws for a name that is no algorithm
  high.validate();
  lns.validate();
  pp.validate();
  if (lns.anytime && lns.iterations == 0 && !std::isfinite(high.time_limit_s))
    throw std::invalid_argument(
        "anytime needs a finite time_limit or lns_iterations > 0, else it would never stop");
  grid.validate();
  automatic.validate();
  low.validate();
  smoothing.validate();
}

}  // namespace cecbs
