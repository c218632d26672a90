#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <filesystem>
#include <string>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/formats/scenario_io.hpp"

#include "../../support/nested_aliases.hpp"
#include "../../support/scenario_error.hpp"

using namespace cecbs;

namespace {

// A map and one agent, for the tests that break one agent field.
std::string one_agent(const std::string& agent_fields) {
  return "map: {bounds: [[0, 0], [100, 100]]}\nagents:\n  - {" + agent_fields + "}\n";
}

const std::string kValid = R"(# a comment
map:
  bounds: [[0, 0], [100, 100]]
  obstacles:
    - {min: [40, 40], max: [60, 60]}
defaults: {radius: 5, speed: 1}
agents:
  - {name: a0, start: [10, 10], goal: [90, 90]}
  - {name: a1, start: [90, 10], goal: [10, 90], radius: 4, speed: 2.5}
planner: {seed: 7, fit: control_points, s_schedule: [0, 1.5, 10], label: "a b"}
)";

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

}  // namespace

TEST_CASE("a valid scenario is read field by field", "[scenario_io]") {
  const Scenario s = parse_scenario(kValid, "s.yaml");
  CHECK(s.source == "s.yaml");
  CHECK(s.map.bounds.min == Vec2(0, 0));
  CHECK(s.map.bounds.max == Vec2(100, 100));
  REQUIRE(s.map.obstacles.size() == 1);
  CHECK(s.map.obstacles[0].box().min == Vec2(40, 40));
  REQUIRE(s.agents.size() == 2);
  CHECK(s.agents[0].name == "a0");
  CHECK(s.agents[0].body == Body::disk(5.0));  // from defaults
  CHECK(s.agents[0].speed == 1.0);
  CHECK(s.agents[1].start == Vec2(90, 10));
  CHECK(s.agents[1].goal == Vec2(10, 90));
  CHECK(s.agents[1].radius() == 4.0);
  CHECK(s.agents[1].speed == 2.5);
  CHECK(s.find_agent("a1") == 1);
  // planner entries stay raw, with the place of their key
  REQUIRE(s.planner.size() == 4);
  CHECK(s.planner.at("seed").yaml == "7");
  CHECK(s.planner.at("fit").yaml == "control_points");
  CHECK(s.planner.at("s_schedule").yaml == "[0, 1.5, 10]");
  CHECK(s.planner.at("label").yaml == "\"a b\"");
  CHECK(s.planner.at("seed").mark.str() == "s.yaml:10:11");
}

// Names holding what YAML reads as a line break (U+0085, U+2028, U+2029) or
// refuses in a file (C1 controls, U+FFFE): written escaped, read back the same.
TEST_CASE("agent names with YAML's Unicode line breaks and non-printables round-trip", "[scenario_io]") {
  for (const std::string odd : {"\u0085", "\u2028", "\u2029", "\u0090", "\uFFFE"}) {
    Scenario s;
    s.map.bounds = {Vec2(0.0, 0.0), Vec2(10.0, 10.0)};
    Agent a;
    a.name = "a" + odd + "b";
    a.start = Vec2(2.0, 2.0);
    a.goal = Vec2(8.0, 8.0);
    a.body = Body::disk(1.0);
    s.agents.push_back(a);
    const std::string text = scenario_to_yaml(s);
    INFO(text);
    const Scenario back = parse_scenario(text, "odd.yaml");
    REQUIRE(back.agents.size() == 1);
    CHECK(back.agents[0].name == a.name);
    CHECK(scenario_to_yaml(back) == text);
  }
}

TEST_CASE("dimensions [w, h] mean bounds [[0, 0], [w, h]] - obstacles may be absent", "[scenario_io]") {
  const Scenario s = parse_scenario(
      "map: {dimensions: [540, 300]}\nagents: [{name: a, start: [5, 5], goal: [9, 9], radius: 1, speed: "
      "1}]\n",
      "");
  CHECK(s.map.bounds.min == Vec2(0, 0));
  CHECK(s.map.bounds.max == Vec2(540, 300));
  CHECK(s.map.obstacles.empty());
  CHECK(s.planner.empty());
}

TEST_CASE("rejected: unreadable file", "[scenario_io][reject]") {
  CHECK_THROWS_WITH(load_scenario("/nonexistent/dir/s.yaml"),
                    "/nonexistent/dir/s.yaml: cannot read file: No such file or directory");
  CHECK_THROWS_WITH(load_scenario(CECBS_SOURCE_DIR "/data"),
                    CECBS_SOURCE_DIR "/data: cannot read file: it is a directory");
}

TEST_CASE("rejected: YAML syntax error, at its line and column", "[scenario_io][reject]") {
  CHECK(test::scenario_error("map: {dimensions: [10, 10]}\nagents: [{name: a\n") ==
        "s.yaml:3:1: YAML syntax error: end of map flow not found");
  CHECK(test::scenario_error("map:\n  bounds: [[0, 0], [1, 1]]\n bad indent: 1\n").rfind("s.yaml:3:", 0) ==
        0);
  CHECK(test::scenario_error("map: {dimensions: [10, 10]}\nagents:\n\t- {name: a}\n") ==
        "s.yaml:3:1: YAML syntax error: a tab in the indentation (YAML indents with spaces only)");
  // a second document would otherwise be dropped without a word
  CHECK(test::scenario_error("map: {dimensions: [10, 10]}\n---\nagents: []\n") ==
        "s.yaml:3:1: expected one YAML document, found 2");
}

TEST_CASE("rejected: empty document, missing map, missing agents, no agents", "[scenario_io][reject]") {
  CHECK(test::scenario_error("") == "s.yaml: the document is empty (expected a map with 'map' and 'agents')");
  CHECK(test::scenario_error("agents: []\n") == "s.yaml:1:1: missing key 'map'");
  CHECK(test::scenario_error("map: {dimensions: [10, 10]}\n") == "s.yaml:1:1: missing key 'agents'");
  CHECK(test::scenario_error("map: {dimensions: [10, 10]}\nagents: []\n") ==
        "s.yaml:2:9: agents: no agents (the list is empty)");
  CHECK(test::scenario_error("map: {}\nagents: []\n") ==
        "s.yaml:1:6: map: missing key 'bounds' (or 'dimensions')");
}

TEST_CASE("rejected: non-numeric, NaN and infinite numbers", "[scenario_io][reject]") {
  CHECK(test::scenario_error(one_agent("name: a, start: [10, ten], goal: [20, 20], radius: 1, speed: 1")) ==
        "s.yaml:3:27: agents[0].start[1]: expected a number, got 'ten'");
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: .nan, speed: 1")) ==
        "s.yaml:3:56: agents[0].radius: expected a finite number, got NaN ('.nan')");
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: 1, speed: .inf")) ==
        "s.yaml:3:66: agents[0].speed: expected a finite number, got infinity ('.inf')");
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [-.inf, 20], radius: 1, speed: 1")) ==
        "s.yaml:3:39: agents[0].goal[0]: expected a finite number, got infinity ('-.inf')");
  // "inf" and "nan" are strings in YAML, not numbers
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: inf, speed: 1")) ==
        "s.yaml:3:56: agents[0].radius: expected a number, got 'inf'");
  CHECK(
      test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: 1e999, speed: 1")) ==
      "s.yaml:3:56: agents[0].radius: number '1e999' is out of the range of a double");
}

TEST_CASE("rejected: quoted and tagged numbers, which are strings or of another type",
          "[scenario_io][reject]") {
  CHECK(
      test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: 1, speed: \"5\"")) ==
      "s.yaml:3:66: agents[0].speed: expected a number, got the string \"5\" (numbers are not quoted)");
  CHECK(test::scenario_error(
            one_agent("name: a, start: [10, 10], goal: [20, 20], radius: !meters 2, speed: 1")) ==
        "s.yaml:3:56: agents[0].radius: expected a number, got '2' tagged '!meters' (numbers carry no tag)");
  CHECK(test::scenario_error(one_agent("name: a, start: ['10', 10], goal: [20, 20], radius: 1, speed: 1")) ==
        "s.yaml:3:23: agents[0].start[0]: expected a number, got the string \"10\" (numbers are not quoted)");
  CHECK(test::scenario_error("map: {bounds: [[0, 0], [100, !!str 100]]}\nagents: [{name: a, start: [1, 1], "
                             "goal: [2, 2], radius: 0.5, speed: 1}]\n") ==
        "s.yaml:1:30: map.bounds[1][1]: expected a number, got '100' tagged 'tag:yaml.org,2002:str' (numbers "
        "carry no tag)");
  // a quoted name stays a name
  CHECK(parse_scenario(one_agent("name: \"7\", start: [10, 10], goal: [20, 20], radius: 1, speed: 1"), "")
            .agents[0]
            .name == "7");
}

TEST_CASE("rejected: a point that is not two numbers", "[scenario_io][reject]") {
  CHECK(
      test::scenario_error(one_agent("name: a, start: [10, 10, 10], goal: [20, 20], radius: 1, speed: 1")) ==
      "s.yaml:3:22: agents[0].start: a heading in start ([x, y, degrees]) applies only to a car (kinematics: "
      "{type: car, turning_radius: R})");
  CHECK(test::scenario_error(one_agent("name: a, start: 10, goal: [20, 20], radius: 1, speed: 1")) ==
        "s.yaml:3:22: agents[0].start: expected a point [x, y] of two numbers, got '10'");
  CHECK(
      test::scenario_error(one_agent("name: a, start: {x: 1, y: 2}, goal: [20, 20], radius: 1, speed: 1")) ==
      "s.yaml:3:22: agents[0].start: expected a point [x, y] of two numbers, got a map");
  CHECK(test::scenario_error("map: {bounds: [[0, 0]]}\nagents: []\n") ==
        "s.yaml:1:15: map.bounds: expected [[x0, y0], [x1, y1]], got a list of 1 item");
}

TEST_CASE("rejected: radius <= 0, speed <= 0, no radius and no default", "[scenario_io][reject]") {
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: 0, speed: 1")) ==
        "s.yaml:3:56: agents[0].radius: radius must be > 0 (got 0)");
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: -2.5, speed: 1")) ==
        "s.yaml:3:56: agents[0].radius: radius must be > 0 (got -2.5)");
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: 1, speed: 0")) ==
        "s.yaml:3:66: agents[0].speed: speed must be > 0 (got 0)");
  CHECK(test::scenario_error("map: {dimensions: [9, 9]}\ndefaults: {speed: -1}\nagents: []\n") ==
        "s.yaml:2:19: defaults.speed: speed must be > 0 (got -1)");
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], speed: 1")) ==
        "s.yaml:3:5: agents[0]: missing key 'radius' or 'shape' (and no defaults.radius or defaults.shape is "
        "given)");
}

TEST_CASE("rejected: obstacle min > max, bounds min >= max, bad dimensions", "[scenario_io][reject]") {
  const std::string agents = "agents: [{name: a, start: [5, 5], goal: [8, 8], radius: 1, speed: 1}]\n";
  CHECK(test::scenario_error(
            "map:\n  bounds: [[0, 0], [100, 100]]\n  obstacles:\n    - {min: [30, 10], max: [20, 40]}\n" +
            agents) ==
        "s.yaml:4:7: map.obstacles[0]: min [30, 10] exceeds max [20, 40] (an obstacle needs min <= max in x "
        "and y)");
  CHECK(test::scenario_error("map: {bounds: [[0, 0], [100, 0]]}\n" + agents) ==
        "s.yaml:1:15: map.bounds: bounds need min < max in x and y (got [[0, 0], [100, 0]])");
  CHECK(test::scenario_error("map: {dimensions: [0, 10]}\n" + agents) ==
        "s.yaml:1:19: map.dimensions: width and height must be > 0 (got [0, 10])");
  CHECK(test::scenario_error("map: {bounds: [[0, 0], [9, 9]], dimensions: [9, 9]}\n" + agents) ==
        "s.yaml:1:45: map.dimensions: give either 'bounds' or 'dimensions', not both");
}

TEST_CASE("rejected: obstacles given as grid cells or corner lists name the rectangle form",
          "[scenario_io][reject]") {
  const std::string agents = "agents: [{name: a, start: [5, 5], goal: [8, 8], radius: 1, speed: 1}]\n";
  const std::string map = "map:\n  dimensions: [10, 10]\n  obstacles:\n";
  CHECK(test::scenario_error(map + "    - [2, 1]\n" + agents) ==
        "s.yaml:4:7: map.obstacles[0]: expected an obstacle {min: [x0, y0], max: [x1, y1]}, {type: circle, "
        "center: [x, y], "
        "radius: r} or {type: polygon, vertices: [[x, y], ...]}, got a list of 2 "
        "items (a grid cell [x, y]? a grid map such as libMultiRobotPlanning's is converted by `cecbs import "
        "FILE -o scenario.yaml`)");
  CHECK(test::scenario_error(map + "    - {min: [0, 0], max: [1, 1]}\n    - [0, 0, 1, 1]\n" + agents) ==
        "s.yaml:5:7: map.obstacles[1]: expected an obstacle {min: [x0, y0], max: [x1, y1]}, {type: circle, "
        "center: [x, y], "
        "radius: r} or {type: polygon, vertices: [[x, y], ...]}, got a list of 4 "
        "items");
}

// Bounds [[0,0],[100,100]]: an obstacle right of x = 100 blocks nothing (rejected);
// one that only touches the side x = 0 from outside still meets a body touching it.
TEST_CASE("rejected: an obstacle wholly outside the bounds", "[scenario_io][reject]") {
  const std::string agents = "agents: [{name: a, start: [50, 50], goal: [60, 60], radius: 1, speed: 1}]\n";
  const std::string map =
      "map:\n  bounds: [[0, 0], [100, 100]]\n  obstacles:\n    - {min: [40, 0], max: [45, 5]}\n";
  CHECK(
      test::scenario_error(map + "    - {min: [101, 10], max: [120, 40]}\n" + agents) ==
      "s.yaml:5:7: map.obstacles[1]: obstacle [[101, 10], [120, 40]] lies wholly outside the bounds [[0, 0], "
      "[100, 100]] (it could never block an agent)");
  CHECK(test::scenario_error(map + "    - {min: [10, -30], max: [20, -0.5]}\n" + agents) ==
        "s.yaml:5:7: map.obstacles[1]: obstacle [[10, -30], [20, -0.5]] lies wholly outside the bounds [[0, "
        "0], "
        "[100, 100]] (it could never block an agent)");
  CHECK(parse_scenario(map + "    - {min: [-10, 10], max: [0, 20]}\n" + agents, "").map.obstacles.size() ==
        2);
  Scenario built = parse_scenario(map + agents, "");
  built.map.obstacles.push_back(Rect{Vec2(200, 200), Vec2(210, 210)});
  const auto problems = find_scenario_problems(built);
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].field == "map.obstacles[1]");
  CHECK(problems[0].obstacle == 1);
}

// Bounds [[0,0],[100,100]], r = 5:
//   +-----------------+
//   |                 |  (5, 50): touches the left side from inside -> fine
//   o                 |  (4.9, 50): pokes out -> rejected at the start's mark
//   +-----------------+
TEST_CASE("rejected: a start or goal whose body leaves the bounds", "[scenario_io][reject]") {
  CHECK_NOTHROW(
      parse_scenario(one_agent("name: a, start: [5, 50], goal: [95, 95], radius: 5, speed: 1"), ""));
  CHECK(test::scenario_error(one_agent("name: a, start: [4.9, 50], goal: [20, 20], radius: 5, speed: 1")) ==
        "s.yaml:3:22: agents[0].start: body (r=5) at [4.9, 50] leaves the bounds [[0, 0], [100, 100]]");
  CHECK(test::scenario_error(one_agent("name: a, start: [50, 50], goal: [50, 96], radius: 5, speed: 1")) ==
        "s.yaml:3:38: agents[0].goal: body (r=5) at [50, 96] leaves the bounds [[0, 0], [100, 100]]");
}

// Obstacle [[40,40],[60,60]], r = 5: a start at (35, 50) touches its left side
// (distance exactly r), which counts as an overlap; (34, 50) is clear.
//          +-----+
//       o  |     |
//          +-----+
TEST_CASE("rejected: an agent name too long or with a control character", "[scenario_io][reject]") {
  const std::string fields = ", start: [10, 10], goal: [20, 20], radius: 1, speed: 1";
  CHECK_NOTHROW(parse_scenario(one_agent("name: " + std::string(kMaxAgentNameBytes, 'n') + fields), ""));
  CHECK(test::scenario_error(one_agent("name: " + std::string(1025, 'n') + fields)) ==
        "s.yaml:3:12: agents[0].name: agent name is 1025 bytes long (at most 256)");
  CHECK(test::scenario_error(one_agent("name: \"a\\nb\"" + fields)) ==
        "s.yaml:3:12: agents[0].name: agent name holds the control character 0x0a (a name is one line of "
        "text)");
}

TEST_CASE("rejected: a start or goal that touches or overlaps an obstacle", "[scenario_io][reject]") {
  const std::string map =
      "map:\n  bounds: [[0, 0], [100, 100]]\n  obstacles: [{min: [40, 40], max: [60, 60]}]\n";
  CHECK_NOTHROW(parse_scenario(
      map + "agents:\n  - {name: a, start: [34, 50], goal: [90, 90], radius: 5, speed: 1}\n", ""));
  CHECK(test::scenario_error(
            map + "agents:\n  - {name: a, start: [35, 50], goal: [90, 90], radius: 5, speed: 1}\n") ==
        "s.yaml:5:22: agents[0].start: body (r=5) at [35, 50] touches or overlaps map.obstacles[0] "
        "[[40, 40], [60, 60]]");
  CHECK(test::scenario_error(
            map + "agents:\n  - {name: a, start: [10, 10], goal: [50, 50], radius: 5, speed: 1}\n") ==
        "s.yaml:5:38: agents[0].goal: body (r=5) at [50, 50] touches or overlaps map.obstacles[0] "
        "[[40, 40], [60, 60]]");
}

// Two disks r = 5 at distance 10 touch (allowed: only distance < r_i + r_j is an overlap).
TEST_CASE("rejected: two starts or two goals whose bodies overlap", "[scenario_io][reject]") {
  const std::string head = "map: {dimensions: [100, 100]}\ndefaults: {radius: 5, speed: 1}\nagents:\n";
  CHECK_NOTHROW(parse_scenario(head + "  - {name: a, start: [10, 10], goal: [90, 90]}\n" +
                                   "  - {name: b, start: [20, 10], goal: [80, 90]}\n",
                               ""));
  CHECK(test::scenario_error(head + "  - {name: a, start: [10, 10], goal: [90, 90]}\n" +
                             "  - {name: b, start: [19, 10], goal: [80, 90]}\n") ==
        "s.yaml:5:22: agents[1].start: body (r=5) at [19, 10] overlaps the start of agents[0] 'a' at "
        "[10, 10]: distance 9 < r_i + r_j = 10");
  CHECK(test::scenario_error(head + "  - {name: a, start: [10, 10], goal: [90, 90]}\n" +
                             "  - {name: b, start: [50, 10], goal: [90, 85]}\n") ==
        "s.yaml:5:38: agents[1].goal: body (r=5) at [90, 85] overlaps the goal of agents[0] 'a' at "
        "[90, 90]: distance 5 < r_i + r_j = 10");
}

TEST_CASE("rejected: duplicate agent names and repeated keys", "[scenario_io][reject]") {
  const std::string head = "map: {dimensions: [100, 100]}\ndefaults: {radius: 1, speed: 1}\nagents:\n";
  CHECK(test::scenario_error(head + "  - {name: a, start: [10, 10], goal: [90, 90]}\n" +
                             "  - {name: a, start: [50, 10], goal: [50, 90]}\n") ==
        "s.yaml:5:12: agents[1].name: duplicate agent name 'a' (also agents[0])");
  CHECK(test::scenario_error(head + "  - {name: a, start: [10, 10], goal: [90, 90], start: [1, 1]}\n") ==
        "s.yaml:4:48: agents[0].start: duplicate key 'start' (first given at line 4)");
  CHECK(test::scenario_error(head + "  - {name: '', start: [10, 10], goal: [90, 90]}\n") ==
        "s.yaml:4:12: agents[0].name: expected a non-empty scalar, got ''");
  CHECK(test::scenario_error(head + "  - {start: [10, 10], goal: [90, 90]}\n") ==
        "s.yaml:4:5: agents[0]: missing key 'name'");
}

TEST_CASE("rejected: unknown keys at every level, with the nearest known key", "[scenario_io][reject]") {
  const std::string agents = "agents: [{name: a, start: [5, 5], goal: [8, 8], radius: 1, speed: 1}]\n";
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], raduis: 1, speed: 1")) ==
        "s.yaml:3:48: agents[0].raduis: unknown key 'raduis' (did you mean 'radius'?)");
  CHECK(test::scenario_error("map: {dimensions: [9, 9]}\ndefaults: {raduis: 1}\n" + agents) ==
        "s.yaml:2:12: defaults.raduis: unknown key 'raduis' (did you mean 'radius'?)");
  CHECK(test::scenario_error("map: {dimensions: [9, 9], obstacle: []}\n" + agents) ==
        "s.yaml:1:27: map.obstacle: unknown key 'obstacle' (did you mean 'obstacles'?)");
  CHECK(
      test::scenario_error("map: {dimensions: [9, 9], obstacles: [{min: [1, 1], mx: [2, 2]}]}\n" + agents) ==
      "s.yaml:1:53: map.obstacles[0].mx: unknown key 'mx' (did you mean 'max'?)");
  CHECK(test::scenario_error("map: {dimensions: [9, 9]}\nagnets: []\n") ==
        "s.yaml:2:1: agnets: unknown key 'agnets' (did you mean 'agents'?)");
  CHECK(test::scenario_error("map: {dimensions: [9, 9]}\ncolour: red\n") ==
        "s.yaml:2:1: colour: unknown key 'colour' (expected one of: map, defaults, agents, planner)");
}

TEST_CASE("rejected: a solution file given as a scenario is named as one", "[scenario_io][reject]") {
  const std::string said =
      ": this is a solution file, not a scenario (a scenario has 'map' and 'agents'); validate and render "
      "take "
      "the scenario first, then the solution";
  CHECK(test::scenario_error("status: solved\nschedule: {a: [{x: 1, y: 1, t: 0}]}\n") ==
        "s.yaml:1:1: status" + said);
  CHECK(test::scenario_error("schedule: {a: [{x: 1, y: 1, t: 0}]}\n") == "s.yaml:1:1: schedule" + said);
  // A scenario with a stray `status` is a scenario with an unknown key.
  CHECK(test::scenario_error("map: {dimensions: [9, 9]}\nstatus: solved\n") ==
        "s.yaml:2:1: status: unknown key 'status' (expected one of: map, defaults, agents, planner)");
}

TEST_CASE("rejected: wrong node types", "[scenario_io][reject]") {
  CHECK(test::scenario_error("- map\n- agents\n") == "s.yaml:1:1: expected a map, got a list of 2 items");
  CHECK(test::scenario_error("map: [[0, 0], [9, 9]]\nagents: []\n") ==
        "s.yaml:1:6: map: expected a map, got a list of 2 items");
  CHECK(test::scenario_error("map: {dimensions: [9, 9]}\nagents: {a: 1}\n") ==
        "s.yaml:2:9: agents: expected a list, got a map");
  CHECK(test::scenario_error("map: {dimensions: [9, 9], obstacles: {min: [1, 1]}}\n") ==
        "s.yaml:1:38: map.obstacles: expected a list, got a map");
  CHECK(test::scenario_error("map: {dimensions: [9, 9]}\nagents:\n  - a0\n") ==
        "s.yaml:3:5: agents[0]: expected a map, got 'a0'");
  CHECK(test::scenario_error(
            "map: {dimensions: [9, 9]}\nplanner: [seed, 1]\nagents: [{name: a, start: [2, 2], goal: [3, 3], "
            "radius: 1, speed: 1}]\n") == "s.yaml:2:10: planner: expected a map, got a list of 2 items");
}

TEST_CASE("a bad-input file reports its own path", "[scenario_io][reject]") {
  const std::string dir = CECBS_SOURCE_DIR "/test/data/scenarios/";
  CHECK_THROWS_WITH(
      load_scenario(dir + "typo_speed.yaml"),
      dir + "typo_speed.yaml:10:51: agents[1].sped: unknown key 'sped' (did you mean 'speed'?)");
  CHECK_THROWS_WITH(load_scenario(dir + "start_in_obstacle.yaml"),
                    Catch::StartsWith(dir + "start_in_obstacle.yaml:9:") &&
                        Catch::Contains("agents[0].start: body (r=5) at [120, 200] touches or overlaps"));
}

// Bounds [[0,0],[10,10]], obstacle [[4,4],[6,6]], r = 1:
//   a (1, 5) touches the left side from inside (ok); b (3, 5) touches the obstacle;
//   c (7.5, 5) and d (8.5, 5) overlap each other (1 < 2).
TEST_CASE("scenario_to_yaml round-trips through parse_scenario bit for bit", "[scenario_io]") {
  Rng rng(20240611);
  for (int round = 0; round < 20; ++round) {
    Scenario s;
    s.map.bounds =
        Rect{{uniform(rng, -10, 0), uniform(rng, -10, 0)}, {uniform(rng, 900, 1000), 1000.0 / 3.0}};
    for (int k = 0; k < 3; ++k) {
      const Vec2 lo(uniform(rng, 100, 800), uniform(rng, 100, 200));
      s.map.obstacles.push_back(Rect{lo, lo + Vec2(uniform(rng, 1, 50), 0.1 * k)});
    }
    for (int i = 0; i < 4; ++i)
      s.agents.push_back(Agent{"agent " + std::to_string(i), Vec2(20 + 200 * i + uniform01(rng), 20),
                               Vec2(30 + 200 * i, 300 + uniform01(rng)), Body::disk(uniform(rng, 0.1, 9)),
                               uniform(rng, 0.5, 3)});
    s.planner["seed"] = RawSetting{std::to_string(round), {}};
    s.planner["s_schedule"] = RawSetting{"[0, 0.5, 2]", {}};
    s.planner["fit"] = RawSetting{"smoothing", {}};
    const Scenario back = parse_scenario(scenario_to_yaml(s), "round.yaml");
    REQUIRE(find_scenario_problems(s).empty());
    CHECK(same_bits(back.map.bounds.min.x(), s.map.bounds.min.x()));
    CHECK(same_bits(back.map.bounds.max.y(), s.map.bounds.max.y()));
    REQUIRE(back.map.obstacles.size() == s.map.obstacles.size());
    for (std::size_t k = 0; k < s.map.obstacles.size(); ++k) {
      CHECK(back.map.obstacles[k].box().min == s.map.obstacles[k].box().min);
      CHECK(back.map.obstacles[k].box().max == s.map.obstacles[k].box().max);
    }
    REQUIRE(back.agents.size() == s.agents.size());
    for (std::size_t i = 0; i < s.agents.size(); ++i) {
      CHECK(back.agents[i].name == s.agents[i].name);
      CHECK(back.agents[i].start == s.agents[i].start);
      CHECK(back.agents[i].goal == s.agents[i].goal);
      CHECK(back.agents[i].body == s.agents[i].body);
      CHECK(same_bits(back.agents[i].speed, s.agents[i].speed));
    }
    REQUIRE(back.planner.size() == 3);
    for (const auto& [key, raw] : s.planner) CHECK(back.planner.at(key).yaml == raw.yaml);
  }
}

TEST_CASE("every bundled scenario loads, is clean and round-trips", "[scenario_io][data]") {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(CECBS_SOURCE_DIR "/data")) {
    if (entry.path().extension() != ".yaml") continue;
    INFO(entry.path().string());
    const Scenario s = load_scenario(entry.path().string());
    CHECK(s.source == entry.path().string());
    CHECK(find_scenario_problems(s).empty());
    const Scenario back = parse_scenario(scenario_to_yaml(s), "again");
    CHECK(back.agents.size() == s.agents.size());
    ++count;
  }
  CHECK(count >= 8);
  // The 4 x 4 rooms use a quarter of a cell diagonal as radius, sqrt(2)/4, exactly.
  const Scenario room = load_scenario(CECBS_SOURCE_DIR "/data/room4x4_4.yaml");
  REQUIRE(room.agents.size() == 4);
  for (const Agent& a : room.agents) CHECK(a.radius() == std::sqrt(2.0) / 4.0);
}

TEST_CASE("rejected: inputs beyond the limits of core/input_limits.hpp", "[scenario_io][reject][limits]") {
  const std::string valid = one_agent("name: a, start: [10, 10], goal: [20, 20], radius: 1, speed: 1");
  // Nested aliases: a few hundred bytes that would expand to 10^6 nodes.
  const std::string bomb = valid + "planner:\n" + test::nested_aliases(5);
  CHECK(bomb.size() < 600);
  CHECK_THAT(test::scenario_error(bomb),
             Catch::EndsWith(": YAML aliases expand the document to more than " +
                             std::to_string(bomb.size() + limits::kAliasNodeSlack) +
                             " nodes (its size in bytes plus " + std::to_string(limits::kAliasNodeSlack) +
                             "); write repeated parts out instead of nesting aliases (*name)"));
  // One level less is within the budget and reads as before.
  CHECK(parse_scenario(valid + "planner:\n" + test::nested_aliases(3), "s.yaml").planner.size() == 4);
  CHECK(test::scenario_error(one_agent("name: a, start: [1e155, 10], goal: [20, 20], radius: 1, speed: 1")) ==
        "s.yaml:3:23: agents[0].start[0]: number '1e155' exceeds the limit of 1.0e+12 in magnitude (on "
        "coordinates, lengths, speeds, times and angles)");
  CHECK(test::scenario_error("map: {bounds: [[0, 0], [100, 2e12]]}\nagents: []\n") ==
        "s.yaml:1:30: map.bounds[1][1]: number '2e12' exceeds the limit of 1.0e+12 in magnitude (on "
        "coordinates, lengths, speeds, times and angles)");
  CHECK(
      test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: 1e-13, speed: 1")) ==
      "s.yaml:3:56: agents[0].radius: radius 1.0e-13 is below the limit of 1.0e-12 on radii, sizes and "
      "speeds");
  CHECK(
      test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], radius: 1, speed: 1e-300")) ==
      "s.yaml:3:66: agents[0].speed: speed 1.0e-300 is below the limit of 1.0e-12 on radii, sizes and "
      "speeds");
  CHECK(
      test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], speed: 1, shape: {type: box, "
                                     "size: [2, 1e13]}")) ==
      "s.yaml:3:87: agents[0].shape.size[1]: number '1e13' exceeds the limit of 1.0e+12 in magnitude (on "
      "coordinates, lengths, speeds, times and angles)");
  // A polygon of 1001 vertices (on a circle, counter-clockwise and convex).
  std::string vertices;
  for (int k = 0; k < 1001; ++k) {
    const double angle = 2.0 * 3.14159265358979 * k / 1001.0;
    vertices +=
        (k ? ", [" : "[") + std::to_string(std::cos(angle)) + ", " + std::to_string(std::sin(angle)) + "]";
  }
  CHECK(test::scenario_error(one_agent("name: a, start: [10, 10], goal: [20, 20], speed: 1, shape: {type: "
                                       "polygon, vertices: [" +
                                       vertices + "]}")) ==
        "s.yaml:3:91: agents[0].shape.vertices: a list of 1001 vertices, more than the limit of 1000");
  // The same limits hold for obstacles: a polygon's vertices, a circle's centre and radius.
  const std::string agent = "agents: [{name: a, start: [5, 5], goal: [8, 8], radius: 1, speed: 1}]\n";
  CHECK(
      test::scenario_error("map:\n  dimensions: [100, 100]\n  obstacles:\n    - {type: polygon, vertices: [" +
                           vertices + "]}\n" + agent) ==
      "s.yaml:4:33: map.obstacles[0].vertices: a list of 1001 vertices, more than the limit of 1000");
  CHECK(test::scenario_error(
            "map:\n  dimensions: [100, 100]\n  obstacles:\n    - {type: circle, center: [50, 50], "
            "radius: 1e-13}\n" +
            agent) ==
        "s.yaml:4:48: map.obstacles[0].radius: radius 1.0e-13 is below the limit of 1.0e-12 on radii, sizes "
        "and "
        "speeds");
  CHECK(test::scenario_error(
            "map:\n  dimensions: [100, 100]\n  obstacles:\n    - {type: circle, center: [2e12, 50], "
            "radius: 1}\n" +
            agent)
            .find("map.obstacles[0].center[0]: number '2e12' exceeds the limit of 1.0e+12") !=
        std::string::npos);
}

TEST_CASE("obstacles: circles and convex polygons are read, written and read back exactly", "[scenario_io]") {
  const std::string text = R"(map:
  bounds: [[0, 0], [100, 100]]
  obstacles:
    - {min: [10, 10], max: [20, 30]}
    - {type: box, min: [60, 60], max: [61, 70]}
    - {type: circle, center: [50, 50], radius: 8.125}
    - {type: polygon, vertices: [[70, 10], [90, 10], [80, 30.1]]}
agents: [{name: a, start: [5, 5], goal: [95, 95], radius: 1, speed: 1}]
)";
  const Scenario s = parse_scenario(text, "s.yaml");
  REQUIRE(s.map.obstacles.size() == 4);
  CHECK(s.map.obstacles[0] == Obstacle(Vec2(10, 10), Vec2(20, 30)));
  CHECK(s.map.obstacles[1] == Obstacle(Vec2(60, 60), Vec2(61, 70)));
  CHECK(s.map.obstacles[2] == Obstacle::circle(Vec2(50, 50), 8.125));
  CHECK(s.map.obstacles[3] == Obstacle::polygon({{70, 10}, {90, 10}, {80, 30.1}}));
  const std::string written = scenario_to_yaml(s);
  CHECK(written.find("    - {type: circle, center: [50, 50], radius: 8.125}\n") != std::string::npos);
  CHECK(written.find("    - {type: polygon, vertices: [[70, 10], [90, 10], [80, 30.1]]}\n") !=
        std::string::npos);
  const Scenario back = parse_scenario(written, "back.yaml");
  REQUIRE(back.map.obstacles.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) CHECK(back.map.obstacles[k] == s.map.obstacles[k]);
}

TEST_CASE("rejected: bad circles and polygons name the file, line, field and vertex",
          "[scenario_io][reject]") {
  const std::string agents = "agents: [{name: a, start: [5, 5], goal: [8, 8], radius: 1, speed: 1}]\n";
  const std::string map = "map:\n  dimensions: [100, 100]\n  obstacles:\n";
  CHECK(test::scenario_error(map + "    - {type: circle, center: [50, 50], radius: 0}\n" + agents) ==
        "s.yaml:4:48: map.obstacles[0].radius: radius must be > 0 (got 0)");
  CHECK(test::scenario_error(map + "    - {type: circle, center: [50, 50]}\n" + agents) ==
        "s.yaml:4:7: map.obstacles[0]: missing key 'radius'");
  CHECK(
      test::scenario_error(map + "    - {type: polygon, vertices: [[0, 0], [0, 1], [1, 0]]}\n" + agents) ==
      "s.yaml:4:33: map.obstacles[0].vertices: Obstacle::polygon: vertices are in clockwise order (expected "
      "counter-clockwise)");
  CHECK(test::scenario_error(
            map + "    - {type: polygon, vertices: [[0, 0], [2, 0], [1, 0.5], [2, 2], [0, 2]]}\n" + agents) ==
        "s.yaml:4:33: map.obstacles[0].vertices: Obstacle::polygon: not convex at vertex 2 (1, 0.5)");
  CHECK(
      test::scenario_error(map + "    - {type: circle, center: [5, 5], radius: 1, max: [1, 1]}\n" + agents) ==
      "s.yaml:4:49: map.obstacles[0].max: key 'max' does not belong to an obstacle of type circle (it takes "
      "'center' and 'radius')");
  CHECK(test::scenario_error(map + "    - {type: ellipse, center: [5, 5]}\n" + agents) ==
        "s.yaml:4:14: map.obstacles[0].type: unknown obstacle type 'ellipse' (expected box, circle or "
        "polygon)");
  CHECK(test::scenario_error(map + "    - {type: circle, centre: [5, 5], radius: 1}\n" + agents)
            .find("map.obstacles[0].centre: unknown key 'centre'") != std::string::npos);
}
