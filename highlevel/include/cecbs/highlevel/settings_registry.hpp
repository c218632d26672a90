#pragma once
// The settings registry: every planner setting declared once, with its key,
// type, unit, range, help text and the part of the planner that reads it; the
// default is the settings structs' own (solver_settings.hpp). The scenario's
// `planner:` block, the flags of `cecbs solve` and `cecbs batch`, the batch's
// CSV columns, the Python keywords, the solution's recorded `settings:` and the
// README's settings table are all made from it, so a new setting is one
// declaration (settings_registry.cpp) and its use.
//
// Values are YAML text in every front end: a flag's value is read as the same
// plain scalar a `planner:` entry would be, and the Python module writes its
// keywords as YAML (a string as a quoted scalar, so `eta_max="3000"` is refused
// like a quoted number in a file).

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "cecbs/core/scenario.hpp"
#include "cecbs/highlevel/solver_settings.hpp"

namespace cecbs {

// The parts of the planner; an algorithm reads the settings of the parts it
// uses (solve.hpp, AlgorithmInfo::parts).
enum class SettingPart : unsigned {
  Search = 1u << 0,       // every algorithm: which one, its limits, what agents do at their goals
  Continuous = 1u << 1,   // the continuous low level, smoothing and the seed (auto, cecbs, pp)
  Improvement = 1u << 2,  // the polish and anytime LNS of a first plan (auto, cecbs, pp)
  Tree = 1u << 3,         // CE-CBS's constraint tree (auto, cecbs)
  Priority = 1u << 4,     // prioritized planning's orders (auto, pp)
  Grid = 1u << 5,         // grid CBS's grid (grid-cbs)
  Auto = 1u << 6,         // the default algorithm's split of the time limit (auto)
  Threads = 1u << 7,      // the threads of the tree's children and of pp's batches (auto, cecbs, pp)
};
using SettingParts = unsigned;
constexpr SettingParts operator|(SettingPart a, SettingPart b) {
  return static_cast<unsigned>(a) | static_cast<unsigned>(b);
}
constexpr SettingParts operator|(SettingParts a, SettingPart b) {
  return a | static_cast<unsigned>(b);
}
constexpr bool uses(SettingParts parts, SettingPart part) {
  return (parts & static_cast<unsigned>(part)) != 0;
}

// The YAML text a setting takes.
enum class SettingType {
  Count,          // a decimal whole number from 0 to 2^64 - 1
  Integer,        // a decimal integer
  Number,         // a decimal number, or .inf
  Boolean,        // true or false
  Choice,         // one of SettingInfo::choices
  NumberOrAuto,   // auto or a number
  BooleanOrAuto,  // auto, true or false
  NumbersOrAuto,  // auto or a list of numbers
};
// "whole number", "number", "true | false", "auto | number", ... (for help texts).
std::string type_text(SettingType type, const std::vector<std::string>& choices = {});

struct SettingInfo {
  std::string key;  // the `planner:` key and Python keyword; the flag is --key with '-' for '_'
  SettingType type;
  SettingPart part;   // the part of the planner that reads it
  std::string unit;   // e.g. "s", "RRT* nodes", "length units"; empty when it has none
  std::string range;  // what validate() accepts, e.g. "> 0 (.inf = none)"; empty for any value of the type
  std::string help;   // what it does, one sentence
  std::vector<std::string> choices;  // the words a Choice takes
  std::string default_text;          // SolverSettings{}'s value, as YAML text
  // Seed, threads and keep_tree: chosen per run by a batch (its seeds, one
  // thread a run) or changing no result; they are not among the settings a
  // batch's runs share, and a batch has no flag for them.
  bool per_run = false;

  std::string flag() const;  // "--eta-max"
};

// Every setting, in the order solution files record them.
const std::vector<SettingInfo>& settings_registry();
// The setting of that key, or null.
const SettingInfo* find_setting(std::string_view key);

// "unknown planner setting 'eta_mx' (did you mean 'eta_max'?)", or "... (expected
// one of: seed, time_limit, ...)" when no key is near.
std::string unknown_setting_message(const std::string& key);

// Sets one setting from its YAML text (value.yaml), without validating the
// whole. Throws InputError at value.mark: field "planner" for an unknown key
// (unknown_setting_message); field "planner.<key>" for text of the wrong kind,
// "expected a non-negative integer, got '-3'".
void apply_setting(SolverSettings& settings, const std::string& key, const RawSetting& value);

// The message apply_setting would throw for `text` as the value of `key` (a
// known key), or "" when it reads; for checking a command-line value as it is parsed.
std::string setting_text_problem(const std::string& key, const std::string& text);

// A setting given over the scenario's `planner:` block (a flag, a keyword).
struct SettingOverride {
  std::string key;
  std::string text;    // the value as YAML text
  std::string origin;  // who gave it, for messages: "--eta-max", "cecbs.solve(eta_max=...)"
};

// Parses Scenario::planner over the defaults, applies the overrides over it and
// validates the result. Throws InputError as apply_setting, at the entry's mark
// (an override's origin as the file); for values that read but do not validate
// (validate() of the structs) with the validate message, which names the key:
// where an override set that key, std::invalid_argument "<origin> <text>:
// <message>" (e.g. "--time-limit 0: high-level setting 'time_limit' must be > 0
// seconds (.inf = none) (got 0)"); else InputError at the mark of the entry it
// names (field "planner.<key>"), else at the planner block's first entry.
SolverSettings settings_from_scenario(const Scenario& scenario,
                                      const std::vector<SettingOverride>& overrides = {});

// One setting's YAML text in `settings`.
std::string setting_text(const SolverSettings& settings, const std::string& key);
// Every setting as (key, YAML text), in registry order. Numbers are written in
// their shortest exact form, so feeding the pairs back through apply_setting
// gives equal settings.
std::vector<std::pair<std::string, std::string>> settings_to_pairs(const SolverSettings& settings);

// The settings a solve of `agents` agents with `settings` reads, as (key, YAML
// text) in registry order, with the values in force where the algorithm or the
// agent count decides them: `polish` (auto: the algorithm's default; under
// `algorithm: auto` it stays auto, as each stage records its own),
// `lns_neighbourhood` (at most agents - 1), `conflict_avoidance` (auto:
// suboptimality - 1) and `eta_cap` (0: 16 x eta_max). The lengths marked auto
// stay `auto`: they are multiples of each agent's own covering radius.
std::vector<std::pair<std::string, std::string>> settings_in_force(const SolverSettings& settings,
                                                                   std::size_t agents);

// The README's settings table (Markdown): one row per setting with its key,
// type and range, default, unit, the algorithms that read it and its help.
std::string settings_table_markdown();

}  // namespace cecbs
