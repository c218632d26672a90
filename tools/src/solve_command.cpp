#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <new>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "cecbs/highlevel/auto_solver.hpp"
#include "cecbs/tools/checked_solve.hpp"
#include "cecbs/tools/commands.hpp"
#include "cecbs/tools/html_render.hpp"
#include "cecbs/tools/svg_render.hpp"
#include "cecbs/tools/user_error.hpp"
#include "cecbs/tools/video_render.hpp"
#include "interrupt.hpp"
#include "option_checks.hpp"
#include "output_check.hpp"
#include "scenario_output.hpp"
#include "video_options.hpp"

namespace cecbs::tools {

namespace {
struct SolveOptions {
  std::string scenario;
  std::string output;
  std::string svg;
  std::string html;
  VideoRequest video;
  bool raw = false;
  bool quiet = false;
  SettingOverrides overrides;
};

int exit_code(Status s) {
  return s == Status::Solved ? 0 : (s == Status::InvalidInput ? 2 : 1);
}

// The solution file, or its YAML on stdout for "-o -".
void save_solution(const std::string& path, const Solution& sol) {
  if (path == "-")
    write_text_file(path, solution_to_yaml(sol));
  else
    write_solution(path, sol);
}

void write_invalid_input(const SolveOptions& opt, const std::string& what) {
  std::cerr << "error: " << what << '\n';
  if (opt.output.empty()) return;
  Solution sol;
  sol.status = Status::InvalidInput;
  sol.message = what;
  save_solution(opt.output, sol);
}

void write_pictures(const SolveOptions& opt, const Scenario& sc, const CheckedSolve& run) {
  RenderOptions ropt;
  ropt.show_raw = opt.raw;
  ropt.show_tree = opt.overrides.find("keep_tree") != nullptr;
  if (!opt.svg.empty()) write_svg(opt.svg, sc, &run.result.solution, ropt, &run.result.trees);
  if (!opt.html.empty() && run.result.solution.status != Status::InvalidInput)
    write_html(opt.html, sc, run.result.solution, ropt);
  if (!opt.video.path.empty() && run.result.solution.status != Status::InvalidInput)
    write_video(opt.video.path, sc, run.result.solution, ropt, opt.video.resolved(opt.quiet));
}

void print_summary(const Solution& sol, const HighLevelStats& st) {
  std::cerr << "status: " << to_string(sol.status);
  if (has_plan(sol.status) && sol.sum_of_costs && sol.makespan)
    std::cerr << ", sum_of_costs " << *sol.sum_of_costs << ", makespan " << *sol.makespan;
  std::cerr << ", runtime " << sol.runtime_s << " s";
  if (const std::optional<double> orders = sol.counter("pp_orders"))
    std::cerr << ", priority orders " << *orders;
  else
    std::cerr << ", high-level expanded " << st.expanded;
  std::cerr << ", low-level calls " << st.low_level_calls;
  if (const std::string by = solved_by(sol); !by.empty() && has_plan(sol.status))
    std::cerr << ", by " << (by == "pp" ? "prioritized planning (CE-CBS ran out of its share)" : "CE-CBS");
  std::cerr << '\n';
  if (!sol.cost_curve.empty())
    std::cerr << "anytime: first sum_of_costs " << sol.cost_curve.front().sum_of_costs << " at "
              << sol.cost_curve.front().time_s << " s, best " << sol.cost_curve.back().sum_of_costs << " at "
              << sol.cost_curve.back().time_s << " s, " << sol.counter("lns_improvements").value_or(0)
              << " improvement(s) in " << sol.counter("lns_iterations_done").value_or(0) << " iteration(s)\n";
  if (!sol.message.empty()) std::cerr << "message: " << sol.message << '\n';
}

// The outputs that were given, for check_outputs.
std::vector<NamedPath> outputs(const SolveOptions& opt) {
  std::vector<NamedPath> out;
  if (!opt.output.empty()) out.push_back({"-o", opt.output});
  if (!opt.svg.empty()) out.push_back({"--svg", opt.svg});
  if (!opt.html.empty()) out.push_back({"--html", opt.html});
  if (!opt.video.path.empty()) out.push_back({"--video", opt.video.path});
  return out;
}

int run_solve(SolveOptions& opt) {
  const auto t0 = TerminationCondition::Clock::now();
  try {
    for (const NamedPath& p : outputs(opt))
      if (p.path == "-" && p.what != "-o")
        throw std::invalid_argument(p.what + ": '-' (stdout) is taken only by -o, for the solution");
    if (!opt.video.path.empty()) check_video_output(opt.video.path);
    check_outputs(outputs(opt), {{"the scenario", opt.scenario}});
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: solve: " << e.what() << '\n';  // nothing written: the output may be the input
    return 2;
  }
  Scenario scenario;
  SolverSettings settings;
  // A bad value the planner's or the solver's checks refuse names no file: the scenario's name is added.
  const auto refuse = [&](const std::exception& e, std::string_view stage) {
    const bool bare = dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
    write_invalid_input(opt,
                        bare ? opt.scenario + ": " + e.what() : user_error_message(e, opt.scenario, stage));
    return 2;
  };
  try {
    scenario = load_scenario(opt.scenario);
    settings = resolve_settings(scenario, opt.overrides);
  } catch (const std::exception& e) {
    return refuse(e, "reading");
  }
  CheckedSolve run;
  try {
    run = solve_checked(scenario, settings, TerminationCondition::cancel_flag(install_interrupt_flag()), t0);
  } catch (const std::invalid_argument& e) {  // a scenario beyond what the solver's structures take
    return refuse(e, "solving");
  } catch (const std::bad_alloc& e) {
    return refuse(e, "solving");
  } catch (const std::length_error& e) {
    return refuse(e, "solving");
  }
  if (!opt.output.empty()) save_solution(opt.output, run.result.solution);
  write_pictures(opt, scenario, run);
  if (!opt.quiet) print_summary(run.result.solution, run.result.stats);
  if (!opt.quiet && opt.output.empty())
    std::cerr << "note: the solution was not saved (no -o given): -o FILE.yaml writes it, -o - prints it\n";
  return exit_code(run.result.solution.status);
}
}  // namespace

Command add_solve_command(CLI::App& app) {
  auto opt = std::make_shared<SolveOptions>();
  CLI::App* sub = app.add_subcommand(
      "solve", "Solve a scenario with CE-CBS (or prioritized planning, or the grid CBS baseline)");
  sub->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  sub->add_option("-o,--output", opt->output, "Write the solution YAML here ('-' = stdout)")
      ->check(output_path_check());
  sub->add_option("--svg", opt->svg, "Write a picture of the plan (SVG)")->check(output_path_check());
  sub->add_option("--html", opt->html, "Write an animation of the plan (self-contained HTML)")
      ->check(output_path_check());
  add_video_options(*sub, opt->video);
  sub->add_flag("--raw", opt->raw, "Draw the raw RRT* paths in the SVG");
  sub->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
  add_setting_overrides(*sub, opt->overrides);
  return [sub, opt]() -> int { return sub->parsed() ? run_solve(*opt) : -1; };
}

}  // namespace cecbs::tools
