#include <catch2/catch.hpp>

#include <numbers>
#include <string>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/clcbs_reader.hpp"
#include "cecbs/formats/scenario_io.hpp"

using namespace cecbs;

namespace {

// An instance in CL-CBS's format (written for this test).
const std::string kInstance =
    "agents:\n"
    "  - start: [10, 10, 0]\n"
    "    name: agent0\n"
    "    goal: [40, 20, -1.57]\n"
    "  - start: [30, 48, 1.57]\n"
    "    name: agent1\n"
    "    goal: [5, 30, 3.14]\n"
    "map:\n"
    "  dimensions: [50, 50]\n"
    "  obstacles:\n"
    "    - [25.5, 25.25]\n"
    "    - [2, 45]\n";

std::string error_of(const std::string& text) {
  try {
    parse_clcbs_instance(text, "cl.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("accepted:\n" << text);
  return "";
}

}  // namespace

TEST_CASE("CL-CBS instances become car scenarios with its car and conventions", "[clcbs]") {
  const double pi = std::numbers::pi;
  const Scenario s = parse_clcbs_instance(kInstance, "cl.yaml");
  CHECK(s.map.bounds.max == Vec2(50, 50));
  REQUIRE(s.map.obstacles.size() == 2);
  CHECK(s.map.obstacles[0] == Obstacle::circle(Vec2(25.5, 25.25), 0.8));
  REQUIRE(s.agents.size() == 2);
  const Agent& a = s.agents[0];
  CHECK(a.name == "agent0");
  CHECK(a.is_car());
  CHECK(a.kinematics == Kinematics::car(3.0, true));
  CHECK(a.body == Body::polygon({Vec2(2, -1), Vec2(2, 1), Vec2(-1, 1), Vec2(-1, -1)}));
  CHECK(a.speed == 1.0);
  // Clockwise yaw: 0 stays 0; -1.57 (a right angle to two decimals) is the heading +pi/2.
  CHECK(a.start_theta == 0.0);
  CHECK_FALSE(std::signbit(a.start_theta));
  REQUIRE(a.goal_theta);
  CHECK(*a.goal_theta == 0.5 * pi);
  CHECK(s.agents[1].start_theta == -0.5 * pi);
  CHECK(*s.agents[1].goal_theta == -pi);
  // agent1 starts square to the top wall, its front 2 below it: touching is in.
  CHECK(s.agents[1].body.outline(s.agents[1].start, s.agents[1].start_theta)[0].y() <= 50.0);
  // It writes as a cecbs scenario that reads back the same.
  const Scenario back = parse_scenario(scenario_to_yaml(s), "back.yaml");
  CHECK(back.agents[1].kinematics == s.agents[1].kinematics);
  CHECK(back.agents[1].start_theta == s.agents[1].start_theta);
}

TEST_CASE("CL-CBS's obstacle point off an empty map is left out", "[clcbs]") {
  std::string text = kInstance;
  const std::string first = "    - [25.5, 25.25]\n";
  text.replace(text.find(first), first.size(), "    - [-1, -1]\n    - [-0.5, 10]\n");
  const Scenario s = parse_clcbs_instance(text, "cl.yaml");
  // (-1, -1) with radius 0.8 lies wholly off the map; (-0.5, 10) reaches into it.
  REQUIRE(s.map.obstacles.size() == 2);
  CHECK(s.map.obstacles[0] == Obstacle::circle(Vec2(-0.5, 10), 0.8));
  CHECK(s.map.obstacles[1] == Obstacle::circle(Vec2(2, 45), 0.8));
}

TEST_CASE("CL-CBS instances are told from libMultiRobotPlanning's by their poses", "[clcbs]") {
  CHECK(looks_like_clcbs_instance(kInstance));
  CHECK_FALSE(
      looks_like_clcbs_instance("map: {dimensions: [3, 3], obstacles: [[1, 1]]}\nagents:\n  - {name: a, "
                                "start: [0, 0], goal: [2, 2]}\n"));
  CHECK_FALSE(looks_like_clcbs_instance("agents: [unclosed"));
  CHECK_FALSE(looks_like_clcbs_instance("startPoints: [[1, 1]]\n"));
}

TEST_CASE("CL-CBS instance errors name the file, line and field", "[clcbs][reject]") {
  CHECK(error_of("map: {dimensions: [50, 50]}\nagents:\n  - {name: a, start: [1, 1], goal: [5, 5, 0]}\n") ==
        "cl.yaml:3:22: agents[0].start: expected a pose [x, y, yaw] of three numbers, got a list of 2 items");
  CHECK(error_of("map: {dimensions: [50, 50]}\nagents:\n  - {name: a, start: [10, 10, 0], gaol: [5, 5, 0]}\n")
            .find("agents[0].gaol: unknown key 'gaol' (did you mean 'goal'?)") != std::string::npos);
  CHECK(error_of(
            "map: {dimensions: [50, -1]}\nagents:\n  - {name: a, start: [10, 10, 0], goal: [5, 5, 0]}\n") ==
        "cl.yaml:1:19: map.dimensions: expected two sizes > 0");
  // A car whose goal pose overlaps a point obstacle's circle: named at its goal.
  CHECK(error_of(
            "map: {dimensions: [50, 50], obstacles: [[48.5, 19.7]]}\nagents:\n  - {name: a, start: [10, 10, "
            "0], goal: [48, 17, -1.57]}\n")
            .find("cl.yaml:3:41: agents[0].goal: body") == 0);
}
