// libMultiRobotPlanning's grid YAML (grid_instance.hpp): the frame (y up), the
// agents' names and cells, and the errors for malformed files.
#include <catch2/catch.hpp>

#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/grid_instance.hpp"
#include "cecbs/formats/scenario_io.hpp"

using namespace cecbs;

namespace {

std::string libmrp_error(const std::string& text) {
  try {
    parse_libmrp_instance(text, "m.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("parse_libmrp_instance accepted:\n" << text);
  return "";
}

}  // namespace

// dimensions [3, 2], y up:     y=1 | . @ . |     file frame: row 0 = y 1
//                              y=0 | s . g |                 row 1 = y 0
TEST_CASE("libMRP: cells are y up, agents keep their names", "[libmrp]") {
  const GridInstance in = parse_libmrp_instance(
      "map:\n  dimensions: [3, 2]\n  obstacles:\n    - [1, 1]\n    - !!python/tuple [1, 1]\n"
      "agents:\n  - name: r1\n    start: [0, 0]\n    goal: [2, 0]\n",
      "m.yaml");
  CHECK(in.grid.width == 3);
  CHECK(in.grid.height == 2);
  CHECK(in.grid.rows == std::vector<std::string>{".@.", "..."});
  REQUIRE(in.tasks.entries.size() == 1);
  CHECK(in.tasks.entries[0].start_y == 1);  // file frame
  CHECK(in.tasks.entries[0].line == 7);
  const Scenario s = import_grid_instance(in, GridImportSettings{});
  REQUIRE(s.agents.size() == 1);
  CHECK(s.agents[0].name == "r1");
  CHECK(s.agents[0].start == Vec2(0.5, 0.5));
  CHECK(s.agents[0].goal == Vec2(2.5, 0.5));
  REQUIRE(s.map.obstacles.size() == 1);
  CHECK(s.map.obstacles[0].box().min == Vec2(1, 1));
  CHECK(s.map.obstacles[0].box().max == Vec2(2, 2));
}

TEST_CASE("libMRP: malformed files name file, line and field", "[libmrp][reject]") {
  const std::string agents = "agents:\n  - {name: a, start: [0, 0], goal: [1, 0]}\n";
  CHECK(libmrp_error("map: {dimensions: [3, 2], obstacles: [[3, 0]]}\n" + agents) ==
        "m.yaml:1:40: map.obstacles[0][0]: expected an integer column 0..2 of the 3 x 2 grid, got 3");
  CHECK(libmrp_error("map: {dimensions: [3, 2], obstacles: [[0, 0.5]]}\n" + agents) ==
        "m.yaml:1:43: map.obstacles[0][1]: expected an integer row 0..1 of the 3 x 2 grid, got 0.5");
  CHECK(libmrp_error("map: {dimensions: [3, 2], obstacles: [{min: [0, 0], max: [1, 1]}]}\n" + agents) ==
        "m.yaml:1:39: map.obstacles[0]: expected a cell [x, y], got a map");
  CHECK(libmrp_error("map: {dimensions: [3]}\n" + agents) ==
        "m.yaml:1:19: map.dimensions: expected [width, height] in cells, got a list of 1 item");
  CHECK(libmrp_error("map: {dimensions: [100000, 100000]}\n" + agents) ==
        "m.yaml:1:19: map.dimensions: a grid of 100000 x 100000 cells is more than the limit of 67108864 "
        "cells");
  CHECK(libmrp_error("map: {dimensions: [3, 2]}\nagents:\n  - {name: a, start: [0, 0]}\n") ==
        "m.yaml:3:5: agents[0]: missing key 'goal'");
  CHECK(libmrp_error("map: {dimensions: [3, 2]}\nagents:\n  - {name: a, start: [0, 0], potentialGoals: "
                     "[[1, 0]]}\n") ==
        "m.yaml:3:46: agents[0].potentialGoals: task assignment (potentialGoals) is not supported: give each "
        "agent one goal");
  CHECK(libmrp_error("map: {dimensions: [3, 2]}\n") == "m.yaml:1:1: missing key 'agents'");
  CHECK(libmrp_error("map: {dimensions: [3, 2], obstacles: [[1, 0]]}\n" + agents) ==
        "m.yaml:3:36: agents[0].goal: cell [1, 0] is an obstacle");
}

TEST_CASE("libMRP: a cecbs scenario is named as one, not as a file with unknown keys", "[libmrp][reject]") {
  const std::string tail = " is a cecbs scenario already (libMultiRobotPlanning has no '";
  const std::string advice =
      "'): give it to solve, validate or render as it is; import converts grid instances";
  CHECK(libmrp_error("map: {bounds: [[0, 0], [10, 10]]}\ndefaults: {radius: 1, speed: 1}\n"
                     "agents: [{name: a, start: [1, 1], goal: [9, 9]}]\n") ==
        "m.yaml:2:11: defaults: this" + tail + "defaults" + advice);
  CHECK(libmrp_error("map: {bounds: [[0, 0], [10, 10]]}\nagents: [{name: a, start: [1, 1], goal: [9, 9], "
                     "radius: 1, speed: 1}]\n") ==
        "m.yaml:1:15: map.bounds: this" + tail + "map.bounds" + advice);
  CHECK(libmrp_error(
            "map: {dimensions: [10, 10]}\nagents: [{name: a, start: [1, 1], goal: [9, 9], speed: 2}]\n") ==
        "m.yaml:2:56: agents[0].speed: this" + tail + "agents[0].speed" + advice);
  CHECK(libmrp_error("map: {dimensions: [3, 2]}\nagents: [{name: a, start: [0, 0], goal: [1, 0]}]\n"
                     "planner: {seed: 1}\n") == "m.yaml:3:10: planner: this" + tail + "planner" + advice);
}

TEST_CASE("libMRP: two agents on one cell, or one name twice, are errors at their line", "[libmrp][reject]") {
  const std::string map = "map: {dimensions: [3, 2]}\nagents:\n";
  const auto import_error = [&](const std::string& agents) -> std::string {
    try {
      import_grid_instance(parse_libmrp_instance(map + agents, "m.yaml"), GridImportSettings{});
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(import_error(
            "  - {name: a, start: [0, 0], goal: [1, 0]}\n  - {name: a, start: [0, 1], goal: [1, 1]}\n") ==
        "m.yaml:4: agents[1].name: duplicate agent name 'a' (also agents[0])");
  CHECK(
      import_error("  - {name: a, start: [0, 0], goal: [1, 0]}\n  - {name: b, start: [0, 1], goal: [1, 1]}\n")
          .empty());
}
