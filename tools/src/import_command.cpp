// `cecbs import MAP.map [SCEN.scen] --cell C --radius R --agents N --seed S
// [-o FILE.yaml]`: a MovingAI grid map as a continuous scenario
// (core/movingai.hpp): blocked cells merged into rectangles, agents at cell
// centres, from the first N entries of SCEN or on N random free cells whose
// goals lie in their start's 4-connected free component (exact reachability).
// Exit status: 0 written, 2 an invalid map or .scen (file and line named), bad
// options, agents that cannot be placed, or an output that cannot be written.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cecbs/core/movingai.hpp"
#include "cecbs/core/scenario_io.hpp"
#include "cecbs/tools/commands.hpp"
#include "cecbs/tools/user_error.hpp"
#include "option_checks.hpp"
#include "output_check.hpp"
#include "scenario_output.hpp"

namespace cecbs::tools {

namespace {

struct ImportOptions {
  std::string map;
  std::string scen;  // "" = random agents
  std::uint64_t seed = 1;
  GridImportSettings settings;
  std::string output = "-";
  bool quiet = false;
};

// The inputs and options in a fixed order, for the comment at the top of the file.
std::string command_line(const ImportOptions& o) {
  const GridImportSettings& s = o.settings;
  std::string out = "cecbs import " + o.map;
  if (!o.scen.empty()) out += " " + o.scen;
  out += " --cell " + shortest_number(s.cell) + " --radius " + shortest_number(s.agent_radius()) +
         " --speed " + shortest_number(s.speed) + " --agents " + std::to_string(s.agents);
  if (o.scen.empty())
    out += " --seed " + std::to_string(o.seed) + " --max-attempts " + std::to_string(s.max_attempts);
  if (s.sw_passable) out += " --sw-passable";
  return out;
}

int run_import(const ImportOptions& opt) {
  try {
    std::vector<NamedPath> inputs{{"the map", opt.map}};
    if (!opt.scen.empty()) inputs.push_back({"the .scen file", opt.scen});
    check_outputs({{"-o", opt.output}}, inputs);
    const GridMap grid = load_movingai_map(opt.map);
    Scenario scenario;
    if (!opt.scen.empty()) {
      scenario = import_movingai_scen(grid, load_movingai_scen(opt.scen), opt.settings);
    } else {
      Rng rng(opt.seed);
      scenario = import_movingai_random(grid, opt.settings, rng);
    }
    const std::string header = "# " + command_line(opt) + "\n# " + std::to_string(grid.width) + " x " +
                               std::to_string(grid.height) + " cells of side " +
                               shortest_number(opt.settings.cell) +
                               "; cell (x, y) of the map is [x C, (x+1) C] x [(H-1-y) C, (H-y) C]\n";
    write_text_file(opt.output, header + scenario_to_yaml(scenario));
    if (!opt.quiet && opt.output != "-")
      std::cout << "wrote " << opt.output << ": " << scenario.map.obstacles.size() << " obstacles, "
                << scenario.agents.size() << " agents\n";
  } catch (const std::exception& e) {  // InputError names file and line
    std::cerr << "error: " << user_error_message(e, opt.map, "importing") << '\n';
    return 2;
  }
  return 0;
}

}  // namespace

Command add_import_command(CLI::App& app) {
  auto opt = std::make_shared<ImportOptions>();
  GridImportSettings& s = opt->settings;
  CLI::App* sub =
      app.add_subcommand("import", "Convert a MovingAI grid map (and .scen agents) into a scenario");
  sub->add_option("map", opt->map, "MovingAI .map file")->required();
  sub->add_option("scen", opt->scen, "MovingAI .scen file (omit for random agents)");
  sub->add_option("--cell", s.cell, "Side of one grid cell [length units]")->capture_default_str();
  sub->add_option("--radius", s.radius, "Agent radius (default sqrt(2)/4 x cell, as CCBS)");
  sub->add_option("--agents", s.agents, "Agents: the first N .scen entries (0 = all), or N random ones")
      ->capture_default_str();
  sub->add_option("--seed", opt->seed, "Seed of the random agents")
      ->capture_default_str()
      ->transform(unsigned_check<std::uint64_t>());
  sub->add_option("--speed", s.speed, "Speed of every agent")->capture_default_str();
  sub->add_option("--max-attempts", s.max_attempts, "Random cell pairs tried per agent")
      ->capture_default_str();
  sub->add_flag("--sw-passable", s.sw_passable, "Treat swamp 'S' and water 'W' as free");
  sub->add_option("-o,--output", opt->output, "Scenario YAML file to write ('-' = stdout)")
      ->capture_default_str()
      ->check(output_path_check());
  sub->add_flag("-q,--quiet", opt->quiet, "Print nothing but errors");
  return [sub, opt]() -> int { return sub->parsed() ? run_import(*opt) : -1; };
}

}  // namespace cecbs::tools
