// `cecbs import MAP [AGENTS] --cell C --radius R --agents N --seed S
// [-o FILE.yaml]`: a grid MAPF instance as a continuous scenario, blocked cells
// merged into rectangles, agents at cell centres (formats/movingai.hpp). MAP is a
// MovingAI .map (AGENTS its .scen), a Continuous-CBS map.xml (AGENTS its
// task.xml; ccbs_reader.hpp) or a libMultiRobotPlanning .yaml with its agents
// (formats/grid_instance.hpp), told apart by the extension, else by the content;
// or an SI-RRT* benchmark instance (a .yaml with `startPoints`;
// formats/sirrt_reader.hpp), converted exactly, circles included.
// Without AGENTS a MovingAI or CCBS map gets N random free cells whose goals
// lie in their start's 4-connected free component (exact reachability).
// Exit status: 0 written, 2 an invalid input (file and line named), bad
// options, agents that cannot be placed, or an output that cannot be written.
#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cecbs/core/errors.hpp"
#include "cecbs/core/number_text.hpp"
#include "cecbs/formats/ccbs_reader.hpp"
#include "cecbs/formats/clcbs_reader.hpp"
#include "cecbs/formats/grid_instance.hpp"
#include "cecbs/formats/movingai.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/sirrt_reader.hpp"
#include "cecbs/tools/commands.hpp"
#include "cecbs/tools/user_error.hpp"
#include "option_checks.hpp"
#include "output_check.hpp"
#include "scenario_output.hpp"

namespace cecbs::tools {

namespace {

enum class GridFormat { MovingAI, Ccbs, Libmrp };

// The format's name and where its cell lands, for the comment at the top of the output.
struct FormatNote {
  const char* name;
  const char* frame;
};

FormatNote format_note(GridFormat f) {
  if (f == GridFormat::Ccbs)
    return {"CCBS", "cell (i, j) of the map (row i, column j) is [j C, (j+1) C] x [(H-1-i) C, (H-i) C]"};
  if (f == GridFormat::Libmrp)
    return {"libMultiRobotPlanning", "cell [x, y] of the map is [x C, (x+1) C] x [y C, (y+1) C]"};
  return {"MovingAI", "cell (x, y) of the map is [x C, (x+1) C] x [(H-1-y) C, (H-y) C]"};
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// By extension (.map, .xml, .yaml / .yml), else by the first word: '<' is
// XML, "type" a MovingAI header, anything else YAML.
GridFormat detect_format(const std::string& path, const std::string& text) {
  if (ends_with(path, ".map")) return GridFormat::MovingAI;
  if (ends_with(path, ".xml")) return GridFormat::Ccbs;
  if (ends_with(path, ".yaml") || ends_with(path, ".yml")) return GridFormat::Libmrp;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '<') return GridFormat::Ccbs;
  if (text.compare(first == std::string::npos ? 0 : first, 5, "type ") == 0) return GridFormat::MovingAI;
  return GridFormat::Libmrp;
}

struct ImportOptions {
  std::string map;
  std::string scen;  // the agents' file; "" = random agents (or those of a libMultiRobotPlanning file)
  std::uint64_t seed = 1;
  GridImportSettings settings;
  std::string output = "-";
  bool quiet = false;
  std::vector<std::string> grid_options;  // the grid-only options given (--cell, --radius, ...)
};

// The inputs and options in a fixed order, for the comment at the top of the file.
std::string command_line(const ImportOptions& o, GridFormat format) {
  const GridImportSettings& s = o.settings;
  std::string out = "cecbs import " + o.map;
  if (!o.scen.empty()) out += " " + o.scen;
  out += " --cell " + shortest_number(s.cell) + " --radius " + shortest_number(s.agent_radius()) +
         " --speed " + shortest_number(s.speed) + " --agents " + std::to_string(s.agents);
  if (o.scen.empty() && format != GridFormat::Libmrp)
    out += " --seed " + std::to_string(o.seed) + " --max-attempts " + std::to_string(s.max_attempts);
  if (s.sw_passable) out += " --sw-passable";
  return out;
}

// The agents of a libMultiRobotPlanning file, or those of AGENTS, or random ones.
Scenario import_scenario(const ImportOptions& opt, GridFormat format, const std::string& map_text,
                         GridMap& grid) {
  if (format == GridFormat::Libmrp) {
    if (!opt.scen.empty())
      throw InputError({opt.scen, 0, 0}, "agents",
                       "a libMultiRobotPlanning file holds its own agents; give it alone");
    const GridInstance instance = parse_libmrp_instance(map_text, opt.map);
    grid = instance.grid;
    return import_grid_instance(instance, opt.settings);
  }
  grid =
      format == GridFormat::Ccbs ? parse_ccbs_map(map_text, opt.map) : parse_movingai_map(map_text, opt.map);
  if (opt.scen.empty()) {
    Rng rng(opt.seed);
    return import_movingai_random(grid, opt.settings, rng);
  }
  const std::string agents_text = read_input_file(opt.scen);
  const ScenFile tasks = format == GridFormat::Ccbs ? parse_ccbs_task(agents_text, opt.scen, grid)
                                                    : parse_movingai_scen(agents_text, opt.scen);
  return import_movingai_scen(grid, tasks, opt.settings);
}

// An SI-RRT* instance: exact, its conventions fixed (sirrt_reader.hpp), so no
// grid option applies.
void import_sirrt(const ImportOptions& opt, const std::string& text) {
  if (!opt.scen.empty())
    throw InputError({opt.scen, 0, 0}, "agents", "an SI-RRT* instance holds its own agents; give it alone");
  if (!opt.grid_options.empty())
    throw std::invalid_argument(opt.grid_options.front() +
                                " applies to grid instances; an SI-RRT* instance is continuous, with the "
                                "radius " +
                                shortest_number(kSiRrtRadius) + " and speed " + shortest_number(kSiRrtSpeed) +
                                " its program fixes");
  const Scenario scenario = parse_sirrt_instance(text, opt.map);
  const std::string header = "# cecbs import " + opt.map +
                             "\n# SI-RRT* instance: every robot a disk of radius " +
                             shortest_number(kSiRrtRadius) + " at speed " + shortest_number(kSiRrtSpeed) +
                             " (SI-RRT*'s src/main.cpp), exact obstacles\n";
  write_scenario_file(opt.output, header + scenario_to_yaml(scenario));
  if (!opt.quiet && opt.output != "-")
    std::cout << "wrote " << opt.output << ": " << scenario.map.obstacles.size() << " obstacles, "
              << scenario.agents.size() << " agents\n";
}

// A CL-CBS instance: cars with its program's size and turning radius
// (clcbs_reader.hpp), so no grid option applies.
void import_clcbs(const ImportOptions& opt, const std::string& text) {
  if (!opt.scen.empty())
    throw InputError({opt.scen, 0, 0}, "agents", "a CL-CBS instance holds its own agents; give it alone");
  if (!opt.grid_options.empty())
    throw std::invalid_argument(opt.grid_options.front() +
                                " applies to grid instances; a CL-CBS instance is continuous, with the car "
                                "its program fixes");
  const Scenario scenario = parse_clcbs_instance(text, opt.map);
  const std::string header =
      "# cecbs import " + opt.map + "\n# CL-CBS instance: every agent CL-CBS's car (a " +
      shortest_number(kClCbsCarWidth) + " wide box from " + shortest_number(kClCbsBack) + " behind to " +
      shortest_number(kClCbsFront) + " ahead of the rear axle, turning radius " +
      shortest_number(kClCbsTurningRadius) + ", reversing), point obstacles as circles of radius " +
      shortest_number(kClCbsObstacleRadius) +
      ", its clockwise yaw as the heading -yaw (yaws within 0.005 of a right angle read as it), speed 1\n";
  write_scenario_file(opt.output, header + scenario_to_yaml(scenario));
  if (!opt.quiet && opt.output != "-")
    std::cout << "wrote " << opt.output << ": " << scenario.map.obstacles.size() << " obstacles, "
              << scenario.agents.size() << " cars\n";
}

int run_import(const ImportOptions& opt) {
  try {
    std::vector<NamedPath> inputs{{"the map", opt.map}};
    if (!opt.scen.empty()) inputs.push_back({"the agents' file", opt.scen});
    check_outputs({{"-o", opt.output}}, inputs);
    const std::string map_text = read_input_file(opt.map);
    const GridFormat format = detect_format(opt.map, map_text);
    if (format == GridFormat::Libmrp && looks_like_sirrt_instance(map_text)) {
      import_sirrt(opt, map_text);
      return 0;
    }
    if (format == GridFormat::Libmrp && looks_like_clcbs_instance(map_text)) {
      import_clcbs(opt, map_text);
      return 0;
    }
    GridMap grid;
    const Scenario scenario = import_scenario(opt, format, map_text, grid);
    const std::string header =
        "# " + command_line(opt, format) + "\n# " + format_note(format).name + " grid of " +
        std::to_string(grid.width) + " x " + std::to_string(grid.height) +
        " cells of side C = " + shortest_number(opt.settings.cell) + ", H = " + std::to_string(grid.height) +
        "; " + format_note(format).frame + "\n";
    write_scenario_file(opt.output, header + scenario_to_yaml(scenario));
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
  CLI::App* sub = app.add_subcommand(
      "import",
      "Convert a grid instance (MovingAI .map/.scen, CCBS map.xml/task.xml, "
      "libMultiRobotPlanning .yaml), or an SI-RRT* benchmark .yaml exactly, into a scenario");
  sub->add_option("map", opt->map,
                  "MovingAI .map, CCBS map .xml, libMultiRobotPlanning .yaml or SI-RRT* instance .yaml file")
      ->required();
  sub->add_option("agents", opt->scen,
                  "MovingAI .scen or CCBS task .xml file (omit for random agents; none for a "
                  "libMultiRobotPlanning file)");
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
  return [sub, opt]() -> int {
    if (!sub->parsed()) return -1;
    for (const char* name :
         {"--cell", "--radius", "--agents", "--seed", "--speed", "--max-attempts", "--sw-passable"})
      if (sub->count(name) > 0) opt->grid_options.push_back(name);
    return run_import(*opt);
  };
}

}  // namespace cecbs::tools
