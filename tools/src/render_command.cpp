// `cecbs render SCENARIO [SOLUTION] -o FILE.svg [--html FILE.html] [--video FILE]
// [--curve FILE.svg]`: pictures of a scenario and, when a solution is given, of
// its plan (svg_render.hpp, html_render.hpp, video_render.hpp) and of an
// anytime solve's improvement curve (curve_svg.hpp). Exit status: 0 written, 2 unreadable input, bad
// options or an output that cannot be written.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cctype>
#include <cstdint>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "cecbs/tools/commands.hpp"
#include "cecbs/tools/curve_svg.hpp"
#include "cecbs/tools/html_render.hpp"
#include "cecbs/tools/svg_render.hpp"
#include "cecbs/tools/video_render.hpp"
#include "option_checks.hpp"
#include "output_check.hpp"
#include "scenario_output.hpp"
#include "video_options.hpp"

namespace cecbs::tools {

namespace {
struct RenderCommandOptions {
  std::string scenario;
  std::string solution;  // "" = the scenario alone
  std::string svg;
  std::string html;
  std::string curve;    // --curve: the improvement curve's SVG
  std::string at_goal;  // "" = from the solution's settings, else park | vanish
  RenderOptions render;
  std::string title;  // --title, when given ("" = no title)
  const CLI::Option* title_option = nullptr;
  bool no_status = false;
  VideoRequest video;
  bool quiet = false;
};

// Whether the path ends with the extension, in any case (".SVG" too).
bool has_extension(const std::string& path, const std::string& ext) {
  if (path.size() < ext.size()) return false;
  return std::equal(ext.begin(), ext.end(), path.end() - static_cast<std::ptrdiff_t>(ext.size()),
                    [](char a, char b) { return a == std::tolower(static_cast<unsigned char>(b)); });
}

// Whether the path names an existing character device or pipe.
bool is_device(const std::string& path) {
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(path, ec);
  return !ec && (std::filesystem::is_character_file(st) || std::filesystem::is_fifo(st));
}

int run_render(RenderCommandOptions& opt) {
  if (opt.svg.empty() && opt.html.empty() && opt.video.path.empty() && opt.curve.empty()) {
    std::cerr << "error: render: nothing to write: give -o FILE.svg, --html FILE.html, --video FILE and/or "
                 "--curve FILE.svg\n";
    return 2;
  }
  if (!opt.curve.empty() && opt.solution.empty()) {
    std::cerr << "error: render: --curve needs a SOLUTION of an anytime solve\n";
    return 2;
  }
  if ((!opt.html.empty() || !opt.video.path.empty()) && opt.solution.empty()) {
    std::cerr << "error: render: " << (opt.html.empty() ? "--video" : "--html")
              << " needs a SOLUTION to animate\n";
    return 2;
  }
  if (opt.title_option->count() > 0) opt.render.title = opt.title;
  opt.render.show_status = !opt.no_status;
  try {
    for (const auto& [what, path] : {std::pair<const char*, const std::string&>{"--html", opt.html},
                                     {"--curve", opt.curve},
                                     {"--video", opt.video.path}})
      if (path == "-")
        throw std::invalid_argument(std::string(what) + ": '-' (stdout) is taken only by -o, for the SVG");
    std::vector<NamedPath> outputs;
    if (!opt.svg.empty()) outputs.push_back({"-o", opt.svg});
    if (!opt.html.empty()) outputs.push_back({"--html", opt.html});
    if (!opt.curve.empty()) outputs.push_back({"--curve", opt.curve});
    if (!opt.video.path.empty()) {
      check_video_output(opt.video.path);
      outputs.push_back({"--video", opt.video.path});
    }
    std::vector<NamedPath> inputs{{"the scenario", opt.scenario}};
    if (!opt.solution.empty()) inputs.push_back({"the solution", opt.solution});
    check_outputs(outputs, inputs);
    // Each output writes one format, named by its extension: another would be
    // written in the wrong format under a misleading name (a device, such as
    // /dev/null or a pipe, has no extension to go by).
    for (const auto& [what, path, ext, format, other] :
         {std::tuple<const char*, const std::string&, const char*, const char*, const char*>{
              "-o", opt.svg, ".svg", "an SVG picture",
              "an animated page is --html FILE.html, a video --video FILE.mp4 or .gif"},
          {"--curve", opt.curve, ".svg", "an SVG figure", "the cost curve is drawn as SVG only"},
          {"--html", opt.html, ".html", "an HTML page",
           "a picture is -o FILE.svg, a video --video FILE.mp4 or .gif"}})
      if (!path.empty() && path != "-" && !has_extension(path, ext) && !is_device(path))
        throw std::invalid_argument(std::string(what) + " " + path + ": " + what + " writes " + format +
                                    " (FILE" + ext + "); " + other);
  } catch (const std::invalid_argument& e) {
    std::cerr << "error: render: " << e.what() << '\n';
    return 2;
  }
  if (!opt.at_goal.empty()) opt.render.at_goal = opt.at_goal == "vanish" ? AtGoal::Vanish : AtGoal::Park;
  Scenario scenario;
  std::optional<Solution> solution;
  try {
    scenario = load_scenario(opt.scenario);
    if (!opt.solution.empty()) solution = read_solution(opt.solution);
    // An unknown at_goal is refused here, naming the file, rather than while drawing.
    if (solution && !opt.render.at_goal) opt.render.at_goal = solution_at_goal(*solution, opt.solution);
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  // A plan for another scenario would be drawn off the map: refused before anything is written.
  if (solution)
    if (const auto why = plan_mismatch(scenario, *solution)) {
      std::cerr << "error: render: '" << opt.solution << "' is not a plan for '" << opt.scenario
                << "': " << *why << " (cecbs validate " << opt.scenario << " " << opt.solution
                << " lists every problem)\n";
      return 2;
    }
  const Solution* plan = solution ? &*solution : nullptr;
  try {
    if (opt.svg == "-")
      write_text_file("-", render_svg(scenario, plan, opt.render));
    else if (!opt.svg.empty())
      write_svg(opt.svg, scenario, plan, opt.render);
    if (!opt.curve.empty()) write_curve_svg(opt.curve, *solution);
    if (!opt.html.empty()) write_html(opt.html, scenario, *solution, opt.render);
    if (!opt.video.path.empty())
      write_video(opt.video.path, scenario, *solution, opt.render, opt.video.resolved(opt.quiet));
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << '\n';
    return 2;
  }
  if (!opt.quiet && opt.svg != "-") {  // stdout holds the SVG then
    if (!opt.svg.empty()) std::cout << "wrote " << opt.svg << '\n';
    if (!opt.html.empty()) std::cout << "wrote " << opt.html << '\n';
    if (!opt.curve.empty()) std::cout << "wrote " << opt.curve << '\n';
    if (!opt.video.path.empty()) std::cout << "wrote " << opt.video.path << '\n';
  }
  return 0;
}
}  // namespace

Command add_render_command(CLI::App& app) {
  auto opt = std::make_shared<RenderCommandOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "Draw a scenario and its plan as SVG, or animate the plan as HTML or video");
  sub->add_option("scenario", opt->scenario, "Scenario YAML file")->required();
  sub->add_option("solution", opt->solution, "Solution YAML file (optional for the SVG)");
  sub->add_option("-o,--output", opt->svg, "SVG file to write ('-' = stdout)")->check(output_path_check());
  sub->add_option("--html", opt->html, "Self-contained animated HTML page to write (needs SOLUTION)")
      ->check(output_path_check());
  sub->add_option(
         "--curve", opt->curve,
         "SVG chart of an anytime solve's sum of costs over time, with the lower bound (needs SOLUTION)")
      ->check(output_path_check());
  sub->add_flag("--raw", opt->render.show_raw, "Also draw each agent's raw RRT* path (dashed)");
  sub->add_option("--scale", opt->render.scale_px, "Pixels along the map's longer side")
      ->capture_default_str()
      ->check(CLI::Range(16.0, 20000.0));
  opt->title_option =
      sub->add_option("--title", opt->title, "Title (default: the scenario's file name; '' for none)");
  sub->add_flag("--no-status", opt->no_status, "Leave out the status line (status, costs, validity)");
  sub->add_option("--instants", opt->render.instants,
                  "Draw the bodies, outlined and numbered, at this many evenly spaced instants in the SVG")
      ->capture_default_str()
      ->check(CLI::Range(0, 50));
  sub->add_flag("--axes", opt->render.show_axes, "Draw x and y axes with ticks along the map in the SVG");
  // Each mark the pictures carry can be dropped.
  auto drop = [&](const char* flag, bool& shown, const char* what) {
    sub->add_flag(
        flag, [&shown](std::int64_t) { shown = false; }, what);
  };
  drop("--no-names", opt->render.show_names, "Leave out the agents' names");
  drop("--no-markers", opt->render.show_markers, "Leave out the start (square) and goal (cross) markers");
  drop("--no-legend", opt->render.show_legend, "Leave out the legend");
  drop("--no-scale-bar", opt->render.show_scale_bar, "Leave out the scale bar");
  drop("--no-waits", opt->render.show_waits,
       "Leave out the wait marks (SVG: pause marks with durations; page, video: rings round waiting bodies)");
  drop("--no-ticks", opt->render.show_time_ticks, "Leave out the time dots along the paths in the SVG");
  add_video_options(*sub, opt->video);
  sub->add_option("--at-goal", opt->at_goal,
                  "park | vanish (default: the solution's at_goal setting, else park)")
      ->check(CLI::IsMember({"park", "vanish"}));
  sub->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
  return [sub, opt]() -> int { return sub->parsed() ? run_render(*opt) : -1; };
}

}  // namespace cecbs::tools
