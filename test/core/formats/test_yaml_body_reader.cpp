#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/scenario_io.hpp"

#include "../../support/scenario_error.hpp"

using namespace cecbs;

namespace {

// A 100 x 100 map with one agent whose remaining fields are `fields`.
std::string one_agent(const std::string& fields, const std::string& defaults = "") {
  return "map: {bounds: [[0, 0], [100, 100]]}\n" + defaults +
         "agents:\n  - {name: a, start: [20, 20], goal: [80, 80], speed: 1, " + fields + "}\n";
}

}  // namespace

TEST_CASE("shape: disk, box and polygon, per agent or from defaults", "[scenario_io][shape]") {
  const Scenario s = parse_scenario(R"(map: {bounds: [[0, 0], [100, 100]]}
defaults: {shape: {type: box, size: [6, 2]}, speed: 1}
agents:
  - {name: a, start: [20, 20], goal: [80, 80]}
  - {name: b, start: [20, 80], goal: [80, 20], radius: 3}
  - {name: c, start: [50, 50], goal: [50, 90], shape: {type: disk, radius: 2}}
  - {name: d, start: [80, 50], goal: [10, 50], shape: {type: polygon, vertices: [[2, 0], [-1, 1], [-1, -1]]},
     heading: fixed, theta: 90}
)",
                                    "s.yaml");
  REQUIRE(s.agents.size() == 4);
  CHECK(s.agents[0].body == Body::box(6, 2));
  CHECK(s.agents[0].heading == HeadingMode::Tangent);
  CHECK(s.agents[0].has_heading());
  CHECK(s.agents[1].body == Body::disk(3));  // the agent's radius beats the defaults' shape
  CHECK_FALSE(s.agents[1].has_heading());
  CHECK(s.agents[2].body == Body::disk(2));
  CHECK(s.agents[3].body == Body::polygon({{2, 0}, {-1, 1}, {-1, -1}}));
  CHECK(s.agents[3].heading == HeadingMode::Fixed);
  CHECK(s.agents[3].theta == Approx(std::numbers::pi / 2));
}

TEST_CASE("heading and theta: fixed takes theta in degrees, default 0", "[scenario_io][shape]") {
  const Scenario s = parse_scenario(one_agent("shape: {type: box, size: [4, 2]}, heading: fixed"), "s.yaml");
  CHECK(s.agents[0].heading == HeadingMode::Fixed);
  CHECK(s.agents[0].theta == 0.0);
  const Scenario d = parse_scenario(
      one_agent("shape: {type: box, size: [4, 2]}", "defaults: {heading: fixed, theta: -45}\n"), "s.yaml");
  CHECK(d.agents[0].theta == Approx(-std::numbers::pi / 4));
}

TEST_CASE("rejected: a heading or theta on a disk agent, its own or from defaults",
          "[scenario_io][shape][reject]") {
  const std::string why = " (a disk looks the same at every angle; only box and polygon bodies turn)";
  CHECK(test::scenario_error(one_agent("radius: 1, heading: fixed")) ==
        "s.yaml:3:78: agents[0].heading: a disk agent takes no heading" + why);
  CHECK(test::scenario_error(one_agent("shape: {type: disk, radius: 1}, heading: tangent")) ==
        "s.yaml:3:99: agents[0].heading: a disk agent takes no heading" + why);
  CHECK(test::scenario_error(one_agent(
            "radius: 1", "defaults: {shape: {type: box, size: [4, 2]}, heading: fixed, theta: 10}\n")) ==
        "s.yaml:4:5: agents[0]: a disk agent takes no heading, but defaults.heading applies to it" + why +
            "; give the heading to the shaped agents instead");
  CHECK(test::scenario_error("map: {bounds: [[0, 0], [100, 100]]}\ndefaults: {radius: 1, heading: tangent}\n"
                             "agents:\n  - {name: a, start: [20, 20], goal: [80, 80], speed: 1}\n") ==
        "s.yaml:4:5: agents[0]: a disk agent takes no heading, but defaults.heading applies to it" + why +
            "; give the heading to the shaped agents instead");
}

TEST_CASE("rejected shapes name the field and the rule", "[scenario_io][shape][reject]") {
  CHECK(test::scenario_error(one_agent("radius: 2, shape: {type: disk, radius: 2}")) ==
        "s.yaml:3:76: agents[0].shape: give either 'radius' or 'shape', not both");
  CHECK(test::scenario_error(one_agent("shape: {type: boxx, size: [4, 2]}")) ==
        "s.yaml:3:72: agents[0].shape.type: unknown shape type 'boxx' (expected disk, box or polygon)");
  CHECK(test::scenario_error(one_agent("shape: {type: box, radius: 2}")) ==
        "s.yaml:3:77: agents[0].shape.radius: key 'radius' does not belong to a shape of type box (it takes "
        "'size')");
  CHECK(test::scenario_error(one_agent("shape: {type: box, size: [4, 0]}")) ==
        "s.yaml:3:87: agents[0].shape.size[1]: width must be > 0 (got 0)");
  CHECK(test::scenario_error(one_agent("shape: {type: polygon, vertices: [[1, 0], [-1, -1], [-1, 1]]}")) ==
        "s.yaml:3:91: agents[0].shape.vertices: Body::polygon: vertices are in clockwise order (expected "
        "counter-clockwise)");
  CHECK(test::scenario_error(one_agent("shape: {type: polygon}")) ==
        "s.yaml:3:65: agents[0].shape: missing key 'vertices'");
  CHECK(test::scenario_error(one_agent("shape: {type: disk, radius: 1}, heading: sideways")) ==
        "s.yaml:3:99: agents[0].heading: unknown heading 'sideways' (expected tangent or fixed)");
  CHECK(test::scenario_error(one_agent("shape: {type: disk, radius: 1}, theta: 30")) ==
        "s.yaml:3:97: agents[0].theta: theta requires heading: fixed");
  CHECK(test::scenario_error(one_agent("shape: {type: disk, radius: 1}, heading: tangent, theta: 30")) ==
        "s.yaml:3:115: agents[0].theta: theta requires heading: fixed");
  CHECK(test::scenario_error(
            one_agent("radius: 1", "defaults: {radius: 1, shape: {type: disk, radius: 1}}\n")) ==
        "s.yaml:2:30: defaults.shape: give either 'radius' or 'shape', not both");
}

TEST_CASE("start and goal checks use the outline at a fixed heading, the bounding circle otherwise",
          "[scenario_io][shape]") {
  // A 20 x 2 box at (50, 5): lying along x it fits above the floor y = 0;
  // standing up (theta 90) or free to turn (tangent) it does not.
  //   |      ====o====      |   y = 5
  //   +---------------------+   y = 0
  const std::string box = "shape: {type: box, size: [20, 2]}";
  CHECK_NOTHROW(
      parse_scenario("map: {bounds: [[0, 0], [100, 100]]}\nagents:\n  - {name: a, start: [50, 5], goal: "
                     "[50, 50], speed: 1, " +
                         box + ", heading: fixed, theta: 0}\n",
                     "s.yaml"));
  CHECK(test::scenario_error(
            "map: {bounds: [[0, 0], [100, 100]]}\nagents:\n  - {name: a, start: [50, 5], goal: [50, 50], "
            "speed: 1, " +
            box + ", heading: fixed, theta: 90}\n") ==
        "s.yaml:3:22: agents[0].start: body (polygon(4 vertices, r_bound=10.0499, r_in=1)) at [50, 5] leaves "
        "the "
        "bounds [[0, 0], [100, 100]]");
  CHECK(test::scenario_error(
            "map: {bounds: [[0, 0], [100, 100]]}\nagents:\n  - {name: a, start: [50, 5], goal: [50, 50], "
            "speed: 1, " +
            box + "}\n") ==
        "s.yaml:3:22: agents[0].start: body (polygon(4 vertices, r_bound=10.0499, r_in=1)) at [50, 5] leaves "
        "the "
        "bounds [[0, 0], [100, 100]]");
  // Two fixed boxes side by side 2 apart touch (shaped bodies may not touch).
  CHECK(test::scenario_error(
            "map: {bounds: [[0, 0], [100, 100]]}\ndefaults: {" + box +
            ", heading: fixed, speed: 1}\nagents:\n  - {name: a, start: [50, 5], goal: [50, 50]}\n  - {name: "
            "b, start: [50, 7], goal: [50, 90]}\n") ==
        "s.yaml:5:22: agents[1].start: body (polygon(4 vertices, r_bound=10.0499, r_in=1)) at [50, 7] "
        "overlaps the "
        "start of agents[0] 'a' at [50, 5]: the bodies touch or overlap");
}

TEST_CASE("scenarios with shapes round-trip through scenario_to_yaml", "[scenario_io][shape]") {
  const Scenario s = parse_scenario(R"(map: {bounds: [[0, 0], [100, 100]]}
agents:
  - {name: a, start: [20, 20], goal: [80, 80], speed: 1, shape: {type: box, size: [6, 2]}, heading: fixed, theta: 33.3}
  - {name: b, start: [20, 80], goal: [80, 20], speed: 1, shape: {type: polygon, vertices: [[2, 0], [-1, 1], [-1, -1]]}}
  - {name: c, start: [50, 50], goal: [50, 90], speed: 1, radius: 2}
)",
                                    "s.yaml");
  const Scenario back = parse_scenario(scenario_to_yaml(s), "back.yaml");
  REQUIRE(back.agents.size() == 3);
  for (std::size_t i = 0; i < 3; ++i) {
    CHECK(back.agents[i].body == s.agents[i].body);
    CHECK(back.agents[i].heading == s.agents[i].heading);
    CHECK(back.agents[i].theta == s.agents[i].theta);  // bit for bit, through degrees
  }
}
