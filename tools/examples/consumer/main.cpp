// Uses cecbs from code, with no YAML: two disk robots and one custom convex
// robot (a pentagon with a pointed nose, turning with its path) cross a
// 100 x 100 room around a square pillar. Solves under a time limit, prints
// where each robot is (and where the pentagon points) at a few times, and
// re-checks the plan, real shapes included, with the independent validator.
// Then writes what the command-line program writes: the solution YAML (read
// back and validated again), a picture (SVG) and an animation (HTML), into the
// folder given as the first argument (default: the current folder).
// Exit status: 0 solved and valid, 1 not solved or not valid, 2 an error.
//
//   100 +------------------------+
//       |           b1         c1|     a: (10, 50) -> (90, 50), r = 4, v = 1
//       |                        |     b: (50, 10) -> (50, 90), r = 3, v = 1.5
//       |        +------+        |     c: (12, 12) -> (88, 88), r = 5, v = 1
//       | a0     |pillar|     a1 |     pillar: [40, 60] x [40, 60]
//       |        +------+        |
//       |                        |
//       |c0         b0           |
//     0 +------------------------+
//       0                       100
//   c is the pentagon (6, 0), (2, 4), (-4, 4), (-4, -4), (2, -4) in its own frame
//   (x forward), counter-clockwise around its reference point.
#include <cecbs/cecbs.hpp>
#include <cecbs/tools/html_render.hpp>
#include <cecbs/tools/svg_render.hpp>
#include <exception>
#include <iostream>
#include <numbers>
#include <string>

namespace {

// Body::polygon throws, naming the vertex, for a clockwise, non-convex or
// self-intersecting outline, or one that leaves the reference point outside.
cecbs::Body pentagon_robot() {
  return cecbs::Body::polygon({{6, 0}, {2, 4}, {-4, 4}, {-4, -4}, {2, -4}});
}

cecbs::Scenario crossing_scenario() {
  using cecbs::Vec2;
  cecbs::Scenario scenario;
  scenario.map.bounds = {Vec2(0, 0), Vec2(100, 100)};
  scenario.map.obstacles = {{Vec2(40, 40), Vec2(60, 60)}};
  scenario.agents = {
      {.name = "a", .start = {10, 50}, .goal = {90, 50}, .body = cecbs::Body::disk(4), .speed = 1.0},
      {.name = "b", .start = {50, 10}, .goal = {50, 90}, .body = cecbs::Body::disk(3), .speed = 1.5},
      {.name = "c",
       .start = {12, 12},
       .goal = {88, 88},
       .body = pentagon_robot(),
       .speed = 1.0,
       .heading = cecbs::HeadingMode::Tangent},
  };
  return scenario;
}

// plan.yaml, plan.svg and plan.html in `dir`; 0 when the plan read back from
// plan.yaml is still valid.
int write_files(const std::string& dir, const cecbs::Scenario& scenario, const cecbs::Solution& plan,
                cecbs::AtGoal at_goal) {
  cecbs::write_solution(dir + "/plan.yaml", plan);  // formats/solution_io.hpp
  cecbs::tools::RenderOptions pictures;             // tools/svg_render.hpp: size, raw paths, ...
  cecbs::tools::write_svg(dir + "/plan.svg", scenario, &plan, pictures);
  cecbs::tools::write_html(dir + "/plan.html", scenario, plan, pictures);  // tools/html_render.hpp
  const cecbs::Solution back = cecbs::read_solution(dir + "/plan.yaml");
  const bool valid = cecbs::validate_plan(scenario, back, at_goal).valid();
  std::cout << "wrote " << dir << "/plan.yaml (read back: " << (valid ? "valid" : "NOT VALID") << "), " << dir
            << "/plan.svg, " << dir << "/plan.html\n";
  return valid ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const cecbs::Scenario scenario = crossing_scenario();
    cecbs::check_scenario(scenario);  // throws, naming each problem, if the problem is malformed

    cecbs::SolverSettings settings;  // every module's defaults
    settings.high.seed = 7;          // same seed, same plan
    const auto stop = cecbs::TerminationCondition::time_limit(30.0);
    const cecbs::SolveResult result = cecbs::solve_cecbs(scenario, settings, stop);
    const cecbs::Solution& plan = result.solution;
    std::cout << "status: " << cecbs::to_string(plan.status) << '\n';
    if (plan.status != cecbs::Status::Solved) {
      std::cout << "not solved: " << plan.message << '\n';
      return 1;
    }

    // The bound in the plan's objective (with waits allowed, the default: the
    // shortest paths' driving times); no valid plan is below it.
    const double bound = cecbs::objective_bound(scenario, cecbs::lower_bound(scenario),
                                                cecbs::objective_of(settings.low.waiting));
    // A solved plan always carries its costs (they are empty only without a plan).
    const double sum_of_costs = plan.sum_of_costs.value();
    const double makespan = plan.makespan.value();
    std::cout << "sum of costs " << sum_of_costs << ", lower bound " << bound << ", makespan " << makespan
              << ", total wait " << plan.total_wait.value_or(0.0) << ", high-level nodes "
              << result.stats.expanded << '\n';
    if (sum_of_costs < bound * (1.0 - 1e-9)) {
      std::cout << "sum of costs below the lower bound\n";
      return 1;
    }
    for (const double frac : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double t = frac * makespan;
      std::cout << "t = " << t << ':';
      for (const cecbs::AgentPlan& agent : plan.agents) {
        const cecbs::Vec2 p = agent.trajectory.position_at(t);
        std::cout << "  " << agent.name << " (" << p.x() << ", " << p.y() << ')';
        // Headings (radians, unwrapped) matter for bodies that are not disks.
        const cecbs::Agent& robot =
            scenario.agents[static_cast<std::size_t>(scenario.find_agent(agent.name))];
        if (robot.has_heading())
          std::cout << " heading " << agent.trajectory.heading_at(t) * 180.0 / std::numbers::pi << " deg";
      }
      std::cout << '\n';
    }

    const cecbs::ValidationReport report = cecbs::validate_plan(scenario, plan, settings.high.at_goal);
    for (const cecbs::Violation& v : report.violations) std::cout << "violation: " << v.message << '\n';
    std::cout << (report.valid() ? "valid" : "NOT VALID") << '\n';
    if (!report.valid()) return 1;
    return write_files(argc > 1 ? argv[1] : ".", scenario, plan, settings.high.at_goal);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
}
