#include <catch2/catch.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "cecbs/highlevel/solve.hpp"

using namespace cecbs;

namespace {

// A scenario whose planner block is written as if it came from file "s.yaml",
// one entry per line starting at line 10, column 3.
Scenario with_planner(const std::vector<std::pair<std::string, std::string>>& entries) {
  Scenario s;
  s.source = "s.yaml";
  int line = 10;
  for (const auto& [key, yaml] : entries) s.planner[key] = RawSetting{yaml, SourceMark{"s.yaml", line++, 3}};
  return s;
}

std::string error_of(const Scenario& s) {
  try {
    settings_from_scenario(s);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

}  // namespace

TEST_CASE("planner settings: an empty block gives the structs' defaults", "[settings_registry]") {
  const SolverSettings parsed = settings_from_scenario(Scenario{});
  CHECK(settings_to_pairs(parsed) == settings_to_pairs(SolverSettings{}));
}

TEST_CASE("planner settings: every key reaches its field", "[settings_registry]") {
  const Scenario s = with_planner({{"algorithm", "pp"},
                                   {"seed", "42"},
                                   {"time_limit", ".inf"},
                                   {"node_limit", "77"},
                                   {"unsafe_margin", "2.5"},
                                   {"at_goal", "vanish"},
                                   {"relax_on_failure", "false"},
                                   {"suboptimality", "1.25"},
                                   {"conflict_avoidance", "0.125"},
                                   {"threads", "2"},
                                   {"anytime", "true"},
                                   {"polish", "false"},
                                   {"lns_neighbourhood", "5"},
                                   {"lns_iterations", "12"},
                                   {"pp_order", "scenario"},
                                   {"pp_restart", "random"},
                                   {"pp_batch", "4"},
                                   {"keep_tree", "true"},
                                   {"waiting", "never"},
                                   {"eta_max", "8000"},
                                   {"eta_min", "400"},
                                   {"eta_step", "0.25"},
                                   {"max_replans", "3"},
                                   {"eta_cap", "9000"},
                                   {"guide", "false"},
                                   {"guide_bias", "0.4"},
                                   {"step", "15"},
                                   {"goal_bias", "0.1"},
                                   {"gamma", "300"},
                                   {"radius_cap", "40"},
                                   {"min_angle", "60"},
                                   {"shortcut_tries", "50"},
                                   {"corner_cut_passes", "2"},
                                   {"safety_margin", "0.001"},
                                   {"smoothing_clearance", "0.25"},
                                   {"accept_raw_fallback", "false"},
                                   {"spline_degree", "4"},
                                   {"fit", "smoothing"},
                                   {"knots", "uniform"},
                                   {"s_schedule", "[0, 2.5, 7]"},
                                   {"samples_per_unit", "2"},
                                   {"cell", "0.5"},
                                   {"inflate", "true"},
                                   {"cecbs_share", "0.5"}});
  const SolverSettings p = settings_from_scenario(s);
  CHECK(p.algorithm == "pp");
  CHECK(p.high.seed == 42);
  CHECK(std::isinf(p.high.time_limit_s));
  CHECK(p.high.node_limit == 77);
  CHECK(p.high.unsafe_margin == 2.5);
  CHECK_FALSE(settings_from_scenario(with_planner({{"unsafe_margin", "auto"}})).high.unsafe_margin);
  CHECK_FALSE(SolverSettings{}.high.unsafe_margin);  // auto by default
  CHECK(p.high.at_goal == AtGoal::Vanish);
  CHECK_FALSE(p.high.relax_on_failure);
  CHECK(p.high.suboptimality == 1.25);
  CHECK(SolverSettings{}.high.suboptimality == 1.0);  // best-first by default
  CHECK(p.high.conflict_avoidance == 0.125);
  CHECK(p.high.avoidance() == 0.125);
  CHECK_FALSE(SolverSettings{}.high.conflict_avoidance);  // auto: W - 1, off at W = 1
  CHECK(SolverSettings{}.high.avoidance() == 0.0);
  CHECK(settings_from_scenario(with_planner({{"suboptimality", "1.5"}, {"conflict_avoidance", "auto"}}))
            .high.avoidance() == 0.5);
  CHECK(p.high.threads == 2);
  CHECK(p.lns.anytime);
  CHECK(p.lns.neighbourhood == 5);
  CHECK(p.lns.iterations == 12);
  CHECK_FALSE(SolverSettings{}.lns.anytime);
  CHECK(p.lns.polish == std::optional<bool>(false));
  // auto: on for CE-CBS, off for prioritized planning.
  CHECK_FALSE(SolverSettings{}.lns.polish.has_value());
  CHECK(SolverSettings{}.lns.polishes(false));
  CHECK_FALSE(SolverSettings{}.lns.polishes(true));
  CHECK_FALSE(settings_from_scenario(with_planner({{"polish", "auto"}})).lns.polish.has_value());
  CHECK(settings_from_scenario(with_planner({{"polish", "true"}})).lns.polish == std::optional<bool>(true));
  CHECK_THROWS_WITH(settings_from_scenario(with_planner({{"polish", "yes"}})),
                    Catch::Contains("expected auto, true or false, got 'yes'"));
  // time_limit .inf is fine with an iteration cap; without one anytime would never stop.
  CHECK_THROWS_WITH(settings_from_scenario(with_planner({{"time_limit", ".inf"}, {"anytime", "true"}})),
                    Catch::Contains("anytime needs a finite time_limit or lns_iterations > 0"));
  CHECK(p.pp.order == PriorityOrder::Scenario);
  CHECK(p.pp.restart == PriorityRestart::Random);
  CHECK(p.pp.batch == 4);
  CHECK(SolverSettings{}.pp.batch == 1);
  CHECK(p.low.keep_tree);
  CHECK_FALSE(p.low.accept_raw_fallback);
  CHECK(p.low.waiting == Waiting::Never);
  CHECK(SolverSettings{}.low.waiting == Waiting::Allowed);
  CHECK(p.low.eta_max == 8000);
  CHECK(p.low.eta_min == 400);
  CHECK(p.low.eta_step == 0.25);
  CHECK(p.low.max_replans == 3);
  CHECK(p.low.eta_cap == 9000);
  CHECK_FALSE(p.low.guide);
  CHECK(p.low.guide_bias == 0.4);
  CHECK(p.low.step == 15.0);
  CHECK(p.low.goal_bias == 0.1);
  CHECK(p.low.gamma == 300.0);
  CHECK(p.low.radius_cap == 40.0);
  CHECK(p.low.min_angle_deg == 60.0);
  CHECK(p.low.shortcut_tries == 50);
  CHECK(p.low.corner_cut_passes == 2);
  CHECK(p.low.safety_margin == 0.001);
  CHECK(p.low.smoothing_clearance == 0.25);
  CHECK(p.smoothing.degree == 4);
  CHECK(p.smoothing.fit == SplineFit::Smoothing);
  CHECK(p.smoothing.knots == KnotPlacement::Uniform);
  CHECK(p.smoothing.s_schedule == std::vector<double>{0.0, 2.5, 7.0});
  CHECK(p.smoothing.samples_per_unit == 2.0);
  CHECK(p.grid.cell == 0.5);
  CHECK(p.grid.inflate);
  CHECK(p.automatic.cecbs_share == 0.5);
  CHECK(SolverSettings{}.automatic.cecbs_share == 0.25);
  // Every accepted key is exercised above.
  CHECK(s.planner.size() == settings_registry().size());
}

TEST_CASE("planner settings: unknown keys are errors at their mark, with a suggestion",
          "[settings_registry]") {
  CHECK(error_of(with_planner({{"seed", "1"}, {"eta_mx", "10"}})) ==
        "s.yaml:11:3: planner: unknown planner setting 'eta_mx' (did you mean 'eta_max'?)");
  CHECK(error_of(with_planner({{"min_angel", "30"}})) ==
        "s.yaml:10:3: planner: unknown planner setting 'min_angel' (did you mean 'min_angle'?)");
  const std::string far = error_of(with_planner({{"colour", "red"}}));
  CHECK_THAT(far,
             Catch::StartsWith("s.yaml:10:3: planner: unknown planner setting 'colour' (expected one of: "
                               "algorithm, seed, time_limit, node_limit,"));
  CHECK_THAT(far, Catch::EndsWith("cell, inflate, cecbs_share)"));
}

TEST_CASE("planner settings: values of the wrong kind name the key and the value", "[settings_registry]") {
  CHECK(error_of(with_planner({{"eta_max", "-3"}})) ==
        "s.yaml:10:3: planner.eta_max: expected a non-negative integer, got '-3'");
  CHECK(error_of(with_planner({{"seed", "1.5"}})) ==
        "s.yaml:10:3: planner.seed: expected a non-negative integer, got '1.5'");
  CHECK(error_of(with_planner({{"unsafe_margin", "soon"}})) ==
        "s.yaml:10:3: planner.unsafe_margin: expected auto or a number, got 'soon'");
  CHECK(error_of(with_planner({{"step", "far"}})) ==
        "s.yaml:10:3: planner.step: expected auto or a number, got 'far'");
  CHECK(error_of(with_planner({{"at_goal", "stay"}})) ==
        "s.yaml:10:3: planner.at_goal: expected park or vanish, got 'stay'");
  CHECK(error_of(with_planner({{"fit", "[1, 2]"}})) ==
        "s.yaml:10:3: planner.fit: expected control_points or smoothing, got a list");
  CHECK(error_of(with_planner({{"s_schedule", "5"}})) ==
        "s.yaml:10:3: planner.s_schedule: expected a list of numbers, got '5'");
  CHECK(error_of(with_planner({{"s_schedule", "[0, x]"}})) ==
        "s.yaml:10:3: planner.s_schedule: expected a list of numbers, got 'x' in it");
  CHECK(error_of(with_planner({{"keep_tree", "maybe"}})) ==
        "s.yaml:10:3: planner.keep_tree: expected true or false, got 'maybe'");
  CHECK(error_of(with_planner({{"threads", "two"}})) ==
        "s.yaml:10:3: planner.threads: expected an integer, got 'two'");
  CHECK(error_of(with_planner({{"algorithm", "ccbs"}})) ==
        "s.yaml:10:3: planner.algorithm: expected auto or cecbs or pp or grid-cbs, got 'ccbs'");
  CHECK(error_of(with_planner({{"pp_order", "tallest_first"}})) ==
        "s.yaml:10:3: planner.pp_order: expected shortest_first or longest_first or scenario, got "
        "'tallest_first'");
}

TEST_CASE("planner settings: quoted and tagged numbers and booleans are refused", "[settings_registry]") {
  CHECK(error_of(with_planner({{"step", "\"5\""}})) ==
        "s.yaml:10:3: planner.step: expected auto or a number, got the string \"5\" (numbers and booleans "
        "are not "
        "quoted)");
  CHECK(error_of(with_planner({{"seed", "'7'"}})) ==
        "s.yaml:10:3: planner.seed: expected a non-negative integer, got the string \"7\" (numbers and "
        "booleans are not quoted)");
  CHECK(error_of(with_planner({{"keep_tree", "\"true\""}})) ==
        "s.yaml:10:3: planner.keep_tree: expected true or false, got the string \"true\" (numbers and "
        "booleans are not quoted)");
  CHECK(error_of(with_planner({{"s_schedule", "[0, \"1\"]"}})) ==
        "s.yaml:10:3: planner.s_schedule: expected a number in the list, got the string \"1\" (numbers and "
        "booleans are not quoted)");
  CHECK(error_of(with_planner({{"unsafe_margin", "\"auto\""}})) == "(no error)");
}

TEST_CASE("planner settings: a tagged value in a scenario's planner block keeps its tag",
          "[settings_registry]") {
  const std::string text =
      "map: {bounds: [[0, 0], [10, 10]]}\nagents: [{name: a, start: [1, 1], goal: [2, 2], radius: 0.5, "
      "speed: 1}]\nplanner:\n  step: !meters 2\n  gamma: \"3\"\n";
  const Scenario s = parse_scenario(text, "s.yaml");
  CHECK(s.planner.at("step").yaml == "!<!meters> \"2\"");
  CHECK(error_of(s) ==
        "s.yaml:5:3: planner.gamma: expected a number, got the string \"3\" (numbers and booleans are not "
        "quoted)");
  Scenario only_step = s;
  only_step.planner.erase("gamma");
  CHECK(error_of(only_step) ==
        "s.yaml:4:3: planner.step: expected auto or a number, got '2' tagged '!meters' (numbers and booleans "
        "carry no "
        "tag)");
}

TEST_CASE("planner settings: values that do not validate are reported at the entry they concern",
          "[settings_registry]") {
  CHECK(
      error_of(with_planner({{"seed", "1"}, {"eta_min", "6000"}})) ==
      "s.yaml:11:3: planner.eta_min: low-level setting 'eta_min' must not exceed eta_max = 5000 (got 6000)");
  CHECK(error_of(with_planner({{"threads", "3"}})) ==
        "s.yaml:10:3: planner.threads: high-level setting 'threads' must be 1 or 2 (got 3)");
  CHECK(error_of(with_planner({{"suboptimality", "0.9"}})) ==
        "s.yaml:10:3: planner.suboptimality: high-level setting 'suboptimality' must be finite and >= 1 (got "
        "0.9)");
  CHECK(error_of(with_planner({{"suboptimality", "1.1"}, {"conflict_avoidance", "0.2"}})) ==
        "s.yaml:11:3: planner.conflict_avoidance: high-level setting 'conflict_avoidance' must not exceed "
        "suboptimality - 1 = 0.1 (a preferred plan may cost at most that much more, within the focal "
        "bound) (got 0.2)");
  CHECK(error_of(with_planner({{"time_limit", "-1"}})) ==
        "s.yaml:10:3: planner.time_limit: high-level setting 'time_limit' must be > 0 seconds (.inf = none) "
        "(got -1)");
  CHECK(error_of(with_planner({{"unsafe_margin", ".nan"}})) ==
        "s.yaml:10:3: planner.unsafe_margin: high-level setting 'unsafe_margin' must be finite and >= 0 (or "
        "auto) (got "
        "nan)");
  CHECK(error_of(with_planner({{"spline_degree", "9"}})) ==
        "s.yaml:10:3: planner.spline_degree: smoothing setting 'spline_degree' must be between 1 and 7 (got "
        "9)");
  // eta_max alone is fine but then conflicts with the default eta_min: the message
  // names eta_min, which is not in the block, so the block's first entry is used.
  CHECK(error_of(with_planner({{"seed", "3"}, {"eta_max", "100"}})) ==
        "s.yaml:10:3: planner: low-level setting 'eta_min' must not exceed eta_max = 100 (got 500)");
}

TEST_CASE("planner settings: settings_to_pairs reads back to the same settings",
          "[settings_registry][property]") {
  Rng rng(5);
  for (int trial = 0; trial < 50; ++trial) {
    SolverSettings s;
    s.high.seed = rng();
    s.high.time_limit_s = trial % 5 == 0 ? INFINITY : uniform(rng, 0.01, 100.0);
    s.high.node_limit = 1 + uniform_index(rng, 1000000);
    if (trial % 4) s.high.unsafe_margin = uniform(rng, 0.0, 10.0);
    s.high.at_goal = trial % 2 ? AtGoal::Park : AtGoal::Vanish;
    s.high.threads = 1 + static_cast<int>(uniform_index(rng, 2));
    s.high.suboptimality = trial % 3 ? uniform(rng, 1.0, 3.0) : 1.0;
    if (trial % 2) s.high.conflict_avoidance = uniform(rng, 0.0, 1.0) * (s.high.suboptimality - 1.0);
    s.low.eta_max = 1000 + uniform_index(rng, 9000);
    s.low.eta_min = 2 + uniform_index(rng, 998);
    s.low.eta_step = uniform(rng, 0.1, 0.9);
    s.low.goal_bias = uniform(rng, 0.0, 0.5);
    s.low.min_angle_deg = uniform(rng, 0.0, 179.0);
    s.low.safety_margin = uniform(rng, 0.0, 1e-3);
    s.smoothing.fit = trial % 3 ? SplineFit::ControlPoints : SplineFit::Smoothing;
    s.smoothing.s_schedule = {uniform(rng, 0.0, 1.0), uniform(rng, 1.0, 1e3)};
    s.smoothing.samples_per_unit = uniform(rng, 0.1, 5.0);
    const auto pairs = settings_to_pairs(s);
    const SolverSettings back = settings_from_scenario(with_planner(pairs));
    CHECK(settings_to_pairs(back) == pairs);
    CHECK(back.high.time_limit_s == s.high.time_limit_s);
    CHECK(back.low.eta_step == s.low.eta_step);  // exact: shortest round-trip text
    CHECK(back.smoothing.s_schedule == s.smoothing.s_schedule);
  }
}

TEST_CASE("planner settings: overrides apply over the block; a bad override is named by its origin",
          "[settings_registry]") {
  const Scenario s = with_planner({{"eta_max", "4000"}, {"eta_min", "3000"}});
  // The block alone is valid; the override is checked with it.
  CHECK(settings_from_scenario(s, {{"eta_max", "8000", "--eta-max"}}).low.eta_max == 8000);
  CHECK_THROWS_WITH(settings_from_scenario(s, {{"eta_max", "2000", "--eta-max"}}),
                    "--eta-max 2000: low-level setting 'eta_min' must not exceed eta_max = 2000 (got 3000)");
  CHECK_THROWS_WITH(
      settings_from_scenario(Scenario{}, {{"time_limit", "0", "--time-limit"}}),
      "--time-limit 0: high-level setting 'time_limit' must be > 0 seconds (.inf = none) (got 0)");
  // An override of another key leaves the block's entry to be named.
  CHECK(error_of(with_planner({{"threads", "3"}})) ==
        "s.yaml:10:3: planner.threads: high-level setting 'threads' must be 1 or 2 (got 3)");
  // A quoted number from a front end is a string, as in a file.
  CHECK_THROWS_WITH(settings_from_scenario(Scenario{}, {{"eta_max", "\"3000\"", "--eta-max"}}),
                    "--eta-max: planner.eta_max: expected a non-negative integer, got the string \"3000\" "
                    "(numbers and booleans are not quoted)");
  CHECK(setting_text_problem("eta_max", "-1") == "expected a non-negative integer, got '-1'");
  CHECK(setting_text_problem("eta_max", "010") == "");
  CHECK(setting_text_problem("waiting", "sometimes") == "expected allowed or never, got 'sometimes'");
}

TEST_CASE("settings registry: every setting's default is the structs' and reads back",
          "[settings_registry]") {
  const SolverSettings defaults;
  for (const SettingInfo& info : settings_registry()) {
    INFO(info.key);
    CHECK(info.default_text == setting_text(defaults, info.key));
    SolverSettings back;
    apply_setting(back, info.key, RawSetting{info.default_text, SourceMark{}});
    CHECK(setting_text(back, info.key) == info.default_text);
    CHECK_FALSE(info.help.empty());
    CHECK(find_setting(info.key) == &info);
    // Some algorithm reads it.
    bool read = false;
    for (const AlgorithmInfo& a : algorithms()) read = read || uses(a.parts, info.part);
    CHECK(read);
  }
  CHECK(find_setting("eta_max")->flag() == "--eta-max");
  CHECK(find_setting("eta_mx") == nullptr);
}

TEST_CASE("settings in force: what the algorithm reads, with the values it decides", "[settings_registry]") {
  auto in_force = [](const SolverSettings& s, std::size_t agents) {
    std::map<std::string, std::string> out;
    for (const auto& [key, value] : settings_in_force(s, agents)) out[key] = value;
    return out;
  };
  SolverSettings s;
  CHECK(s.algorithm == "auto");
  const auto all = in_force(s, 4);
  CHECK(all.at("polish") == "auto");  // each stage records its own
  CHECK(all.at("cecbs_share") == "0.25");
  CHECK(all.count("pp_order"));
  CHECK_FALSE(all.count("cell"));
  s.algorithm = "cecbs";
  s.high.suboptimality = 1.5;
  const auto cecbs = in_force(s, 4);
  CHECK(cecbs.at("algorithm") == "cecbs");
  CHECK(cecbs.at("polish") == "true");             // auto: on for CE-CBS
  CHECK(cecbs.at("lns_neighbourhood") == "3");     // 8 capped at 4 - 1
  CHECK(cecbs.at("conflict_avoidance") == "0.5");  // auto: W - 1
  CHECK(cecbs.at("eta_cap") == "80000");           // 0: 16 x eta_max
  CHECK(cecbs.at("step") == "auto");               // a multiple of each agent's radius
  CHECK_FALSE(cecbs.count("pp_order"));
  CHECK_FALSE(cecbs.count("cell"));
  CHECK_FALSE(cecbs.count("cecbs_share"));
  s.algorithm = "pp";
  const auto pp = in_force(s, 20);
  CHECK(pp.at("polish") == "false");  // auto: off for prioritized planning
  CHECK(pp.at("lns_neighbourhood") == "8");
  CHECK(pp.at("pp_order") == "shortest_first");
  CHECK(pp.at("threads") == "1");  // the agents of a batch on two threads
  CHECK_FALSE(pp.count("suboptimality"));
  s.algorithm = "grid-cbs";
  std::vector<std::string> grid_keys;
  for (const auto& [key, value] : settings_in_force(s, 2)) grid_keys.push_back(key);
  CHECK(grid_keys ==
        std::vector<std::string>{"algorithm", "time_limit", "node_limit", "at_goal", "cell", "inflate"});
}

TEST_CASE("settings registry: README's settings table is the registry's", "[settings_registry]") {
  std::ifstream in(std::string(CECBS_SOURCE_DIR) + "/README.md");
  std::stringstream text;
  text << in.rdbuf();
  const std::string readme = text.str();
  const std::string table = settings_table_markdown();
  INFO(
      "README.md's table under \"Planner settings\" differs from the registry: replace it by the output of "
      "`build/bin/cecbs settings --markdown`");
  CHECK(readme.find(table) != std::string::npos);
}
