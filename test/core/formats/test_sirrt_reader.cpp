#include <catch2/catch.hpp>

#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/sirrt_reader.hpp"

using namespace cecbs;

namespace {

// An instance in SI-RRT*'s benchmark layout (written here; block lists as its files are).
const std::string kInstance = R"(agentNum: 2
goalPoints:
- - 35.5
  - 4.25
- - 5
  - 35
obstacles:
- center:
  - 20
  - 20
  radius: 3.5
- center: [10, 30]
  width: 4
  height: 2
startPoints:
- - 4.5
  - 4.5
- - 35
  - 35
)";

std::string error_of(const std::string& text) {
  try {
    parse_sirrt_instance(text, "i.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

}  // namespace

TEST_CASE("SI-RRT* instances are told by the top-level keys of the parsed YAML", "[sirrt_reader]") {
  // Flow style and quoted keys are the same mapping as the block layout.
  CHECK(looks_like_sirrt_instance("{agentNum: 1, startPoints: [[1, 1]], goalPoints: [[3, 3]]}\n"));
  CHECK(looks_like_sirrt_instance("\"startPoints\": [[1, 1]]\n"));
  // A key at the start of a line that is not one of the top-level mapping's
  // (inside a string, after the first line of a flow mapping), or a key of a
  // mapping in a list. The texts are YAML: the reader refuses their keys, not
  // their syntax.
  for (const std::string text :
       {"map:\n  dimensions: [4, 4]\nagents: []\nnote: \"two\nstartPoints: lines\"\n",
        "map: {dimensions: [4, 4],\nagentNum: 2}\nagents: []\n"}) {
    INFO(text);
    CHECK_FALSE(looks_like_sirrt_instance(text));
    CHECK(error_of(text).find("unknown key 'map'") != std::string::npos);
  }
  CHECK_FALSE(looks_like_sirrt_instance("- startPoints: [[1, 1]]\n"));
  // Not YAML, or no mapping.
  CHECK_FALSE(looks_like_sirrt_instance("startPoints: [[1, 1]\n"));
  CHECK_FALSE(looks_like_sirrt_instance(""));
  CHECK_FALSE(looks_like_sirrt_instance("startPoints\n"));
}

TEST_CASE("SI-RRT* instances: circles and centred boxes exactly, its robots' radius and speed",
          "[sirrt_reader]") {
  CHECK(looks_like_sirrt_instance(kInstance));
  CHECK_FALSE(looks_like_sirrt_instance("map:\n  dimensions: [4, 4]\nagents: []\n"));
  const Scenario s = parse_sirrt_instance(kInstance, "i.yaml");
  CHECK(s.map.bounds.min == Vec2(0, 0));
  CHECK(s.map.bounds.max == Vec2(40, 40));
  REQUIRE(s.map.obstacles.size() == 2);
  CHECK(s.map.obstacles[0] == Obstacle::circle(Vec2(20, 20), 3.5));
  CHECK(s.map.obstacles[1] == Obstacle(Vec2(8, 29), Vec2(12, 31)));
  REQUIRE(s.agents.size() == 2);
  CHECK(s.agents[0].name == "a0");
  CHECK(s.agents[0].start == Vec2(4.5, 4.5));
  CHECK(s.agents[0].goal == Vec2(35.5, 4.25));
  CHECK(s.agents[1].start == Vec2(35, 35));
  for (const Agent& a : s.agents) {
    CHECK(a.radius() == kSiRrtRadius);
    CHECK(a.speed == kSiRrtSpeed);
  }
  const Scenario wide = parse_sirrt_instance(kInstance + "width: 50\nheight: 45\n", "i.yaml");
  CHECK(wide.map.bounds.max == Vec2(50, 45));
}

TEST_CASE("rejected: SI-RRT* instances name the file, line and field", "[sirrt_reader][reject]") {
  CHECK(error_of("agentNum: 3\nstartPoints: [[1, 1]]\ngoalPoints: [[2, 2]]\n") ==
        "i.yaml:2:14: startPoints: 1 points for agentNum 3 robots (SI-RRT* needs one per robot)");
  CHECK(
      error_of("agentNum: 1\nstartPoints: [[1, 1]]\ngoalPoints: [[2, 2]]\nobstacles: [{center: [5, 5]}]\n") ==
      "i.yaml:4:13: obstacles[0]: missing key 'radius' (a circle) or 'width' and 'height' (a box)");
  CHECK(
      error_of("agentNum: 1\nstartPoints: [[1, 1]]\ngoalPoints: [[2, 2]]\n"
               "obstacles: [{center: [5, 5], radius: 1, width: 2}]\n") ==
      "i.yaml:4:13: obstacles[0]: give either 'radius' (a circle) or 'width' and 'height' (a box), not both");
  CHECK(error_of("agentNum: 1\nstartPoints: [[1, 1]]\ngoalPoints: [[2, 2]]\n"
                 "obstacles: [{center: [5, 5], radius: 0}]\n") ==
        "i.yaml:4:38: obstacles[0].radius: radius must be > 0 (got 0)");
  CHECK(error_of("agentNum: 1\nstartPoints: [[1, 1]]\ngoalPoints: [[2, 2]]\nwidth: 40.5\n") ==
        "i.yaml:4:8: width: expected a positive whole number (SI-RRT* reads the width as an integer), got "
        "40.5");
  CHECK(error_of("agentNum: 1\nstartPoints: [[1, 1]]\ngoalPoints: [[2, 2]]\nradius: 1\n")
            .find("radius: unknown key 'radius'") != std::string::npos);
  // A start on an obstacle is named as the instance's point.
  CHECK(error_of("agentNum: 1\nstartPoints: [[5, 5]]\ngoalPoints: [[20, 20]]\n"
                 "obstacles: [{center: [5, 5.5], radius: 1}]\n")
            .find("i.yaml:2:15: startPoints[0]: body (r=0.5) at [5, 5] touches or overlaps map.obstacles[0] "
                  "{type: circle, center: [5, 5.5], radius: 1}") != std::string::npos);
}
