// The scenario checks of what code builds (core/scenario_check.hpp): each
// problem named with its field, agent and obstacle.
#include <catch2/catch.hpp>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/scenario_check.hpp"

using namespace cecbs;

TEST_CASE("find_scenario_problems names each problem, its agent and obstacle", "[scenario_check]") {
  Scenario s;
  s.map.bounds = Rect{{0, 0}, {10, 10}};
  s.map.obstacles = {Rect{{4, 4}, {6, 6}}};
  auto agent = [](const char* name, Vec2 start, Vec2 goal) {
    return Agent{name, start, goal, Body::disk(1.0), 1.0};
  };
  s.agents = {agent("a", {1, 5}, {1, 1}), agent("b", {3, 5}, {1, 3.5}), agent("c", {7.5, 5}, {8, 1}),
              agent("d", {8.5, 5}, {8, 9})};
  const auto problems = find_scenario_problems(s);
  REQUIRE(problems.size() == 2);
  CHECK(problems[0].field == "agents[1].start");
  CHECK(problems[0].agent == 1);
  CHECK(problems[0].obstacle == 0);
  CHECK(problems[1].field == "agents[3].start");
  CHECK(problems[1].agent == 3);
  CHECK(problems[1].obstacle == -1);
  CHECK_THROWS_WITH(check_scenario(s),
                    Catch::StartsWith("check_scenario: 2 problems; agents[1].start: body (r=1)"));

  s.agents[1].start = {2.999, 5.5};  // 1.001 from the obstacle, 2.06 from a
  s.agents[3].start = {9, 7};
  CHECK(find_scenario_problems(s).empty());
  CHECK_NOTHROW(check_scenario(s));

  Scenario built;  // what code can build but no file can say
  built.map.bounds = Rect{{0, 0}, {10, 10}};
  built.agents = {agent("", {5, 5}, {5, 5}), agent("x", {2, 2}, {8, 8})};
  built.agents[1].speed = -1.0;
  const auto more = find_scenario_problems(built);
  REQUIRE(more.size() == 2);
  CHECK(more[0].message == "agent name is empty");
  CHECK(more[1].message == "speed must be finite and > 0 (got -1)");
  CHECK(find_scenario_problems(Scenario{}).size() == 2);  // empty bounds, no agents
}
