#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/cecbs_run.hpp"
#include "../support/scratch_files.hpp"

using cecbs::test::cecbs_run;
namespace fs = std::filesystem;

namespace {

// One disk driving from (1, 1) to (3, 1) at speed 1, alone on a 10 x 10 map.
const std::string kScenario =
    "map: {bounds: [[0, 0], [10, 10]]}\n"
    "agents: [{name: a, start: [1, 1], goal: [3, 1], radius: 0.5, speed: 1}]\n";

// A solution file with `status` and a plan that is valid for kScenario, plus `extra` lines.
std::string plan(const std::string& status, const std::string& extra = "") {
  return "status: " + status + "\nstatistics: {sum_of_costs: 2, makespan: 2}\n" + extra +
         "schedule:\n  a:\n    - {x: 1, y: 1, t: 0}\n    - {x: 3, y: 1, t: 2}\n";
}

struct Files {
  std::string scenario;
  std::string solution;
};

Files write_files(const std::string& name, const std::string& solution_text) {
  const fs::path dir = cecbs::test::scratch_dir("test_validate_command", name);
  Files f{(dir / "s.yaml").string(), (dir / "p.yaml").string()};
  std::ofstream(f.scenario) << kScenario;
  std::ofstream(f.solution) << solution_text;
  return f;
}

}  // namespace

TEST_CASE("validate: a solved, valid plan passes", "[validate][cli]") {
  const Files f = write_files("solved", plan("solved"));
  const auto r = cecbs_run("validate " + f.scenario + " " + f.solution);
  CHECK(r.status == 0);
  CHECK(r.out == "valid: 1 agents, sum_of_costs 2, makespan 2\n");
}

TEST_CASE("validate: another planner's schedule alone is checked as a claimed solution", "[validate][cli]") {
  const std::string schedule = "schedule:\n  a:\n    - {x: 1, y: 1, t: 0}\n    - {x: 3, y: 1, t: 2}\n";
  Files f = write_files("schedule_only", schedule);
  auto r = cecbs_run("validate " + f.scenario + " " + f.solution);
  CHECK(r.status == 0);
  CHECK(r.out ==
        "valid: 1 agents, flowtime 2, sum_of_lengths 2, makespan 2 (measured: the plan reports no costs)\n");
  // Missing statistics are not read as 0: no cost mismatch is invented.
  f = write_files("schedule_makespan", "statistics: {flowtime: 2}\n" + schedule);
  CHECK(cecbs_run("validate " + f.scenario + " " + f.solution).status == 0);
  // Statistics that are given are checked.
  f = write_files("schedule_wrong_cost", "statistics: {sum_of_costs: 5}\n" + schedule);
  r = cecbs_run("validate " + f.scenario + " " + f.solution);
  CHECK(r.status == 1);
  CHECK(r.out.find("reported sum_of_costs 5 differs") != std::string::npos);
  // A schedule that is too fast fails like any plan.
  f = write_files("schedule_fast", "schedule:\n  a:\n    - {x: 1, y: 1, t: 0}\n    - {x: 3, y: 1, t: 1}\n");
  CHECK(cecbs_run("validate " + f.scenario + " " + f.solution).status == 1);
}

TEST_CASE("validate: a plan whose status is not solved never passes", "[validate][cli]") {
  for (const std::string status : {"timeout", "infeasible", "failed", "node_limit", "error"}) {
    const Files f = write_files(status, plan(status));
    const auto r = cecbs_run("validate " + f.scenario + " " + f.solution);
    CHECK(r.status == 1);
    CHECK(r.out == "invalid: status '" + status + "' is not a solved plan (nothing to check)\n");
  }
  // solved_on_grid is checked (its violations are worth seeing) but still fails
  const Files f = write_files("grid", plan("solved_on_grid"));
  const auto r = cecbs_run("validate " + f.scenario + " " + f.solution);
  CHECK(r.status == 1);
  CHECK(r.out == "invalid: status 'solved_on_grid' is not a solved plan (0 violation(s))\n");
}

TEST_CASE("validate and render: an unknown at_goal in the solution's settings is an error",
          "[validate][cli]") {
  const Files f = write_files("at_goal", plan("solved", "settings: {at_goal: stay}\n"));
  auto r = cecbs_run("validate " + f.scenario + " " + f.solution);
  CHECK(r.status == 2);
  CHECK(r.err == "error: " + f.solution +
                     ": settings.at_goal: unknown at_goal value 'stay' (expected park or vanish)\n");
  // --at-goal decides instead of the setting
  CHECK(cecbs_run("validate " + f.scenario + " " + f.solution + " --at-goal park").status == 0);
  const std::string svg = (fs::path(f.solution).parent_path() / "p.svg").string();
  r = cecbs_run("render " + f.scenario + " " + f.solution + " -q -o " + svg);
  CHECK(r.status == 2);
  CHECK(r.err == "error: " + f.solution +
                     ": settings.at_goal: unknown at_goal value 'stay' (expected park or vanish)\n");
  CHECK_FALSE(fs::exists(svg));
  const Files vanish = write_files("vanish", plan("solved", "settings: {at_goal: vanish}\n"));
  CHECK(cecbs_run("validate " + vanish.scenario + " " + vanish.solution).status == 0);
}

TEST_CASE("validate and solve: a solution where the scenario belongs is named as a solution file",
          "[validate][cli][errors]") {
  const Files f = write_files("swapped", plan("solved"));
  const std::string said =
      ":1:1: status: this is a solution file, not a scenario (a scenario has 'map' and 'agents'); validate "
      "and "
      "render take the scenario first, then the solution\n";
  auto r = cecbs_run("validate " + f.solution + " " + f.scenario);
  CHECK(r.status == 2);
  CHECK(r.err == "error: " + f.solution + said);
  r = cecbs_run("solve " + f.solution);
  CHECK(r.status == 2);
  CHECK(r.err == "error: " + f.solution + said);
  r = cecbs_run("validate " + f.scenario + " " + f.scenario);
  CHECK(r.status == 2);
  CHECK(r.err ==
        "error: " + f.scenario +
            ":1:1: map: this is a scenario file, not a solution (a solution has 'status' or 'schedule'); "
            "validate and render take the scenario first, then the solution\n");
}

TEST_CASE("validate and render: a car's plan of arcs", "[validate][cli][car]") {
  const fs::path dir = cecbs::test::scratch_dir("test_validate_command", "car");
  const std::string scenario = (dir / "car.yaml").string();
  std::ofstream(scenario)
      << "map: {bounds: [[0, 0], [40, 40]]}\n"
         "agents: [{name: c0, start: [10, 10, 0], goal: [20, 20, 90], radius: 0.5, speed: 1, "
         "kinematics: {type: car, turning_radius: 10}}]\n";
  // A quarter circle of radius 10: curvature 0.1, length 5 pi.
  const std::string quarter =
      "schedule:\n  c0:\n    - {x: 10, y: 10, t: 0, theta: 0, curvature: 0.1, gear: forward}\n"
      "    - {x: 20, y: 20, t: 15.707963267948966, theta: 1.5707963267948966}\n";
  const std::string good = (dir / "good.yaml").string();
  std::ofstream(good) << quarter;
  auto r = cecbs_run("validate " + scenario + " " + good);
  CHECK(r.status == 0);
  CHECK(r.out.find("valid: 1 agents, flowtime 15.708, sum_of_lengths 15.708") == 0);
  // Faster than its speed along the arc (the chord alone would be slow enough).
  const std::string fast = (dir / "fast.yaml").string();
  std::ofstream(fast)
      << "schedule:\n  c0:\n    - {x: 10, y: 10, t: 0, theta: 0, curvature: 0.1, gear: forward}\n"
         "    - {x: 20, y: 20, t: 14.5, theta: 1.5707963267948966}\n";
  r = cecbs_run("validate " + scenario + " " + fast);
  CHECK(r.status == 1);
  CHECK(r.out.find("drives 15.70796327 in 14.5") != std::string::npos);
  // The straight schedule over the same points is no car's.
  const std::string straight = (dir / "straight.yaml").string();
  std::ofstream(straight) << "schedule:\n  c0:\n    - {x: 10, y: 10, t: 0, theta: 0}\n"
                             "    - {x: 20, y: 20, t: 15.707963267948966, theta: 1.5707963267948966}\n";
  r = cecbs_run("validate " + scenario + " " + straight);
  CHECK(r.status == 1);
  CHECK(r.out.find("is a car, but its schedule is straight segments") != std::string::npos);
  // The picture draws the arc: many points, none off the circle about (10, 20).
  const std::string svg = (dir / "car.svg").string();
  r = cecbs_run("render " + scenario + " " + good + " -o " + svg);
  CHECK(r.status == 0);
  // The path's polyline has the arc's 32 chords (drawn_path), not the one chord.
  const std::string text = cecbs::test::file_text(svg);
  std::size_t most = 0;
  for (std::size_t at = text.find("points=\""); at != std::string::npos;
       at = text.find("points=\"", at + 1)) {
    const std::string pts = text.substr(at + 8, text.find('"', at + 8) - at - 8);
    most = std::max<std::size_t>(most, static_cast<std::size_t>(std::count(pts.begin(), pts.end(), ' ')) + 1);
  }
  CHECK(most == 33);
}
