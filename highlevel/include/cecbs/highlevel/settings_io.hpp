#pragma once
// The scenario's `planner:` block <-> SolverSettings. Each YAML key fills one
// field of one module's settings struct; nothing here holds a default of its
// own (unset keys keep the structs' defaults).
//
// Keys (YAML name -> field):
//   seed -> high.seed                  time_limit -> high.time_limit_s [s] (.inf = none)
//   node_limit -> high.node_limit      unsafe_margin -> high.unsafe_margin [time units] (or auto)
//   at_goal -> high.at_goal (park | vanish)
//   relax_on_failure -> high.relax_on_failure (true | false)
//   threads -> high.threads (1 | 2)
//   anytime -> lns.anytime (true | false)
//   lns_neighbourhood -> lns.neighbourhood  lns_iterations -> lns.iterations
//   keep_tree -> high.keep_tree and low.keep_tree (true | false; written as their "or")
//   eta_max, eta_min, eta_step, max_replans, step, goal_bias, gamma, radius_cap,
//   min_angle [deg], shortcut_tries, corner_cut_passes, safety_margin,
//   smoothing_clearance, accept_raw_fallback
//     -> low.<same name> (min_angle -> min_angle_deg)
//   spline_degree -> smoothing.degree  fit -> smoothing.fit (control_points | smoothing)
//   knots -> smoothing.knots (uniform | chord_length)
//   s_schedule -> smoothing.s_schedule (a list of numbers)
//   samples_per_unit -> smoothing.samples_per_unit

#include <string>
#include <utility>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"

namespace cecbs {

// Every key settings_from_scenario accepts, in the order settings_to_pairs writes them.
const std::vector<std::string>& planner_setting_keys();

// Parses Scenario::planner over the defaults and validates the result. Throws
// InputError:
//  - at the entry's mark, field "planner", for an unknown key:
//      "unknown planner setting 'eta_mx' (did you mean 'eta_max'?)"
//    (or "... (expected one of: seed, time_limit, ...)" with no near key);
//  - at the entry's mark, field "planner.<key>", for a value of the wrong kind:
//      "expected a non-negative integer, got '-3'";
//  - for values that parse but do not validate (validate() of the structs), with
//    the validate message (it names the key and value), at the mark of the entry
//    it names (field "planner.<key>"), else at the planner block's first entry.
SolverSettings settings_from_scenario(const Scenario& scenario);

// Applies one entry (key, YAML text) to `settings` without validating; used by
// settings_from_scenario and by callers with their own overrides (e.g. the CLI).
// Throws InputError as above.
void apply_planner_setting(SolverSettings& settings, const std::string& key, const RawSetting& value);

// Every setting as (YAML key, YAML text), in planner_setting_keys() order, for
// the solution file. Numbers are written in their shortest exact form, so
// feeding the pairs back through settings_from_scenario gives equal settings.
std::vector<std::pair<std::string, std::string>> settings_to_pairs(const SolverSettings& settings);

}  // namespace cecbs
