#pragma once
// cecbs as a library: the one header a program needs to plan with CE-CBS.
// With the installed package: find_package(cecbs REQUIRED) and
// target_link_libraries(app PRIVATE cecbs::cecbs) (README.md, "Use as a C++ library").
//
// What it gives, and where each part is documented:
//  - a problem built in code (core/scenario.hpp): Scenario{map, agents}; Map{bounds,
//    obstacles} of axis-aligned Rects; Agent{name, start, goal, body, speed, heading,
//    theta} with body = Body::disk(radius), Body::box(length, width) or a custom convex
//    robot Body::polygon({vertices, counter-clockwise, body frame}) (core/body.hpp),
//    heading = HeadingMode::Tangent (turns with its path) or Fixed at theta
//    (core/agent.hpp; the guarantee per shape: README "Robot shapes").
//    check_scenario / find_scenario_problems
//    (formats/scenario_io.hpp) say what is wrong with it; load_scenario and
//    scenario_to_yaml read and write the YAML form.
//  - solving (highlevel/solve.hpp): solve(scenario, SolverSettings,
//    TerminationCondition) -> SolveResult with the algorithm SolverSettings::algorithm
//    names: "auto" (the default: CE-CBS, then prioritized planning when CE-CBS runs
//    out of time or nodes, highlevel/auto_solver.hpp), "cecbs" (CE-CBS alone,
//    highlevel/cecbs_solver.hpp), "pp" (prioritized planning, highlevel/pp_solver.hpp:
//    far faster for many agents, with no bound on cost) or "grid-cbs" (the discrete
//    baseline, highlevel/grid_cbs.hpp); solve_auto, solve_cecbs, solve_pp and
//    solve_grid_cbs are solve with that name. The settings are plain
//    structs with defaults (highlevel/solver_settings.hpp), or settings_from_scenario for
//    a `planner:` block (highlevel/settings_registry.hpp, which lists every setting). The
//    stop condition (core/termination.hpp) is a time limit, a cancel flag, a predicate, or
//    any_of them.
//  - the plan (core/solution.hpp): Solution::status, and when Solved one AgentPlan per
//    agent, in scenario order, whose Trajectory (core/trajectory.hpp) gives
//    position_at(t) and heading_at(t) [rad] for any t >= 0 (before its start at the
//    start, after its end parked at the goal). write_solution / read_solution (formats/solution_io.hpp).
//  - the yardstick (free_space/lower_bound.hpp): objective_bound(scenario,
//    lower_bound(scenario), objective_of(settings.low.waiting)), which no valid
//    plan's sum_of_costs is below (the shortest paths' lengths, or with waits
//    allowed their driving times).
//  - the independent check (collision/plan_validator.hpp): validate_plan(scenario,
//    solution, settings.high.at_goal) re-checks a plan exactly, whoever made it;
//    the continuous algorithms' plans are meant to pass it, and a program should still check.
//  - logging (core/logger.hpp): the library never prints; warnings and errors go to
//    stderr unless set_log_sink / set_log_level say otherwise.
//  - files, as `cecbs solve` writes them: the solution YAML with
//    write_solution(path, solution) (formats/solution_io.hpp; read_solution reads it
//    back, and that of another planner); a picture and an animation with
//    cecbs::tools::write_svg(path, scenario, &solution, RenderOptions{}) and
//    cecbs::tools::write_html(path, scenario, solution, RenderOptions{})
//    (<cecbs/tools/svg_render.hpp>, <cecbs/tools/html_render.hpp>: the tools module,
//    which cecbs::cecbs links too; this header does not include it, as highlevel
//    never includes a higher module). Each writes atomically and throws naming the path.
//
// Sketch (tools/examples/consumer/main.cpp is a complete program):
//   cecbs::Scenario s;
//   s.map.bounds = {cecbs::Vec2(0, 0), cecbs::Vec2(100, 100)};
//   s.agents.push_back({.name = "a", .start = {10, 50}, .goal = {90, 50},
//                       .body = cecbs::Body::disk(4), .speed = 1});
//   cecbs::SolverSettings settings;
//   const cecbs::SolveResult r =
//       cecbs::solve_cecbs(s, settings, cecbs::TerminationCondition::time_limit(10));
//   if (r.solution.status == cecbs::Status::Solved &&
//       cecbs::validate_plan(s, r.solution, settings.high.at_goal).valid())
//     use(r.solution.agents[0].trajectory.position_at(12.5));
//   cecbs::write_solution("plan.yaml", r.solution);
//   cecbs::tools::write_svg("plan.svg", s, &r.solution, cecbs::tools::RenderOptions{});
//   cecbs::tools::write_html("plan.html", s, r.solution, cecbs::tools::RenderOptions{});

#include "cecbs/collision/conflict.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/body.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/core/geometry.hpp"
#include "cecbs/core/logger.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/core/status.hpp"
#include "cecbs/core/termination.hpp"
#include "cecbs/core/trajectory.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/highlevel/auto_solver.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"
#include "cecbs/highlevel/grid_cbs.hpp"
#include "cecbs/highlevel/pp_solver.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "cecbs/highlevel/solve.hpp"
