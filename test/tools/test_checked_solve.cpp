// solve_checked with either algorithm: every plan the validator passes is
// Solved; a grid CBS plan whose only faults are the bodies its model ignores is
// SolvedOnGrid with those faults counted; settings that would be ignored are
// refused.
#include <catch2/catch.hpp>

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/tools/checked_solve.hpp"

#include "../support/disk_agent.hpp"

using namespace cecbs;
using namespace cecbs::tools;

namespace {

using test::disk_agent;

SolverSettings grid_request(const Scenario& sc, bool inflate = false) {
  SettingOverrides o;
  o.set("algorithm", "grid-cbs");
  if (inflate) o.set("inflate", "true");
  o.set("time_limit", "30");
  return resolve_settings(sc, o);
}

double counter(const Solution& sol, const std::string& name) {
  const auto v = sol.counter(name);
  REQUIRE(v.has_value());
  return *v;
}

}  // namespace

// Two wide bodies swap along one row of an open 10 x 10 room:
//   +----------+
//   |  a ->    |   grid CBS moves one of them a cell aside (1 apart),
//   |    <- b  |   which point agents allow and disks of radius 1 do not
//   +----------+
TEST_CASE("grid CBS plan with bodies in contact is solved on the grid only", "[solve][grid-cbs]") {
  Scenario sc;
  sc.map.bounds = {{0, 0}, {10, 10}};
  sc.agents = {disk_agent("a", {1.5, 5.5}, {8.5, 5.5}, 1.0), disk_agent("b", {8.5, 5.5}, {1.5, 5.5}, 1.0)};
  const CheckedSolve run = solve_checked(sc, grid_request(sc), TerminationCondition());
  const Solution& sol = run.result.solution;
  REQUIRE(sol.status == Status::SolvedOnGrid);
  CHECK(counter(sol, "body_overlaps") >= 1.0);
  CHECK(counter(sol, "body_obstacle_contacts") == 0.0);
  CHECK(counter(sol, "ratio") >= 1.0);
  CHECK(sol.message.find("not with the agents' bodies") != std::string::npos);
  const ValidationReport report = validate_plan(sc, sol);
  REQUIRE_FALSE(report.valid());
  for (const Violation& v : report.violations) CHECK(v.kind == Violation::Kind::AgentOverlap);
  CHECK(run.violations.size() == report.violations.size());
}

TEST_CASE("grid CBS plan that the validator passes stays solved", "[solve][grid-cbs]") {
  // Far apart, small bodies: nothing to collide with.
  Scenario sc;
  sc.map.bounds = {{0, 0}, {10, 10}};
  sc.map.obstacles = {{{4, 0}, {6, 4}}};
  sc.agents = {disk_agent("a", {1.5, 1.5}, {8.5, 1.5}, 0.2), disk_agent("b", {1.5, 8.5}, {8.5, 8.5}, 0.2)};
  const CheckedSolve run = solve_checked(sc, grid_request(sc, true), TerminationCondition());
  const Solution& sol = run.result.solution;
  REQUIRE(sol.status == Status::Solved);
  CHECK(validate_plan(sc, sol).valid());
  CHECK(run.violations.empty());
  CHECK_FALSE(sol.counter("body_overlaps").has_value());
  CHECK(counter(sol, "ratio") >= 1.0 - 1e-12);
}

TEST_CASE("bundled 4 x 4 rooms under grid CBS: solved or solved on the grid, never an error",
          "[solve][grid-cbs]") {
  for (const char* name :
       {"room4x4_2", "room4x4_3", "room4x4_4", "room4x4_obstacle_2", "room4x4_obstacle_3"}) {
    const Scenario sc = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
    for (const bool inflate : {false, true}) {
      INFO(name << (inflate ? " inflated" : ""));
      const CheckedSolve run = solve_checked(sc, grid_request(sc, inflate), TerminationCondition());
      const Status s = run.result.solution.status;
      CHECK((s == Status::Solved || s == Status::SolvedOnGrid));
      if (s == Status::Solved) CHECK(validate_plan(sc, run.result.solution).valid());
      if (s == Status::SolvedOnGrid && inflate)
        for (const Violation& v : run.violations) CHECK(v.kind == Violation::Kind::AgentOverlap);
    }
  }
}

TEST_CASE("settings that grid CBS or CE-CBS would ignore are refused", "[solve][grid-cbs]") {
  Scenario sc;
  sc.map.bounds = {{0, 0}, {10, 10}};
  sc.agents = {disk_agent("a", {1.5, 1.5}, {8.5, 1.5}, 0.2)};
  SettingOverrides o;
  o.set("cell", "0.5");
  CHECK_THROWS_WITH(resolve_settings(sc, o), "--cell applies only to --algorithm grid-cbs");
  o.erase("cell");
  o.set("inflate", "true");
  CHECK_THROWS_WITH(resolve_settings(sc, o), "--inflate applies only to --algorithm grid-cbs");
  o.erase("inflate");
  o.set("algorithm", "grid-cbs");
  o.set("at_goal", "vanish");
  CHECK_THROWS_WITH(resolve_settings(sc, o),
                    "grid-cbs plans park at their goals; --at-goal vanish is not supported");
  o.erase("at_goal");
  for (const char* cecbs_only : {"eta_max", "seed", "suboptimality", "threads", "anytime"}) {
    SettingOverrides other = o;
    other.set(cecbs_only, "1");
    CHECK_THROWS_WITH(
        resolve_settings(sc, other),
        Catch::Matches("--[a-z-]+ applies only to --algorithm auto(, cecbs and pp| and cecbs)"));
  }
  o.set("cell", "0.5");
  o.set("time_limit", "7");
  o.set("node_limit", "99");
  const SolverSettings r = resolve_settings(sc, o);
  CHECK(r.algorithm == "grid-cbs");
  CHECK(r.grid.cell == 0.5);
  CHECK(r.high.time_limit_s == 7.0);
  CHECK(r.high.node_limit == 99);
}

TEST_CASE("the suboptimality flag reaches CE-CBS's settings; other algorithms and bad values are refused",
          "[solve]") {
  Scenario sc;
  sc.map.bounds = {{0, 0}, {10, 10}};
  sc.agents = {disk_agent("a", {1.5, 1.5}, {8.5, 1.5}, 0.2)};
  SettingOverrides o;
  CHECK(resolve_settings(sc, o).high.suboptimality == 1.0);
  o.set("suboptimality", "1.2");
  CHECK(resolve_settings(sc, o).high.suboptimality == 1.2);
  for (const char* other : {"pp", "grid-cbs"}) {
    o.set("algorithm", other);
    CHECK_THROWS_WITH(resolve_settings(sc, o), "--suboptimality applies only to --algorithm auto and cecbs");
  }
  o.erase("algorithm");
  o.set("suboptimality", "0.8");
  CHECK_THROWS_WITH(resolve_settings(sc, o),
                    Catch::Contains("high-level setting 'suboptimality' must be finite and >= 1 (got 0.8)"));
}

TEST_CASE(
    "the conflict-avoidance flag reaches CE-CBS's settings; other algorithms and bad values are refused",
    "[solve]") {
  Scenario sc;
  sc.map.bounds = {{0, 0}, {10, 10}};
  sc.agents = {disk_agent("a", {1.5, 1.5}, {8.5, 1.5}, 0.2)};
  SettingOverrides o;
  o.set("suboptimality", "1.5");
  CHECK_FALSE(resolve_settings(sc, o).high.conflict_avoidance);  // auto
  CHECK(resolve_settings(sc, o).high.avoidance() == 0.5);
  o.set("conflict_avoidance", "0.25");
  CHECK(resolve_settings(sc, o).high.avoidance() == 0.25);
  for (const char* other : {"pp", "grid-cbs"}) {
    o.set("algorithm", other);
    o.erase("suboptimality");
    o.set("conflict_avoidance", "0");
    CHECK_THROWS_WITH(resolve_settings(sc, o),
                      "--conflict-avoidance applies only to --algorithm auto and cecbs");
  }
  o.erase("algorithm");
  o.set("suboptimality", "1.2");
  o.set("conflict_avoidance", "0.3");
  CHECK_THROWS_WITH(resolve_settings(sc, o), Catch::Contains("'conflict_avoidance' must not exceed"));
}

TEST_CASE("every setting has a flag on solve; batch leaves out those it chooses per run",
          "[solve][settings]") {
  CLI::App solve;
  SettingOverrides o;
  add_setting_overrides(solve, o);
  CLI::App batch;
  SettingOverrides b;
  add_setting_overrides(batch, b, true);
  for (const SettingInfo& info : settings_registry()) {
    INFO(info.key);
    const std::string flag = info.key == "keep_tree" ? "--tree" : info.flag();
    CHECK(solve.get_option_no_throw(flag) != nullptr);
    CHECK((batch.get_option_no_throw(flag) == nullptr) == info.per_run);
  }
}

TEST_CASE("flags are read as the planner block's values, and override it", "[solve][settings]") {
  CLI::App app;
  SettingOverrides o;
  add_setting_overrides(app, o);
  app.parse(
      std::vector<std::string>{"0.25", "--eta-step", "--guide=false", "--anytime", "2", "--lns-iterations"});
  Scenario sc;
  sc.map.bounds = {{0, 0}, {10, 10}};
  sc.agents = {disk_agent("a", {1.5, 1.5}, {8.5, 1.5}, 0.2)};
  sc.planner["eta_step"] = RawSetting{"0.75", SourceMark{"s.yaml", 3, 3}};
  const SolverSettings s = resolve_settings(sc, o);
  CHECK(s.low.eta_step == 0.25);
  CHECK_FALSE(s.low.guide);
  CHECK(s.lns.anytime);
  CHECK(s.lns.iterations == 2);
  // A bad value is refused as it is parsed, naming the flag.
  CLI::App bad;
  SettingOverrides ob;
  add_setting_overrides(bad, ob);
  CHECK_THROWS_WITH(bad.parse(std::vector<std::string>{"-1", "--eta-max"}),
                    "--eta-max: expected a non-negative integer, got '-1'");
  CHECK_THROWS_WITH(bad.parse(std::vector<std::string>{"--guide=maybe"}),
                    "--guide: expected true or false, got 'maybe'");
  // A value of the right kind outside the setting's range: the flag and the rule.
  SettingOverrides zero;
  zero.set("time_limit", "0");
  CHECK_THROWS_WITH(
      resolve_settings(sc, zero),
      "--time-limit 0: high-level setting 'time_limit' must be > 0 seconds (.inf = none) (got 0)");
  // Grid CBS plans on one thread: --threads means nothing to it.
  SettingOverrides threads;
  threads.set("algorithm", "grid-cbs");
  threads.set("threads", "2");
  CHECK_THROWS_WITH(resolve_settings(sc, threads),
                    "--threads applies only to --algorithm auto, cecbs and pp");
  CHECK_THROWS_WITH(threads.set("eta_mx", "1"), "unknown planner setting 'eta_mx' (did you mean 'eta_max'?)");
}

TEST_CASE("a generic --set KEY=VALUE sets any setting by its key, on solve and batch", "[solve][settings]") {
  Scenario sc;
  sc.map.bounds = {{0, 0}, {10, 10}};
  sc.agents = {disk_agent("a", {1.5, 1.5}, {8.5, 1.5}, 0.2)};
  sc.planner["eta_step"] = RawSetting{"0.75", SourceMark{"s.yaml", 3, 3}};
  for (const bool for_batch : {false, true}) {
    INFO("batch: " << for_batch);
    CLI::App app;
    SettingOverrides o;
    add_setting_overrides(app, o, for_batch);
    // CLI11 takes a vector of arguments last first.
    app.parse(std::vector<std::string>{"pp_order=longest_first", "--set", "guide=false", "--set",
                                       "eta_step=0.25", "--set"});
    const SolverSettings s = resolve_settings(sc, o);
    CHECK(s.low.eta_step == 0.25);
    CHECK_FALSE(s.low.guide);
    CHECK(s.pp.order == PriorityOrder::LongestFirst);
  }
  // Bad items are refused as they are parsed, naming what is wrong.
  auto refusal = [](const std::string& item, bool for_batch) {
    CLI::App app;
    SettingOverrides o;
    add_setting_overrides(app, o, for_batch);
    try {
      app.parse(std::vector<std::string>{item, "--set"});
    } catch (const CLI::ParseError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK(refusal("eta_step", false) == "--set: expected KEY=VALUE, got 'eta_step'");
  CHECK(refusal("eta_mx=3", false) == "--set: unknown planner setting 'eta_mx' (did you mean 'eta_max'?)");
  CHECK(refusal("eta_max=-1", false) == "--set: expected a non-negative integer, got '-1'");
  CHECK(refusal("seed=3", true) == "--set: 'seed' is chosen per run by a batch, not by --set");
  CHECK(refusal("seed=3", false) == "accepted");
  // A value that reads but does not validate names the --set that gave it.
  SettingOverrides zero;
  zero.set("time_limit", "0", "--set time_limit");
  CHECK_THROWS_WITH(
      resolve_settings(sc, zero),
      "--set time_limit 0: high-level setting 'time_limit' must be > 0 seconds (.inf = none) (got 0)");
}
