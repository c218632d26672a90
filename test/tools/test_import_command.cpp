// `cecbs import` of the peers' grid instances (CCBS map.xml + task.xml,
// libMultiRobotPlanning YAML) run as the program runs it: the scenario has the
// instance's agents and blocked cells, and the solver plans it validly.
#include <catch2/catch.hpp>

#include <filesystem>
#include <string>

#include "../support/cecbs_run.hpp"
#include "cecbs/formats/ccbs_reader.hpp"
#include "cecbs/formats/grid_instance.hpp"
#include "cecbs/formats/scenario_io.hpp"

using namespace cecbs;

namespace {

using test::cecbs_run;

std::string scratch_dir() {
  const std::filesystem::path dir = std::filesystem::path(CECBS_BINARY_DIR) / "test_import_command";
  std::filesystem::create_directories(dir);
  return dir.string();
}

const std::string kData = std::string(CECBS_SOURCE_DIR) + "/test/data/import/";

bool inside_some(const Scenario& s, const Vec2& p) {
  for (const Rect& r : bounding_boxes(s.map.obstacles))
    if (p.x() > r.min.x() && p.x() < r.max.x() && p.y() > r.min.y() && p.y() < r.max.y()) return true;
  return false;
}

// Every cell centre lies inside an obstacle exactly when the cell is blocked.
void check_blocked_cells(const Scenario& s, const GridMap& grid) {
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x)
      CHECK(inside_some(s, cell_centre(grid, 1.0, x, y)) == (grid.terrain(x, y) == '@'));
}

// Solves the scenario, then validates the plan independently.
void check_solves(const std::string& scenario, const std::string& dir) {
  const test::CommandRun solved =
      cecbs_run("solve " + scenario + " --seed 1 --time-limit 60 --quiet -o " + dir + "/plan.yaml");
  CHECK(solved.err.empty());
  REQUIRE(solved.status == 0);
  CHECK(cecbs_run("validate " + scenario + " " + dir + "/plan.yaml --quiet").status == 0);
}

}  // namespace

TEST_CASE("cecbs import: a CCBS instance keeps its agents and blocked cells and solves",
          "[commands][import]") {
  const std::string dir = scratch_dir();
  const test::CommandRun r =
      cecbs_run("import " + kData + "ccbs_map.xml " + kData + "ccbs_task.xml -o " + dir + "/ccbs.yaml");
  CHECK(r.err.empty());
  REQUIRE(r.status == 0);
  CHECK(r.out == "wrote " + dir + "/ccbs.yaml: 2 obstacles, 3 agents\n");
  const Scenario s = load_scenario(dir + "/ccbs.yaml");
  const GridMap grid = parse_ccbs_map(read_input_file(kData + "ccbs_map.xml"), "map.xml");
  check_blocked_cells(s, grid);
  // task.xml: (start_i, start_j) -> (goal_i, goal_j); row i of 5 is y = 5 - i - 1/2.
  REQUIRE(s.agents.size() == 3);
  CHECK(s.agents[0].start == Vec2(0.5, 4.5));  // (0, 0)
  CHECK(s.agents[0].goal == Vec2(7.5, 0.5));   // (4, 7)
  CHECK(s.agents[1].start == Vec2(0.5, 0.5));  // (4, 0)
  CHECK(s.agents[1].goal == Vec2(7.5, 4.5));   // (0, 7)
  CHECK(s.agents[2].start == Vec2(3.5, 2.5));  // (2, 3)
  CHECK(s.agents[2].goal == Vec2(6.5, 2.5));   // (2, 6)
  CHECK(s.agents[0].radius() == Approx(std::sqrt(2.0) / 4.0));
  check_solves(dir + "/ccbs.yaml", dir);
}

TEST_CASE("cecbs import: a libMultiRobotPlanning instance keeps its agents and cells and solves",
          "[commands][import]") {
  const std::string dir = scratch_dir();
  const test::CommandRun r = cecbs_run("import " + kData + "libmrp.yaml -q -o " + dir + "/libmrp.yaml");
  CHECK(r.err.empty());
  REQUIRE(r.status == 0);
  const Scenario s = load_scenario(dir + "/libmrp.yaml");
  check_blocked_cells(s, load_libmrp_instance(kData + "libmrp.yaml").grid);
  CHECK(s.map.bounds.max == Vec2(6, 3));
  REQUIRE(s.agents.size() == 2);
  CHECK(s.agents[0].name == "agent0");
  CHECK(s.agents[0].start == Vec2(0.5, 0.5));  // [0, 0], y up
  CHECK(s.agents[1].start == Vec2(0.5, 2.5));  // [0, 2]
  CHECK(s.agents[1].goal == Vec2(3.5, 0.5));   // [3, 0]
  check_solves(dir + "/libmrp.yaml", dir);
  // The same file given to solve is refused with the rectangle form and the way to convert it.
  const test::CommandRun direct = cecbs_run("solve " + kData + "libmrp.yaml -o " + dir + "/direct.yaml");
  CHECK(direct.status == 2);
  CHECK(direct.err.find("map.obstacles[0]: expected an obstacle {min: [x0, y0], max: [x1, y1]}") !=
        std::string::npos);
}

TEST_CASE("cecbs import: an SI-RRT* instance keeps its circles, boxes and robots exactly",
          "[commands][import]") {
  const std::string dir = scratch_dir();
  const test::CommandRun r = cecbs_run("import " + kData + "sirrt.yaml -o " + dir + "/sirrt.yaml");
  CHECK(r.err.empty());
  REQUIRE(r.status == 0);
  CHECK(r.out == "wrote " + dir + "/sirrt.yaml: 3 obstacles, 3 agents\n");
  const Scenario s = load_scenario(dir + "/sirrt.yaml");
  REQUIRE(s.map.obstacles.size() == 3);
  CHECK(s.map.obstacles[0] == Obstacle::circle(Vec2(20, 20), 3.5));
  CHECK(s.map.obstacles[1] == Obstacle(Vec2(8, 29), Vec2(12, 31)));
  CHECK(s.map.obstacles[2] == Obstacle::circle(Vec2(30, 12), 1.25));
  REQUIRE(s.agents.size() == 3);
  CHECK(s.agents[2].start == Vec2(20, 4));
  CHECK(s.agents[2].goal == Vec2(20, 36));
  CHECK(s.agents[0].radius() == 0.5);
  CHECK(s.agents[0].speed == 0.5);
  check_solves(dir + "/sirrt.yaml", dir);
  // Its conventions are fixed: grid options are refused, not ignored.
  const test::CommandRun cell = cecbs_run("import " + kData + "sirrt.yaml --radius 1");
  CHECK(cell.status == 2);
  CHECK(cell.err.find("--radius applies to grid instances; an SI-RRT* instance is continuous") !=
        std::string::npos);
}

TEST_CASE("cecbs import: bad peer instances exit 2 naming file and line", "[commands][import][errors]") {
  const std::string dir = scratch_dir();
  test::CommandRun r = cecbs_run("import " + kData + "libmrp.yaml " + kData + "ccbs_task.xml");
  CHECK(r.status == 2);
  CHECK(r.err ==
        "error: " + kData +
            "ccbs_task.xml: agents: a libMultiRobotPlanning file holds its own agents; give it alone\n");
  r = cecbs_run("import " + kData + "ccbs_map.xml " + kData + "libmrp.yaml");
  CHECK(r.status == 2);
  CHECK(r.err.rfind("error: " + kData + "libmrp.yaml:1: xml: not well-formed XML", 0) == 0);
  // A cecbs scenario needs no import, and is told so.
  r = cecbs_run("import " + std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml");
  CHECK(r.status == 2);
  CHECK(r.err ==
        "error: " + std::string(CECBS_SOURCE_DIR) +
            "/data/star3.yaml:14:11: defaults: this is a cecbs scenario already (libMultiRobotPlanning "
            "has no 'defaults'): give it to solve, validate or render as it is; import converts grid "
            "instances\n");
  // Random agents on a CCBS map, as for a MovingAI map.
  r = cecbs_run("import " + kData + "ccbs_map.xml --agents 2 --seed 3 -q -o " + dir + "/random.yaml");
  CHECK(r.status == 0);
  CHECK(load_scenario(dir + "/random.yaml").agents.size() == 2);
}
