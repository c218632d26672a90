// The `bound`, `generate` and `import` subcommands run as the `cecbs` program
// runs them (CLI11 parse, then the command), with their output captured.
#include <unistd.h>
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "../support/cecbs_run.hpp"
#include "cecbs/formats/scenario_io.hpp"

using namespace cecbs;

namespace {

using Run = test::CommandRun;
using test::cecbs_run;

std::string scratch_dir() {
  const std::filesystem::path dir = std::filesystem::path(CECBS_BINARY_DIR) / "test_scene_commands";
  std::filesystem::create_directories(dir);
  return dir.string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

const std::string kStar3 = std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml";
const std::string kMaps = std::string(CECBS_SHARED_DIR) + "/movingai/";

}  // namespace

TEST_CASE("cecbs generate: the same options write the same bytes", "[commands][generate]") {
  const std::string dir = scratch_dir();
  const std::string opts =
      " --size 300 200 --obstacles 12 --obstacle-size 10 40 --agents 6 --radius-range 2 6 --speed 2 -q -o ";
  REQUIRE(cecbs_run("generate --seed 9" + opts + dir + "/g1.yaml").status == 0);
  REQUIRE(cecbs_run("generate --seed 9" + opts + dir + "/g2.yaml").status == 0);
  REQUIRE(cecbs_run("generate --seed 10" + opts + dir + "/g3.yaml").status == 0);
  const std::string first = read_file(dir + "/g1.yaml");
  CHECK(!first.empty());
  CHECK(first == read_file(dir + "/g2.yaml"));
  CHECK(first != read_file(dir + "/g3.yaml"));
  CHECK(first.rfind("# cecbs generate --seed 9 --size 300 200 --obstacles 12", 0) == 0);
  const Scenario s = load_scenario(dir + "/g1.yaml");
  CHECK(s.agents.size() == 6);
  CHECK(s.map.obstacles.size() == 12);
  CHECK(find_scenario_problems(s).empty());
  // Every goal is reachable: the bound of the file is finite.
  const Run bound = cecbs_run("bound --yaml " + dir + "/g1.yaml");
  CHECK(bound.status == 0);
  CHECK(bound.out.find("all_reachable: true\n") != std::string::npos);
}

TEST_CASE("cecbs generate --obstacle-shape: circles, polygons or a mix, solved validly by pp",
          "[commands][generate]") {
  const std::string dir = scratch_dir();
  for (const std::string shape : {"circle", "polygon", "mixed"}) {
    INFO(shape);
    const std::string file = dir + "/shape_" + shape + ".yaml";
    REQUIRE(cecbs_run("generate --seed 4 --size 300 300 --obstacles 20 --agents 8 --obstacle-shape " + shape +
                      " -q -o " + file)
                .status == 0);
    const std::string text = read_file(file);
    CHECK(text.find("--obstacle-shape " + shape + "\n") != std::string::npos);
    const Scenario s = load_scenario(file);
    REQUIRE(s.map.obstacles.size() == 20);
    const auto count = [&](Obstacle::Kind kind) {
      return std::count_if(s.map.obstacles.begin(), s.map.obstacles.end(),
                           [&](const Obstacle& o) { return o.kind() == kind; });
    };
    if (shape == "circle") CHECK(count(Obstacle::Kind::Circle) == 20);
    if (shape == "polygon") CHECK(count(Obstacle::Kind::Polygon) == 20);
    if (shape == "mixed") CHECK(count(Obstacle::Kind::Box) + count(Obstacle::Kind::Circle) < 20);
    const Run solved = cecbs_run("solve " + file + " --algorithm pp --seed 1 --time-limit 60 -q -o " + dir +
                                 "/shape_plan.yaml");
    REQUIRE(solved.status == 0);
    CHECK(cecbs_run("validate -q " + file + " " + dir + "/shape_plan.yaml").status == 0);
  }
  const Run bad = cecbs_run("generate --obstacle-shape ellipse");
  CHECK(bad.status == 2);
  CHECK(bad.err.find("--obstacle-shape: ellipse not in {box,circle,polygon,mixed}") != std::string::npos);
}

TEST_CASE("cecbs generate: impossible requests are errors with exit status 2",
          "[commands][generate][errors]") {
  Run r = cecbs_run("generate --size 50 50 --obstacles 1 --obstacle-size 50 50 --radius 5 --max-attempts 3");
  CHECK(r.status == 2);
  CHECK(r.err ==
        "error: generate: agent a0 (radius 5): no start and goal found in 3 attempts (no clear start "
        "position); use "
        "fewer or smaller obstacles or agents, or a larger map\n");
  r = cecbs_run("generate --radius -1");
  CHECK(r.status == 2);
  CHECK(r.err == "error: generate: radius_min must be in [1.0e-12, 1.0e+12] (got -1)\n");
  // Counts beyond the scenario reader's limit.
  r = cecbs_run("generate --obstacles 100000000");
  CHECK(r.status == 2);
  CHECK(r.err ==
        "error: generate: obstacles must be in [0, 1000000] (the scenario reader's limit) (got 1.0e+08)\n");
  // Past 4000 obstacles only the grid judges reachability: 4001 specks 1 to 2 wide
  // leave clear points for r = 5 but block every grid cell, so no goal is confirmed
  // (which is not "unreachable").
  r = cecbs_run("generate --obstacles 4001 --obstacle-size 1 2 --max-attempts 30");
  CHECK(r.status == 2);
  CHECK(
      r.err ==
      "error: generate: agent a0 (radius 5): no start and goal found in 30 attempts (no goal drawn could be "
      "confirmed reachable from its start); use fewer or smaller obstacles or agents, or a larger map\n");
  CHECK(cecbs_run("generate --radius 2 --radius-range 1 3").status == 2);  // one or the other
  // No obstacle size was asked for: the default sides fit the map, and the real problem is named.
  r = cecbs_run("generate --size 20 20 --agents 50 --radius 3");
  CHECK(r.status == 2);
  CHECK_THAT(r.err,
             Catch::StartsWith("error: generate: agent a") &&
                 Catch::Contains("no start and goal found in 1000 attempts (no clear start position)"));
  CHECK_THAT(r.err, !Catch::Contains("obstacle_max"));
  // Asked for, a size larger than the map is still refused.
  r = cecbs_run("generate --size 20 20 --obstacles 1 --obstacle-size 10 60 --radius 1");
  CHECK(r.status == 2);
  CHECK(r.err == "error: generate: obstacle_max must be at most the map's shorter side 20 (got 60)\n");
}

TEST_CASE("cecbs generate: on a map smaller than 60 the default obstacle sides fit it",
          "[commands][generate]") {
  const Run r = cecbs_run("generate --size 30 25 --obstacles 2 --agents 1 --radius 1 -o -");
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("# cecbs generate --seed 1 --size 30 25 --obstacles 2 --obstacle-size 10 25 ", 0) == 0);
  const Run big = cecbs_run("generate --obstacles 2 -o -");
  CHECK(big.out.find(" --obstacle-size 10 60 ") != std::string::npos);  // 540 x 540: as before
}

TEST_CASE("cecbs bound: a table or YAML, exit 2 on unreadable input", "[commands][bound]") {
  const Run table = cecbs_run("bound " + kStar3);
  CHECK(table.status == 0);
  CHECK(table.out.rfind("objective: flowtime, the sum of arrival times (waiting: allowed); beside it the sum "
                        "of lengths (waiting: never)\n",
                        0) == 0);
  CHECK(table.out.find("agent  arrival time    length\n") != std::string::npos);
  CHECK(table.out.find("a0          440.000   440.000\n") != std::string::npos);
  CHECK(table.out.find("sum    ") != std::string::npos);
  const Run yaml = cecbs_run("bound --yaml " + kStar3);
  CHECK(yaml.status == 0);
  CHECK(yaml.out.rfind("objective: flowtime\nlower_bound: ", 0) == 0);
  CHECK(yaml.out.find(
            "  - {name: \"a0\", lower_bound: 440, arrival_time: 440, length: 440, reachable: true}\n") !=
        std::string::npos);
  const Run missing = cecbs_run("bound no-such-scenario.yaml");
  CHECK(missing.status == 2);
  CHECK(missing.err.rfind("error: no-such-scenario.yaml", 0) == 0);
}

namespace {

// star3 with every length and speed times 1/1000: the same times, lengths 1000 x shorter.
std::string scaled_star3(const std::string& dir, const std::string& planner) {
  const std::string path = dir + "/star3_milli" + (planner.empty() ? "" : "_never") + ".yaml";
  std::ofstream(path)
      << "map:\n  bounds: [[0, 0], [0.54, 0.54]]\n  obstacles:\n"
         "    - {min: [0.15, 0.2], max: [0.2, 0.24]}\n    - {min: [0.34, 0.2], max: [0.39, 0.24]}\n"
         "    - {min: [0.15, 0.3], max: [0.2, 0.34]}\n    - {min: [0.34, 0.3], max: [0.39, 0.34]}\n"
         "defaults: {radius: 0.005, speed: 0.001}\nagents:\n"
         "  - {name: a0, start: [0.27, 0.49], goal: [0.27, 0.05]}\n"
         "  - {name: a1, start: [0.07947, 0.16], goal: [0.46053, 0.38]}\n"
         "  - {name: a2, start: [0.46053, 0.16], goal: [0.07947, 0.38]}\n"
      << planner;
  return path;
}

double yaml_number(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\n" + key + ": ");
  REQUIRE(at != std::string::npos);
  return std::stod(text.substr(at + key.size() + 3));
}

}  // namespace

TEST_CASE("cecbs bound: the bound on the objective in force, the other beside it", "[commands][bound]") {
  const std::string dir = scratch_dir();
  // Waits allowed (the default): the objective is the sum of arrival times, 1000 x the sum of lengths.
  const std::string allowed = scaled_star3(dir, "");
  Run r = cecbs_run("bound --yaml " + allowed);
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("objective: flowtime\n", 0) == 0);
  const double flowtime = yaml_number(r.out, "flowtime"), lengths = yaml_number(r.out, "sum_of_lengths");
  CHECK(yaml_number(r.out, "lower_bound") == flowtime);
  CHECK(flowtime == Approx(1000.0 * lengths).epsilon(1e-12));
  CHECK(flowtime == Approx(1342.418).margin(1e-3));
  r = cecbs_run("bound " + allowed);
  CHECK(r.out.find("sum        1342.418   1.342\n") != std::string::npos);
  // The bound a solve records is the one in force.
  const std::string plan = dir + "/star3_milli_plan.yaml";
  REQUIRE(cecbs_run("solve " + allowed + " --seed 1 -q -o " + plan).status == 0);
  CHECK(yaml_number(read_file(plan), "  lower_bound") == Approx(flowtime).epsilon(1e-12));

  // Without waits: the sum of lengths, the arrival times beside it.
  const std::string never = scaled_star3(dir, "planner: {waiting: never}\n");
  r = cecbs_run("bound --yaml " + never);
  REQUIRE(r.status == 0);
  CHECK(r.out.rfind("objective: sum_of_lengths\n", 0) == 0);
  CHECK(yaml_number(r.out, "lower_bound") == yaml_number(r.out, "sum_of_lengths"));
  CHECK(yaml_number(r.out, "lower_bound") == Approx(1.342418).margin(1e-6));
  r = cecbs_run("bound " + never);
  CHECK(
      r.out.rfind("objective: sum_of_lengths, the sum of path lengths (waiting: never); beside it the sum of "
                  "arrival times (waiting: allowed)\nagent  length  arrival time\n",
                  0) == 0);
  CHECK(r.out.find("sum     1.342      1342.418\n") != std::string::npos);
}

TEST_CASE("cecbs import: .scen agents, random agents, and bad maps", "[commands][import]") {
  const std::string dir = scratch_dir();
  Run r = cecbs_run("import " + kMaps + "random-32-32-10.map " + kMaps +
                    "random-32-32-10-random-1.scen --agents 5 -o " + dir + "/r.yaml");
  CHECK(r.status == 0);
  CHECK(r.out == "wrote " + dir + "/r.yaml: 81 obstacles, 5 agents\n");
  const Scenario s = load_scenario(dir + "/r.yaml");
  REQUIRE(s.agents.size() == 5);
  CHECK(s.agents[0].start == Vec2(11.5, 32 - 6 - 0.5));  // entry 1: start cell (11, 6)
  r = cecbs_run("import " + kMaps + "room-32-32-4.map --agents 8 --seed 4 --cell 2 -q -o " + dir +
                "/room.yaml");
  CHECK(r.status == 0);
  const Scenario room = load_scenario(dir + "/room.yaml");
  CHECK(room.agents.size() == 8);
  CHECK(room.map.bounds.max == Vec2(64, 64));
  CHECK(room.agents[0].radius() == Approx(std::sqrt(2.0) / 2.0));
  // A bad map names its file, line and column.
  { std::ofstream(dir + "/bad.map") << "type octile\nheight 2\nwidth 3\nmap\n...\n.x.\n"; }
  r = cecbs_run("import " + dir + "/bad.map --agents 1");
  CHECK(r.status == 2);
  CHECK(r.err ==
        "error: " + dir +
            "/bad.map:6:2: row y=1: unknown terrain character 'x' (MovingAI maps use . G @ O T S W)\n");
  // A .scen of another map says so (its entries name their map), not "cell ... is blocked".
  r = cecbs_run("import " + kMaps + "room-32-32-4.map " + kMaps + "random-32-32-10-random-1.scen -o " + dir +
                "/wrong.yaml");
  CHECK(r.status == 2);
  CHECK(r.err ==
        "error: " + kMaps +
            "random-32-32-10-random-1.scen:2: entry: the entry is for the map 'random-32-32-10.map' (32 "
            "x 32), not 'room-32-32-4.map': give the .scen file of that map\n");
  CHECK_FALSE(std::filesystem::exists(dir + "/wrong.yaml"));
  r = cecbs_run("import " + kMaps + "empty-16-16.map");
  CHECK(r.status == 2);
  CHECK(r.err == "error: import: agents must be in [1, 100000] for random agents (got 0)\n");
}

TEST_CASE("cecbs generate and import: bad outputs and seeds are errors, not silent", "[commands][errors]") {
  const std::string dir = scratch_dir();
  const std::string map = dir + "/empty.map";
  std::filesystem::copy_file(kMaps + "empty-16-16.map", map,
                             std::filesystem::copy_options::overwrite_existing);
  for (const std::string& command : {std::string("generate"), "import " + map + " --agents 1"}) {
    INFO(command);
    Run r = cecbs_run(command + " -o ''");
    CHECK(r.status == 2);
    CHECK(r.err == "--output: the path is empty");
    r = cecbs_run(command + " --seed -1");
    CHECK(r.status == 2);
    CHECK(r.err == "--seed: '-1' is not a whole number from 0 to 18446744073709551615");
    r = cecbs_run(command + " -o " + dir);
    CHECK(r.status == 2);
    CHECK(r.err == "error: -o: cannot write '" + dir + "': it is a directory\n");
    r = cecbs_run(command + " -q -o /dev/null");
    CHECK(r.status == 0);
    CHECK(std::filesystem::is_character_file("/dev/null"));
  }
  const std::string before = read_file(map);
  const Run r = cecbs_run("import " + map + " --agents 1 -o " + map);
  CHECK(r.status == 2);
  CHECK(r.err == "error: -o '" + map + "' is the same file as the map '" + map +
                     "': refusing to overwrite an input\n");
  CHECK(read_file(map) == before);
}

TEST_CASE("cecbs generate never follows a link planted beside its output", "[commands][generate]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::path(scratch_dir()) / "planted";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path victim = dir / "victim.txt";
  { std::ofstream(victim) << "precious\n"; }
  // The names earlier versions used for their temporary files (<out>.tmp.<pid>, <out>.tmp<pid>).
  const std::string out = (dir / "g.yaml").string();
  fs::create_symlink(victim, out + ".tmp." + std::to_string(::getpid()));
  fs::create_symlink(victim, out + ".tmp" + std::to_string(::getpid()));
  REQUIRE(cecbs_run("generate -q -o " + out).status == 0);
  CHECK(read_file(victim.string()) == "precious\n");
  CHECK(load_scenario(out).agents.size() == 3);
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator()) == 4);
}
