// `cecbs generate --seed S --size W H --obstacles N --obstacle-size MIN MAX
// [--obstacle-shape box|circle|polygon|mixed] --agents K (--radius R | --radius-range MIN MAX) --speed V [-o
// FILE.yaml]`: a random scenario (free_space/scenario_generator.hpp) whose goals are reachable by the lower
// bound's test. The same options give the same file, byte for byte. Exit status: 0 written, 2 bad options, a
// scenario that cannot be placed, or an output that cannot be written.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cecbs/core/number_text.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/tools/commands.hpp"
#include "cecbs/tools/reachable_scenario.hpp"
#include "cecbs/tools/user_error.hpp"
#include "option_checks.hpp"
#include "output_check.hpp"
#include "scenario_output.hpp"

namespace cecbs::tools {

namespace {

struct GenerateOptions {
  std::uint64_t seed = 1;
  std::vector<double> size{540.0, 540.0};
  std::vector<double> obstacle_size;  // empty: default_obstacle_size of the map
  std::vector<double> radius_range;
  double radius = 5.0;
  std::string obstacle_shape = "box";
  GeneratorSettings settings;
  std::string output = "-";
  bool quiet = false;
};

// The options as one command line, in a fixed order, so that the comment at
// the top of the file is the same whenever the scenario is.
std::string command_line(const GenerateOptions& o) {
  const GeneratorSettings& s = o.settings;
  auto n = [](double v) { return shortest_number(v); };
  return "cecbs generate --seed " + std::to_string(o.seed) + " --size " + n(s.width) + " " + n(s.height) +
         " --obstacles " + std::to_string(s.obstacles) + " --obstacle-size " + n(s.obstacle_min) + " " +
         n(s.obstacle_max) + " --agents " + std::to_string(s.agents) + " --radius-range " + n(s.radius_min) +
         " " + n(s.radius_max) + " --speed " + n(s.speed) + " --max-attempts " +
         std::to_string(s.max_attempts) +
         (s.obstacle_shape == ObstacleShape::Box
              ? ""
              : std::string(" --obstacle-shape ") + obstacle_shape_name(s.obstacle_shape));
}

int run_generate(GenerateOptions& opt) {
  GeneratorSettings& s = opt.settings;
  s.width = opt.size[0];
  s.height = opt.size[1];
  const auto fitted = default_obstacle_size(s.width, s.height);
  s.obstacle_min = opt.obstacle_size.empty() ? fitted.first : opt.obstacle_size[0];
  s.obstacle_max = opt.obstacle_size.empty() ? fitted.second : opt.obstacle_size[1];
  s.radius_min = opt.radius_range.empty() ? opt.radius : opt.radius_range[0];
  s.radius_max = opt.radius_range.empty() ? opt.radius : opt.radius_range[1];
  // CLI11 has checked the name against obstacle_shape_names().
  s.obstacle_shape = parse_obstacle_shape(opt.obstacle_shape).value_or(ObstacleShape::Box);
  try {
    check_outputs({{"-o", opt.output}}, {});
    const Scenario scenario = generate_reachable_scenario(s, opt.seed);
    write_scenario_file(opt.output, "# " + command_line(opt) + "\n" + scenario_to_yaml(scenario));
    if (!opt.quiet && opt.output != "-")
      std::cout << "wrote " << opt.output << ": " << scenario.map.obstacles.size() << " obstacles, "
                << scenario.agents.size() << " agents\n";
  } catch (const std::exception& e) {
    std::cerr << "error: " << user_error_message(e, "", "generating") << '\n';
    return 2;
  }
  return 0;
}

}  // namespace

Command add_generate_command(CLI::App& app) {
  auto opt = std::make_shared<GenerateOptions>();
  GeneratorSettings& s = opt->settings;
  CLI::App* sub = app.add_subcommand(
      "generate",
      "Random scenario from a seed: obstacles, agents clear of them and of each other, reachable goals");
  sub->add_option("--seed", opt->seed, "Random seed (the same seed and options give the same file)")
      ->capture_default_str()
      ->transform(unsigned_check<std::uint64_t>());
  sub->add_option("--size", opt->size, "Map width and height: bounds [0, W] x [0, H]")
      ->expected(2)
      ->capture_default_str();
  sub->add_option("--obstacles", s.obstacles, "Number of obstacles (they may overlap)")
      ->capture_default_str();
  sub->add_option("--obstacle-shape", opt->obstacle_shape,
                  "box, circle, convex polygon, or mixed (each obstacle's shape drawn at random)")
      ->capture_default_str()
      ->check(CLI::IsMember(obstacle_shape_names()));
  sub->add_option("--obstacle-size", opt->obstacle_size,
                  "Range of each box side, circle diameter or polygon's box side, MIN MAX [default: 10 60, "
                  "each at most the map's shorter side]")
      ->expected(2);
  sub->add_option("--agents", s.agents, "Number of agents (a0, a1, ...)")->capture_default_str();
  CLI::Option* radius =
      sub->add_option("--radius", opt->radius, "Radius of every agent")->capture_default_str();
  CLI::Option* range =
      sub->add_option("--radius-range", opt->radius_range, "Radii drawn uniform in MIN MAX instead")
          ->expected(2);
  radius->excludes(range);
  sub->add_option("--speed", s.speed, "Speed of every agent [length units per time unit]")
      ->capture_default_str();
  sub->add_option("--max-attempts", s.max_attempts, "Draws per agent before giving up")
      ->capture_default_str();
  sub->add_option("-o,--output", opt->output, "Scenario YAML file to write ('-' = stdout)")
      ->capture_default_str()
      ->check(output_path_check());
  sub->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
  return [sub, opt]() -> int { return sub->parsed() ? run_generate(*opt) : -1; };
}

}  // namespace cecbs::tools
