#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>

#include <sys/wait.h>
#include <unistd.h>

#include "../support/cecbs_run.hpp"
#include "../support/same_plans.hpp"
#include "../support/scratch_files.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "cecbs/tools/checked_solve.hpp"

using namespace cecbs;
using namespace cecbs::tools;

namespace {
const std::string kSrc = CECBS_SOURCE_DIR;

CheckedSolve solve_file(const std::string& path, std::uint64_t seed, double time_limit = 60.0) {
  const Scenario sc = load_scenario(path);
  SettingOverrides o;
  o.set("seed", std::to_string(seed));
  o.set("time_limit", std::to_string(time_limit));
  return solve_checked(sc, resolve_settings(sc, o), TerminationCondition());
}

int run_cli(const std::string& args) {
  const std::string cmd = std::string(CECBS_BINARY_DIR) + "/bin/cecbs " + args + " > /dev/null 2>&1";
  const int rc = std::system(cmd.c_str());
  return WIFEXITED(rc) ? WEXITSTATUS(rc) : -1;
}
}  // namespace

TEST_CASE("bundled scenarios are solved for 10 seeds, every plan valid", "[solve][slow]") {
  for (const char* name : {"swap_gap", "star3", "room4x4_2", "room4x4_3", "room4x4_4", "room4x4_obstacle_2",
                           "room4x4_obstacle_3", "corridor", "boxes_crossing", "pillars"}) {
    const std::string path = kSrc + "/data/" + name + ".yaml";
    const Scenario sc = load_scenario(path);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      INFO(name << " seed " << seed);
      const CheckedSolve run = solve_file(path, seed);
      REQUIRE(run.result.solution.status == Status::Solved);
      CHECK(run.violations.empty());
      // Re-check independently of solve_checked.
      CHECK(validate_plan(sc, run.result.solution).valid());
      // No plan goes below the lower bound.
      const double bound = run.result.solution.counter("lower_bound").value_or(-1.0);
      REQUIRE(bound > 0.0);
      CHECK(run.result.solution.sum_of_costs >= bound * (1.0 - 1e-9));
    }
  }
}

// How long these take is measured by bench_tools_time_limit, not asserted here.
TEST_CASE("an unreachable goal is infeasible, found before the search", "[solve]") {
  const CheckedSolve run = solve_file(kSrc + "/test/data/scenarios/unreachable.yaml", 1);
  CHECK(run.result.solution.status == Status::Infeasible);
  CHECK(run.result.solution.message.find("a0") != std::string::npos);
  CHECK(run.result.stats.expanded == 0);
}

TEST_CASE("a hard scenario with a time limit ends with status timeout", "[solve]") {
  const CheckedSolve run = solve_file(kSrc + "/test/data/scenarios/hard_room.yaml", 1, 2.0);
  CHECK(run.result.solution.status == Status::Timeout);
}

TEST_CASE("the time limit counts from before the scenario is read", "[solve]") {
  // A limit that is used up by reading the file: the solve stops before the
  // search, with status timeout, and writes that status.
  const std::filesystem::path dir = test::scratch_dir("test_solve", "limit_covers_loading");
  const std::string out = (dir / "p.yaml").string();
  const std::string scenario = kSrc + "/data/star3.yaml";
  CHECK(run_cli("solve " + scenario + " --time-limit 1e-9 -o " + out) == 1);
  const Solution sol = read_solution(out);
  CHECK(sol.status == Status::Timeout);
  CHECK(sol.message == "stopped (timeout) while checking that the goals are reachable, before the search");
  CHECK(sol.agents.empty());
  CHECK_FALSE(sol.counter("lower_bound").has_value());  // left out once the time is up
}

TEST_CASE("the same seed gives the same plan", "[solve]") {
  const std::string path = kSrc + "/data/swap_gap.yaml";
  const Solution a = solve_file(path, 7).result.solution;
  const Solution b = solve_file(path, 7).result.solution;
  REQUIRE(a.status == Status::Solved);
  REQUIRE(a.agents.size() == b.agents.size());
  for (std::size_t k = 0; k < a.agents.size(); ++k) {
    const auto& pa = a.agents[k].trajectory.points();
    const auto& pb = b.agents[k].trajectory.points();
    REQUIRE(pa.size() == pb.size());
    for (std::size_t i = 0; i < pa.size(); ++i) {
      CHECK(pa[i].p == pb[i].p);
      CHECK(pa[i].t == pb[i].t);
    }
  }
  CHECK(a.sum_of_costs == b.sum_of_costs);
}

TEST_CASE("cecbs solve: exit status 0 solved, 1 not solved, 2 invalid input - the status is written",
          "[solve][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("cecbs_test_solve_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string out = (dir / "sol.yaml").string();
  CHECK(run_cli("solve " + kSrc + "/data/swap_gap.yaml -o " + out + " --svg " + (dir / "p.svg").string() +
                " --html " + (dir / "p.html").string()) == 0);
  CHECK(read_solution(out).status == Status::Solved);
  CHECK(fs::exists(dir / "p.svg"));
  CHECK(fs::exists(dir / "p.html"));
  CHECK(run_cli("validate " + kSrc + "/data/swap_gap.yaml " + out) == 0);
  CHECK(run_cli("solve " + kSrc + "/test/data/scenarios/unreachable.yaml -o " + out) == 1);
  CHECK(read_solution(out).status == Status::Infeasible);
  CHECK(run_cli("solve " + kSrc + "/test/data/scenarios/typo_speed.yaml -o " + out) == 2);
  CHECK(read_solution(out).status == Status::InvalidInput);
  CHECK(run_cli("solve " + kSrc + "/data/swap_gap.yaml --eta-max 100 --eta-min 200") == 2);
  CHECK(run_cli("solve /nonexistent.yaml") == 2);
  fs::remove_all(dir);
}

TEST_CASE("cecbs solve with box robots: headings in the schedule, real shapes drawn, valid",
          "[solve][cli][shapes]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("cecbs_test_solve_shapes_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string scenario = kSrc + "/data/boxes_crossing.yaml";
  const std::string out = (dir / "sol.yaml").string();
  CHECK(run_cli("solve " + scenario + " -o " + out + " --svg " + (dir / "p.svg").string() + " --html " +
                (dir / "p.html").string()) == 0);
  const Solution sol = read_solution(out);
  REQUIRE(sol.status == Status::Solved);
  REQUIRE(sol.agents.size() == 3);
  for (const AgentPlan& p : sol.agents) {
    CHECK(p.has_heading);
    // The boxes point where they drive: the first heading is the first chord's direction.
    const Vec2 d = p.trajectory[1].p - p.trajectory[0].p;
    CHECK(std::abs(std::remainder(std::atan2(d.y(), d.x()) - p.trajectory[0].theta, 2.0 * std::numbers::pi)) <
          0.1);
  }
  CHECK(run_cli("validate " + scenario + " " + out) == 0);
  std::ifstream svg(dir / "p.svg");
  const std::string picture((std::istreambuf_iterator<char>(svg)), std::istreambuf_iterator<char>());
  CHECK(picture.find("<polygon class=\"start-body\"") != std::string::npos);
  CHECK(picture.find("<polygon class=\"pose\"") != std::string::npos);
  fs::remove_all(dir);
}

using cecbs::test::same_plans;

// Scenes where an agent must yield (data/waiting): a one-lane corridor swap, a
// T junction, a door, a rotation through a one-lane ring. With waits every
// seed gives a valid plan in which somebody waits (or, in the ring, follows).
TEST_CASE("one-lane scenes are solved with waits on 10 seeds, every plan valid", "[solve][waiting][slow]") {
  for (const char* name : {"corridor_swap", "t_junction", "door_crossing", "ring_rotation"}) {
    const std::string path = kSrc + "/data/waiting/" + name + ".yaml";
    const Scenario sc = load_scenario(path);
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
      INFO(name << " seed " << seed);
      // A bound, not a speed claim (that is measured in data/experiments section 7):
      // ring_rotation seed 5 takes ~6 s in a Release build, several times that
      // under the sanitizers.
      const CheckedSolve run = solve_file(path, seed, 300.0);
      const Solution& sol = run.result.solution;
      REQUIRE(sol.status == Status::Solved);
      CHECK(run.violations.empty());
      CHECK(validate_plan(sc, sol).valid());
      REQUIRE(sol.flowtime);
      CHECK(sol.sum_of_costs == *sol.flowtime);
      CHECK(sol.sum_of_costs >= sol.counter("lower_bound").value_or(-1.0) * (1.0 - 1e-9));
    }
  }
}

TEST_CASE("the corridor swap needs waits: with waiting never no branch succeeds", "[solve][waiting]") {
  const std::string path = kSrc + "/data/waiting/corridor_swap.yaml";
  const Scenario sc = load_scenario(path);
  SettingOverrides o;
  o.set("seed", "1");
  o.set("time_limit", "30");
  o.set("waiting", "never");
  const CheckedSolve run = solve_checked(sc, resolve_settings(sc, o), TerminationCondition());
  CHECK(run.result.solution.status != Status::Solved);
}

TEST_CASE("with waits the same seed gives the same plan on 1 and 2 threads",
          "[solve][waiting][determinism]") {
  const std::string path = kSrc + "/data/waiting/corridor_swap.yaml";
  const Scenario sc = load_scenario(path);
  SettingOverrides o;
  o.set("seed", "3");
  o.set("threads", "1");
  const Solution one = solve_checked(sc, resolve_settings(sc, o), TerminationCondition()).result.solution;
  o.set("threads", "2");
  const Solution two = solve_checked(sc, resolve_settings(sc, o), TerminationCondition()).result.solution;
  REQUIRE(one.status == Status::Solved);
  CHECK(*one.total_wait > 0.0);
  CHECK(same_plans(one, two));
  CHECK(one.sum_of_costs == two.sum_of_costs);
}

namespace {
std::filesystem::path scratch_dir(const std::string& name) {
  return test::scratch_dir("test_solve", name);
}
}  // namespace

TEST_CASE("cecbs solve refuses an output that is its scenario and writes nothing", "[solve][cli][errors]") {
  namespace fs = std::filesystem;
  const fs::path dir = scratch_dir("self");
  // A scenario with a typo: were it overwritten, it would become an invalid_input solution.
  const std::string scenario = (dir / "s.yaml").string();
  fs::copy_file(kSrc + "/test/data/scenarios/typo_speed.yaml", scenario);
  const std::string original = test::file_text(scenario);
  fs::create_hard_link(scenario, dir / "hard.yaml");
  for (const std::string option : {"-o", "--svg", "--html"}) {
    for (const std::string& out : {scenario, (dir / "hard.yaml").string()}) {
      const test::CommandRun r = test::cecbs_run("solve " + scenario + " " + option + " " + out);
      CHECK(r.status == 2);
      CHECK(r.err == "error: solve: " + option + " '" + out + "' is the same file as the scenario '" +
                         scenario + "': refusing to overwrite an input\n");
      CHECK(test::file_text(scenario) == original);
    }
  }
  const test::CommandRun twice = test::cecbs_run("solve " + scenario + " --svg " + (dir / "p").string() +
                                                 " --html " + (dir / "p").string());
  CHECK(twice.status == 2);
  CHECK(twice.err == "error: solve: --html '" + (dir / "p").string() + "' and --svg '" +
                         (dir / "p").string() + "' are the same file: give each output its own\n");
  CHECK(test::entries(dir) == 2);
}

TEST_CASE("cecbs solve checks its outputs before it reads the scenario or searches", "[solve][cli][errors]") {
  namespace fs = std::filesystem;
  const fs::path dir = scratch_dir("outputs");
  // The scenario has a typo too: the output's error comes first, so nothing was read or searched.
  const std::string typo = kSrc + "/test/data/scenarios/typo_speed.yaml";
  const std::string missing = (dir / "missing" / "sol.yaml").string();
  test::CommandRun r = test::cecbs_run("solve " + typo + " -o " + missing);
  CHECK(r.status == 2);
  CHECK(r.err == "error: solve: -o: cannot write '" + missing + "': its folder '" +
                     (dir / "missing").string() + "' does not exist\n");
  r = test::cecbs_run("solve " + typo + " --html " + dir.string());
  CHECK(r.status == 2);
  CHECK(r.err == "error: solve: --html: cannot write '" + dir.string() + "': it is a directory\n");
  CHECK(fs::is_empty(dir));
  // The empty path is an error for every output, not "write nothing".
  for (const std::string option : {"-o", "--svg", "--html"}) {
    r = test::cecbs_run("solve " + kSrc + "/data/swap_gap.yaml " + option + " ''");
    CHECK(r.status == 2);
    CHECK(r.err == std::string(option == "-o" ? "--output" : option) + ": the path is empty");
  }
}

TEST_CASE("cecbs solve: unsigned options refuse negative and too large values", "[solve][cli][errors]") {
  const std::string scenario = kSrc + "/data/swap_gap.yaml";
  for (const std::string option : {"--seed", "--node-limit", "--eta-max", "--eta-min"}) {
    test::CommandRun r = test::cecbs_run("solve " + scenario + " " + option + " -1");
    CHECK(r.status == 2);
    CHECK(r.err == option + ": expected a non-negative integer, got '-1'");
    r = test::cecbs_run("solve " + scenario + " " + option + " 18446744073709551616");
    CHECK(r.status == 2);
    CHECK(r.err == option +
                       ": expected a non-negative integer of at most 18446744073709551615, got "
                       "'18446744073709551616'");
  }
}

TEST_CASE("cecbs solve writes into devices and through links, never replacing them", "[solve][cli]") {
  namespace fs = std::filesystem;
  const fs::path dir = scratch_dir("special");
  const std::string scenario = kSrc + "/data/swap_gap.yaml";
  fs::create_directories(dir / "real");
  { std::ofstream(dir / "real" / "sol.yaml") << "old\n"; }
  fs::create_symlink(fs::path("real") / "sol.yaml", dir / "sol.yaml");
  test::CommandRun r = test::cecbs_run("solve " + scenario + " -q -o " + (dir / "sol.yaml").string() +
                                       " --svg /dev/null --html /dev/null");
  CHECK(r.status == 0);
  CHECK(fs::is_character_file("/dev/null"));
  CHECK(fs::is_symlink(dir / "sol.yaml"));
  CHECK(read_solution((dir / "real" / "sol.yaml").string()).status == Status::Solved);
  CHECK(test::entries(dir / "real") == 1);
}

TEST_CASE("a scenario the solver refuses is written as invalid_input, naming the file", "[solve][errors]") {
  // star3 is 540 wide: a grid of cell 1e-3 would have 2.9e11 cells.
  const std::filesystem::path dir = test::scratch_dir("test_solve", "solver_refuses");
  const std::string out = (dir / "p.yaml").string();
  const std::string scenario = kSrc + "/data/star3.yaml";
  CHECK(run_cli("solve " + scenario + " --algorithm grid-cbs --cell 1e-3 -o " + out) == 2);
  const Solution sol = read_solution(out);
  CHECK(sol.status == Status::InvalidInput);
  CHECK(sol.message.rfind(scenario + ": grid: cell 0.001 gives ", 0) == 0);
  CHECK(sol.message.find("; use a larger cell") != std::string::npos);
}

TEST_CASE("cecbs solve --algorithm pp: a valid plan, its settings say pp, the validator agrees",
          "[solve][cli][pp]") {
  const std::filesystem::path dir = cecbs::test::scratch_dir("test_solve", "pp");
  const std::string scenario = kSrc + "/data/star3.yaml";
  const std::string out = (dir / "sol.yaml").string();
  CHECK(run_cli("solve " + scenario + " --algorithm pp --seed 2 -o " + out) == 0);
  const Solution sol = read_solution(out);
  REQUIRE(sol.status == Status::Solved);
  REQUIRE(!sol.settings.empty());
  CHECK(sol.settings.front() == std::pair<std::string, std::string>{"algorithm", "pp"});
  CHECK(sol.counter("pp_orders").value_or(0) >= 1);
  CHECK(sol.counter("lower_bound").value_or(0) > 0);
  CHECK(validate_plan(load_scenario(scenario), sol).valid());
  CHECK(run_cli("validate " + scenario + " " + out) == 0);
  // grid CBS's options mean nothing to pp.
  CHECK(run_cli("solve " + scenario + " --algorithm pp --cell 2") == 2);
}

TEST_CASE("cecbs solve --anytime: the curve and the lower bound are written and read back",
          "[solve][cli][lns]") {
  const std::string algorithm = GENERATE(as<std::string>{}, "pp", "cecbs");
  INFO("--algorithm " << algorithm);
  const std::filesystem::path dir = cecbs::test::scratch_dir("test_solve", "anytime_" + algorithm);
  const std::string scenario = kSrc + "/data/star3.yaml";
  const std::string out = (dir / "sol.yaml").string();
  const auto r = cecbs::test::cecbs_run("solve " + scenario + " --algorithm " + algorithm +
                                        " --anytime --lns-iterations 5 "
                                        "--lns-neighbourhood 2 --seed 3 -o " +
                                        out);
  REQUIRE(r.status == 0);
  CHECK_THAT(r.err, Catch::Contains("anytime: first sum_of_costs"));
  const Solution sol = read_solution(out);
  REQUIRE(sol.status == Status::Solved);
  REQUIRE(!sol.cost_curve.empty());
  CHECK(sol.cost_curve.back().sum_of_costs == Approx(sol.sum_of_costs.value()));
  CHECK(sol.counter("lns_iterations_done").value_or(0) == 5);
  CHECK(sol.counter("lower_bound").value_or(0) > 0);
  CHECK(sol.counter("first_sum_of_costs").value_or(0) >= sol.sum_of_costs);
  CHECK(validate_plan(load_scenario(scenario), sol).valid());
}

TEST_CASE("cecbs solve --anytime is refused without a limit and with grid-cbs", "[solve][cli][lns]") {
  const std::filesystem::path dir = cecbs::test::scratch_dir("test_solve", "anytime_refused");
  const std::string scenario = (dir / "unlimited.yaml").string();
  {
    std::ofstream f(scenario);
    f << "map: {bounds: [[0, 0], [100, 100]]}\n"
         "agents: [{name: a0, start: [10, 10], goal: [90, 90], radius: 5, speed: 1}]\n"
         "planner: {time_limit: .inf}\n";
  }
  auto r = cecbs::test::cecbs_run("solve " + scenario + " --algorithm pp --anytime");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("anytime needs a finite time_limit or lns_iterations > 0"));
  CHECK(cecbs::test::cecbs_run("solve " + scenario + " --algorithm pp --anytime --lns-iterations 2").status ==
        0);
  CHECK(cecbs::test::cecbs_run("solve " + scenario + " --algorithm pp --anytime --time-limit 1").status == 0);
  CHECK(cecbs::test::cecbs_run("solve " + scenario + " --anytime --lns-iterations 2").status == 0);
  r = cecbs::test::cecbs_run("solve " + scenario + " --algorithm grid-cbs --anytime --lns-iterations 2");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--anytime applies only to --algorithm auto, cecbs and pp"));
  // In the planner block, where a scenario may be shared between algorithms, grid CBS refuses it too.
  {
    std::ofstream f(scenario);
    f << "map: {bounds: [[0, 0], [100, 100]]}\n"
         "agents: [{name: a0, start: [10, 10], goal: [90, 90], radius: 5, speed: 1}]\n"
         "planner: {anytime: true, lns_iterations: 2}\n";
  }
  r = cecbs::test::cecbs_run("solve " + scenario + " --algorithm grid-cbs");
  CHECK(r.status == 2);
  CHECK_THAT(r.err,
             Catch::Contains("--anytime (planner.anytime) applies only to --algorithm auto, cecbs and pp"));
}

TEST_CASE("cecbs solve --polish false: the tree's plan as found; refused with grid-cbs",
          "[solve][cli][polish]") {
  const std::filesystem::path dir = cecbs::test::scratch_dir("test_solve", "polish");
  const std::string scenario = kSrc + "/data/room4x4_4.yaml";
  const std::string polished = (dir / "polished.yaml").string();
  const std::string plain = (dir / "plain.yaml").string();
  REQUIRE(cecbs::test::cecbs_run("solve " + scenario + " --seed 2 -q -o " + polished).status == 0);
  REQUIRE(cecbs::test::cecbs_run("solve " + scenario + " --seed 2 --polish false -q -o " + plain).status ==
          0);
  const Solution a = read_solution(polished);
  const Solution b = read_solution(plain);
  REQUIRE(a.status == Status::Solved);
  REQUIRE(b.status == Status::Solved);
  CHECK(validate_plan(load_scenario(scenario), a).valid());
  CHECK(validate_plan(load_scenario(scenario), b).valid());
  CHECK(a.counter("polish_replans").value_or(0) >= 1);
  CHECK_FALSE(b.counter("polish_replans"));
  CHECK(a.counter("first_sum_of_costs").value_or(0) == Approx(b.sum_of_costs.value()).epsilon(1e-12));
  CHECK(a.sum_of_costs.value() < b.sum_of_costs.value());
  // The setting is written with the plan, and read back from a planner block.
  CHECK(std::find(b.settings.begin(), b.settings.end(),
                  std::pair<std::string, std::string>{"polish", "false"}) != b.settings.end());
  auto r = cecbs::test::cecbs_run("solve " + scenario + " --algorithm grid-cbs --polish false");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--polish applies only to --algorithm auto, cecbs and pp"));
  r = cecbs::test::cecbs_run("solve " + scenario + " --polish yes");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--polish"));
  // pp polishes only when asked.
  REQUIRE(cecbs::test::cecbs_run("solve " + scenario + " --algorithm pp -q -o " + plain).status == 0);
  CHECK_FALSE(read_solution(plain).counter("polish_replans"));
  REQUIRE(
      cecbs::test::cecbs_run("solve " + scenario + " --algorithm pp --polish true -q -o " + plain).status ==
      0);
  CHECK(read_solution(plain).counter("polish_replans").value_or(0) >= 1);
}

TEST_CASE("cecbs solve: planner time_limit 1e308 means no limit, not an immediate timeout", "[solve][cli]") {
  const std::filesystem::path dir = cecbs::test::scratch_dir("test_solve", "huge_limit");
  const std::string scenario = (dir / "huge.yaml").string();
  {
    std::ofstream f(scenario);
    f << "map: {bounds: [[0, 0], [100, 100]]}\n"
         "agents: [{name: a0, start: [10, 10], goal: [90, 90], radius: 5, speed: 1}]\n"
         "planner: {time_limit: 1e308}\n";
  }
  const std::string out = (dir / "plan.yaml").string();
  const auto r = cecbs::test::cecbs_run("solve " + scenario + " -q -o " + out);
  CHECK(r.status == 0);
  CHECK(read_solution(out).status == Status::Solved);
  CHECK(cecbs::test::cecbs_run("solve " + scenario + " -q --time-limit 1e300 -o " + out).status == 0);
}

TEST_CASE("cecbs solve -o - prints the solution; without -o it says that nothing was saved", "[solve][cli]") {
  const std::string scenario = kSrc + "/data/swap_gap.yaml";
  auto r = cecbs::test::cecbs_run("solve " + scenario + " --seed 1 -o -");
  REQUIRE(r.status == 0);
  const Solution printed = parse_solution(r.out, "stdout");
  CHECK(printed.status == Status::Solved);
  CHECK(validate_plan(load_scenario(scenario), printed).valid());
  CHECK_THAT(r.err, Catch::Contains("status: solved"));  // the summary stays on stderr
  CHECK_THAT(r.err, !Catch::Contains("not saved"));

  r = cecbs::test::cecbs_run("solve " + scenario + " --seed 1");
  CHECK(r.status == 0);
  CHECK(r.out.empty());
  CHECK_THAT(r.err,
             Catch::Contains(
                 "note: the solution was not saved (no -o given): -o FILE.yaml writes it, -o - prints it"));
  r = cecbs::test::cecbs_run("solve " + scenario + " --seed 1 -q");
  CHECK(r.err.empty());

  // Bad input with -o - prints the invalid_input solution.
  r = cecbs::test::cecbs_run("solve " + kSrc + "/data/no_such_scenario.yaml -o -");
  CHECK(r.status == 2);
  CHECK(parse_solution(r.out, "stdout").status == Status::InvalidInput);

  // Only -o takes stdout.
  r = cecbs::test::cecbs_run("solve " + scenario + " --svg -");
  CHECK(r.status == 2);
  CHECK_THAT(r.err, Catch::Contains("--svg: '-' (stdout) is taken only by -o, for the solution"));
}
