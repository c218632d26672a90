#pragma once
// What `solve`, `batch` and the Python module share: the planner settings
// given over the scenario's `planner:` block (flags, keywords), and a solve
// whose plan is re-checked by the independent validator before anyone may
// call it solved.

#include <deque>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "cecbs/highlevel/solve.hpp"

namespace CLI {
class App;
}

namespace cecbs::tools {

// Settings given over the scenario's planner block, by key (settings_registry.hpp),
// as YAML text; the origin names who gave them in messages (a flag, --eta-max).
class SettingOverrides {
 public:
  // Throws std::invalid_argument for a key that is no setting.
  void set(const std::string& key, const std::string& text, const std::string& origin = "");
  void erase(const std::string& key) { values_.erase(key); }
  const std::string* find(const std::string& key) const;
  bool empty() const { return values_.empty(); }
  // In registry order; an origin left empty is the setting's flag.
  std::vector<SettingOverride> entries() const;

 private:
  friend void add_setting_overrides(CLI::App&, SettingOverrides&, bool);
  std::map<std::string, SettingOverride> values_;
  std::deque<std::string> flag_values_;  // where CLI11 writes the boolean flags it parses
};

// A flag for every setting of the registry on `cmd`, `--<key with - for _>`,
// each value checked as it is parsed (the text a `planner:` entry takes; a
// boolean is `--flag` or `--flag=false`); keep_tree is `--tree`. for_batch
// leaves out the settings a batch chooses per run (seed: its --seeds; threads:
// one a run; keep_tree). The help of each shows the default that applies when
// neither the flag nor the scenario's planner block sets it. Also `--set
// KEY=VALUE` (repeatable): any of those settings by its key, its origin in
// messages "--set KEY"; an unknown key, a per-run key of a batch or a value of
// the wrong kind is refused as it is parsed.
void add_setting_overrides(CLI::App& cmd, SettingOverrides& overrides, bool for_batch = false);

// The scenario's planner settings with the overrides applied and validated
// (settings_from_scenario). Throws InputError for bad `planner:` entries and
// std::invalid_argument for bad values, for an override of a setting the
// algorithm does not read ("--suboptimality applies only to --algorithm
// cecbs"), and for what the algorithm cannot plan (check_algorithm: grid-cbs
// with at_goal vanish, anytime or a body that is not a disk).
SolverSettings resolve_settings(const Scenario& scenario, const SettingOverrides& overrides);

// When the overrides choose the algorithm themselves, whether each of them is
// one it reads: throws std::invalid_argument as resolve_settings would, for
// every scenario alike (a batch checks its configurations so before any run).
// Without an `algorithm` override nothing is checked: a scenario's planner
// block may choose it.
void check_overrides_apply(const SettingOverrides& overrides);

struct CheckedSolve {
  SolveResult result;                 // result.solution.status is Error if validation failed
  std::vector<Violation> violations;  // what the validator found in a plan called solved
};

// solve() (its time limit counted from `started`, default the call), then the
// lower bound (counters lower_bound and ratio: the sum of costs over the bound
// in the plan's objective; left out when `stop` has fired, except after an
// anytime run) and, when the algorithm reports Solved, the exact check of the
// plan. A plan of an algorithm that keeps the bodies apart that fails the
// validator is a bug: logged as an error, status Error. A grid CBS plan whose
// only violations are those its model leaves out (bodies overlapping each
// other; without `inflate` also bodies touching obstacles or leaving the
// bounds) becomes SolvedOnGrid, with the counters `body_overlaps` and
// `body_obstacle_contacts` and the first violation in the message; any other
// violation is a bug as above.
CheckedSolve solve_checked(const Scenario& scenario, const SolverSettings& settings,
                           const TerminationCondition& stop,
                           std::optional<TerminationCondition::Clock::time_point> started = std::nullopt);

}  // namespace cecbs::tools
