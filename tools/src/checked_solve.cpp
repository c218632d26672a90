#include "cecbs/tools/checked_solve.hpp"

#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "cecbs/core/logger.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/highlevel/auto_solver.hpp"

namespace cecbs::tools {

void SettingOverrides::set(const std::string& key, const std::string& text, const std::string& origin) {
  const SettingInfo* info = find_setting(key);
  if (!info) throw std::invalid_argument(unknown_setting_message(key));
  values_[key] = {key, text, origin.empty() ? info->flag() : origin};
}

const std::string* SettingOverrides::find(const std::string& key) const {
  const auto it = values_.find(key);
  return it == values_.end() ? nullptr : &it->second.text;
}

std::vector<SettingOverride> SettingOverrides::entries() const {
  std::vector<SettingOverride> out;
  for (const SettingInfo& info : settings_registry())
    if (const auto it = values_.find(info.key); it != values_.end()) out.push_back(it->second);
  return out;
}

namespace {

// "--threads, planner.threads: the two children ... (1 or 2) [default: 1]"
std::string help_of(const SettingInfo& info) {
  std::string value = type_text(info.type, info.choices);
  if (!info.range.empty()) value += ", " + info.range;
  if (!info.unit.empty()) value += ", " + info.unit;
  return info.help + " (" + value + "; planner." + info.key + ") [default: " + info.default_text + "]";
}

CLI::Validator text_check(const std::string& key) {
  return CLI::Validator([key](std::string& text) { return setting_text_problem(key, text); }, "");
}

// "cecbs", "cecbs and pp": the algorithms that read a part.
std::string readers_of(SettingPart part) {
  std::vector<std::string> names;
  for (const AlgorithmInfo& a : algorithms())
    if (uses(a.parts, part)) names.push_back(a.name);
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += (k == 0 ? "" : k + 1 == names.size() ? " and " : ", ") + names[k];
  return out;
}

}  // namespace

void add_setting_overrides(CLI::App& cmd, SettingOverrides& o, bool for_batch) {
  for (const SettingInfo& info : settings_registry()) {
    if (for_batch && info.per_run) continue;
    const std::string key = info.key;
    auto store = [&o, key](const std::string& text) { o.set(key, text); };
    if (key == "keep_tree") {
      cmd.add_flag_callback(
          "--tree", [&o] { o.set("keep_tree", "true", "--tree"); },
          "Keep and draw the final RRT* trees in the SVG (planner.keep_tree)");
      continue;
    }
    if (info.type == SettingType::Boolean) {
      // --flag is true; --flag=false (or =true) says which.
      cmd.add_flag(info.flag() + "{true}", o.flag_values_.emplace_back(), help_of(info))
          ->type_name("[=true|false]")
          ->check(text_check(key))
          ->each(store);
      continue;
    }
    cmd.add_option_function<std::string>(info.flag(), store, help_of(info))
        ->type_name(info.type == SettingType::Choice ? type_text(info.type, info.choices) : "VALUE")
        ->check(text_check(key));
  }
  // Any setting by its key, as a planner: entry: for scripts that go over the registry.
  const auto set_check = [for_batch](std::string& item) -> std::string {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos || eq == 0) return "expected KEY=VALUE, got '" + item + "'";
    const std::string key = item.substr(0, eq);
    const SettingInfo* info = find_setting(key);
    if (!info) return unknown_setting_message(key);
    if (for_batch && info->per_run) return "'" + key + "' is chosen per run by a batch, not by --set";
    return setting_text_problem(key, item.substr(eq + 1));
  };
  cmd.add_option_function<std::vector<std::string>>(
         "--set",
         [&o](const std::vector<std::string>& items) {
           for (const std::string& item : items) {
             const std::size_t eq = item.find('=');
             o.set(item.substr(0, eq), item.substr(eq + 1), "--set " + item.substr(0, eq));
           }
         },
         "Any planner setting by its key, KEY=VALUE as a planner: entry would give it (repeatable; "
         "`cecbs settings` lists the keys)")
      ->type_name("KEY=VALUE")
      ->check(CLI::Validator(set_check, ""));
}

namespace {

// The first override that `algorithm` does not read, refused as such.
void refuse_unread(const std::string& algorithm, const SettingOverrides& overrides) {
  const AlgorithmInfo& info = algorithm_info(algorithm);
  for (const SettingOverride& o : overrides.entries()) {
    const SettingInfo& setting = *find_setting(o.key);
    if (!uses(info.parts, setting.part))
      throw std::invalid_argument(o.origin + " applies only to --algorithm " + readers_of(setting.part));
  }
}

}  // namespace

void check_overrides_apply(const SettingOverrides& overrides) {
  SolverSettings chosen;
  bool given = false;
  for (const SettingOverride& o : overrides.entries())
    if (o.key == "algorithm") {
      apply_setting(chosen, o.key, RawSetting{o.text, SourceMark{o.origin}});
      given = true;
    }
  if (given) refuse_unread(chosen.algorithm, overrides);
}

SolverSettings resolve_settings(const Scenario& scenario, const SettingOverrides& overrides) {
  // The algorithm first (an override, the planner block, the default), so that
  // a setting it would ignore is refused as such, whatever its value.
  SolverSettings chosen;
  if (const auto it = scenario.planner.find("algorithm"); it != scenario.planner.end())
    apply_setting(chosen, "algorithm", it->second);
  for (const SettingOverride& o : overrides.entries())
    if (o.key == "algorithm") apply_setting(chosen, o.key, RawSetting{o.text, SourceMark{o.origin}});
  refuse_unread(chosen.algorithm, overrides);
  SolverSettings settings = settings_from_scenario(scenario, overrides.entries());
  check_algorithm(scenario, settings);
  return settings;
}

namespace {

void add_lower_bound(const Scenario& scenario, Solution& sol, Objective objective,
                     const TerminationCondition& stop, bool anytime) {
  // The yardstick of every plan: the sum of each agent's shortest path around
  // the inflated obstacles, other agents ignored (free_space/lower_bound.hpp),
  // in the objective's terms (lengths, or the times to drive them). Its
  // tangent graphs grow with the square of the obstacle corners, so it is left
  // out once the caller's time is up, except after an anytime run, which
  // always ends so and whose improvement is judged against the bound.
  if (stop.should_stop() && !anytime) {
    log(LogLevel::Info, "lower bound not computed: the time limit or an interrupt ended the run");
    return;
  }
  const double bound = objective_bound(scenario, lower_bound(scenario), objective);
  sol.counters.emplace_back("lower_bound", bound);
  if (has_plan(sol.status) && sol.sum_of_costs && bound > 0.0)
    sol.counters.emplace_back("ratio", *sol.sum_of_costs / bound);
}

void mark_as_bug(CheckedSolve& out, const std::vector<Violation>& violations) {
  Solution& sol = out.result.solution;
  out.violations = violations;
  std::ostringstream msg;
  msg << "BUG: the planner's plan failed the independent validator (" << violations.size()
      << " violation(s)); first: " << violations.front().message;
  log(LogLevel::Error, msg.str());
  for (const Violation& v : violations) log(LogLevel::Error, "  " + v.message);
  sol.status = Status::Error;
  sol.message = msg.str();
}

// True for the violations grid CBS does not rule out by construction.
bool outside_grid_model(const Violation& v, bool inflate) {
  if (v.kind == Violation::Kind::AgentOverlap) return true;
  const bool obstacle = v.kind == Violation::Kind::ObstacleContact || v.kind == Violation::Kind::OutOfBounds;
  return obstacle && !inflate;
}

void classify_grid_plan(CheckedSolve& out, const std::vector<Violation>& violations, bool inflate) {
  for (const Violation& v : violations)
    if (!outside_grid_model(v, inflate)) return mark_as_bug(out, violations);
  Solution& sol = out.result.solution;
  out.violations = violations;
  const auto overlaps = std::count_if(violations.begin(), violations.end(), [](const Violation& v) {
    return v.kind == Violation::Kind::AgentOverlap;
  });
  const auto contacts = static_cast<std::ptrdiff_t>(violations.size()) - overlaps;
  sol.counters.emplace_back("body_overlaps", static_cast<double>(overlaps));
  sol.counters.emplace_back("body_obstacle_contacts", static_cast<double>(contacts));
  sol.status = Status::SolvedOnGrid;
  std::ostringstream msg;
  msg << "grid CBS plan is conflict-free on its grid, but not with the agents' bodies: the validator finds "
      << overlaps << " overlap(s) of bodies and " << contacts
      << " body contact(s) with obstacles or bounds; first: " << violations.front().message;
  sol.message = msg.str();
  log(LogLevel::Info, sol.message);
}

}  // namespace

CheckedSolve solve_checked(const Scenario& scenario, const SolverSettings& settings,
                           const TerminationCondition& stop,
                           std::optional<TerminationCondition::Clock::time_point> started) {
  const AlgorithmInfo& info = algorithm_info(settings.algorithm);
  const auto t0 = started.value_or(TerminationCondition::Clock::now());
  CheckedSolve out;
  out.result = solve(scenario, settings, stop, t0);
  Solution& sol = out.result.solution;
  if (sol.status == Status::Solved) {
    const ValidationReport report = validate_plan(scenario, sol, settings.high.at_goal);
    if (!report.valid()) {
      if (info.keeps_bodies_apart)
        mark_as_bug(out, report.violations);
      else
        classify_grid_plan(out, report.violations, settings.grid.inflate);
    }
  }
  // After prioritized planning with a time limit, auto's LNS has used it up:
  // the bound is computed all the same, as after any anytime run.
  const bool anytime = settings.lns.anytime || (settings.algorithm == "auto" && solved_by(sol) == "pp" &&
                                                std::isfinite(settings.high.time_limit_s));
  add_lower_bound(scenario, sol, info.objective(settings), solve_stop(stop, settings, t0), anytime);
  return out;
}

}  // namespace cecbs::tools
