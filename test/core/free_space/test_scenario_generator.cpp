#include <catch2/catch.hpp>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/scenario_generator.hpp"

using namespace cecbs;

// Reachability through the real lower bound is tested in
// test/core/free_space/test_lower_bound.cpp; here the callback is a stand-in whose
// answers the tests control.

namespace {

const ReachabilityCheck kAlways = [](const Map&, const Agent&) { return true; };

GeneratorSettings crowded() {
  GeneratorSettings s;
  s.width = 300;
  s.height = 200;
  s.obstacles = 25;
  s.obstacle_min = 5;
  s.obstacle_max = 40;
  s.agents = 12;
  s.radius_min = 2;
  s.radius_max = 6;
  s.speed = 1.5;
  return s;
}

}  // namespace

TEST_CASE("generated scenarios pass the scenario checks", "[generator]") {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    Rng rng(seed);
    const GeneratorSettings s = crowded();
    const Scenario sc = generate_scenario(s, rng, kAlways);
    INFO("seed " << seed);
    CHECK(find_scenario_problems(sc).empty());
    REQUIRE(sc.agents.size() == 12);
    REQUIRE(sc.map.obstacles.size() == 25);
    CHECK(sc.map.bounds.min == Vec2(0, 0));
    CHECK(sc.map.bounds.max == Vec2(300, 200));
    for (const Rect& o : bounding_boxes(sc.map.obstacles)) {
      CHECK(o.width() >= 5);
      CHECK(o.width() <= 40);
      CHECK(o.height() >= 5);
      CHECK(o.height() <= 40);
      CHECK(o.min.x() >= 0);
      CHECK(o.max.x() <= 300);
      CHECK(o.min.y() >= 0);
      CHECK(o.max.y() <= 200);
    }
    for (const Agent& a : sc.agents) {
      CHECK(a.radius() >= 2);
      CHECK(a.radius() <= 6);
      CHECK(a.speed == 1.5);
    }
    // The YAML text reads back to a scenario that passes the loader's checks too.
    CHECK_NOTHROW(parse_scenario(scenario_to_yaml(sc), "generated.yaml"));
  }
}

TEST_CASE("the same seed gives the same file, another seed another one", "[generator]") {
  const GeneratorSettings s = crowded();
  Rng a(42), b(42), c(43);
  const std::string first = scenario_to_yaml(generate_scenario(s, a, kAlways));
  CHECK(first == scenario_to_yaml(generate_scenario(s, b, kAlways)));
  CHECK(first != scenario_to_yaml(generate_scenario(s, c, kAlways)));
}

namespace {

// The generator's draws as the header states them, each point tested against
// every obstacle and every earlier agent: what the obstacle index must not change.
Scenario scan_everything(const GeneratorSettings& s, Rng& rng) {
  Scenario out;
  out.map.bounds = {Vec2(0, 0), Vec2(s.width, s.height)};
  for (int k = 0; k < s.obstacles; ++k) {
    const double w = uniform(rng, s.obstacle_min, s.obstacle_max),
                 h = uniform(rng, s.obstacle_min, s.obstacle_max);
    const auto [x, y] = uniform_xy(rng, 0.0, s.width - w, 0.0, s.height - h);
    const Vec2 lo(x, y);
    out.map.obstacles.push_back({lo, lo + Vec2(w, h)});
  }
  for (int i = 0; i < s.agents; ++i) {
    Agent a;
    a.name = "a" + std::to_string(i);
    a.speed = s.speed;
    const double r = s.radius_min == s.radius_max ? s.radius_min : uniform(rng, s.radius_min, s.radius_max);
    a.body = Body::disk(r);
    auto draw = [&](Vec2 Agent::*end) {
      for (int k = 0; k < s.max_attempts; ++k) {
        const auto [x, y] = uniform_xy(rng, r, s.width - r, r, s.height - r);
        const Vec2 p(x, y);
        const bool clear = std::none_of(out.map.obstacles.begin(), out.map.obstacles.end(),
                                        [&](const Obstacle& o) { return o.distance(p) <= r; }) &&
                           std::none_of(out.agents.begin(), out.agents.end(),
                                        [&](const Agent& b) { return (b.*end - p).norm() < b.radius() + r; });
        if (clear) return p;
      }
      throw std::runtime_error("no clear point");
    };
    a.start = draw(&Agent::start);
    a.goal = draw(&Agent::goal);
    out.agents.push_back(a);
  }
  return out;
}

}  // namespace

TEST_CASE("the obstacle index changes no draw", "[generator]") {
  // Crowded maps of many sizes of obstacle and agent, where many draws land
  // near obstacles (the bounds are in contact range of none: x and y start at r).
  Rng settings_rng(8);
  int placed = 0;
  for (int trial = 0; trial < 30; ++trial) {
    GeneratorSettings s;
    s.width = uniform(settings_rng, 50.0, 400.0);
    s.height = uniform(settings_rng, 50.0, 400.0);
    s.obstacles = static_cast<int>(uniform_index(settings_rng, 400));
    s.obstacle_min = uniform(settings_rng, 0.1, 5.0);
    s.obstacle_max = s.obstacle_min + uniform(settings_rng, 0.0, 20.0);
    s.agents = 1 + static_cast<int>(uniform_index(settings_rng, 15));
    s.radius_min = uniform(settings_rng, 0.2, 3.0);
    s.radius_max = s.radius_min + uniform(settings_rng, 0.0, 4.0);
    s.max_attempts = 20000;
    INFO("trial " << trial);
    Rng a(static_cast<std::uint64_t>(trial)), b(static_cast<std::uint64_t>(trial));
    auto yaml_or_failure = [](auto&& generate) {
      try {
        return scenario_to_yaml(generate());
      } catch (const std::runtime_error&) {
        return std::string("no placement");
      }
    };
    const std::string indexed = yaml_or_failure([&] { return generate_scenario(s, a, kAlways); });
    CHECK(indexed == yaml_or_failure([&] { return scan_everything(s, b); }));
    placed += indexed != "no placement";
  }
  CHECK(placed >= 20);
}

TEST_CASE("a fixed radius is given to every agent", "[generator]") {
  GeneratorSettings s = crowded();
  s.radius_min = s.radius_max = 4.5;
  Rng rng(3);
  for (const Agent& a : generate_scenario(s, rng, kAlways).agents) CHECK(a.radius() == 4.5);
}

TEST_CASE("pairs the reachability check rejects are drawn again", "[generator]") {
  // Only goals in the right half count as reachable:
  //   +---------+---------+
  //   | starts  | starts  |
  //   | only    | goals   |
  //   +---------+---------+
  GeneratorSettings s = crowded();
  int calls = 0, rejected = 0;
  const ReachabilityCheck right_half = [&](const Map& map, const Agent& a) {
    ++calls;
    const bool ok = a.goal.x() > map.bounds.max.x() / 2.0;
    rejected += !ok;
    return ok;
  };
  Rng rng(5);
  const Scenario sc = generate_scenario(s, rng, right_half);
  for (const Agent& a : sc.agents) CHECK(a.goal.x() > 150);
  CHECK(rejected > 0);
  CHECK(calls == 12 + rejected);
  CHECK(find_scenario_problems(sc).empty());
}

TEST_CASE("an agent that cannot be placed is a clear error", "[generator][errors]") {
  GeneratorSettings s = crowded();
  s.radius_min = s.radius_max = 5;
  s.max_attempts = 7;
  Rng rng(1);
  CHECK_THROWS_WITH(
      generate_scenario(s, rng, [](const Map&, const Agent&) { return false; }),
      "generate: agent a0 (radius 5): no start and goal found in 7 attempts (every goal drawn was "
      "unreachable from its start); use fewer or smaller obstacles or agents, or a larger map");
  // A one-sided check's "no" is not "unreachable", and the message says so.
  CHECK_THROWS_WITH(
      generate_scenario(
          s, rng, [](const Map&, const Agent&) { return false; }, ReachabilityRefusal::NotConfirmed),
      "generate: agent a0 (radius 5): no start and goal found in 7 attempts (no goal drawn could be "
      "confirmed reachable from its start); use fewer or smaller obstacles or agents, or a larger map");
  // One obstacle as large as the map leaves no clear point at all.
  s.width = s.height = s.obstacle_min = s.obstacle_max = 50;
  s.obstacles = 1;
  CHECK_THROWS_WITH(generate_scenario(s, rng, kAlways),
                    "generate: agent a0 (radius 5): no start and goal found in 7 attempts (no clear start "
                    "position); use fewer or smaller obstacles or agents, or a larger map");
}

TEST_CASE("generator settings reject nonsense with the value named", "[generator][errors]") {
  auto error = [](auto&& change) -> std::string {
    GeneratorSettings s;
    change(s);
    try {
      s.validate();
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "";
  };
  CHECK(error([](GeneratorSettings&) {}).empty());
  CHECK(error([](GeneratorSettings& s) { s.width = 0; }) ==
        "generate: width must be in [1.0e-12, 1.0e+12] (got 0)");
  CHECK(error([](GeneratorSettings& s) { s.width = 2e12; }) ==
        "generate: width must be in [1.0e-12, 1.0e+12] (got 2.0e+12)");
  CHECK(error([](GeneratorSettings& s) { s.obstacles = -2; }) ==
        "generate: obstacles must be in [0, 1000000] (the scenario reader's limit) (got -2)");
  CHECK(error([](GeneratorSettings& s) { s.obstacles = 100000000; }) ==
        "generate: obstacles must be in [0, 1000000] (the scenario reader's limit) (got 1.0e+08)");
  CHECK(error([](GeneratorSettings& s) { s.obstacle_max = 5; }) ==
        "generate: obstacle_max must be finite and >= obstacle_min = 10 (got 5)");
  CHECK(error([](GeneratorSettings& s) { s.obstacle_max = 600; }) ==
        "generate: obstacle_max must be at most the map's shorter side 540 (got 600)");
  CHECK(error([](GeneratorSettings& s) { s.agents = 0; }) ==
        "generate: agents must be in [1, 100000] (the scenario reader's limit) (got 0)");
  CHECK(error([](GeneratorSettings& s) { s.radius_min = -1; }) ==
        "generate: radius_min must be in [1.0e-12, 1.0e+12] (got -1)");
  CHECK(error([](GeneratorSettings& s) { s.radius_max = 270; }) ==
        "generate: radius_max must be below half the map's shorter side 270 (got 270)");
  CHECK(error([](GeneratorSettings& s) { s.speed = 0; }) ==
        "generate: speed must be in [1.0e-12, 1.0e+12] (got 0)");
  CHECK(error([](GeneratorSettings& s) { s.max_attempts = 0; }) ==
        "generate: max_attempts must be >= 1 (got 0)");
  Rng rng(1);
  CHECK_THROWS_WITH(generate_scenario(GeneratorSettings{}, rng, ReachabilityCheck{}),
                    "generate: no reachability check given");
}

TEST_CASE("obstacle shapes: each name reads back as its shape, other text as none", "[generator]") {
  for (const ObstacleShape shape :
       {ObstacleShape::Box, ObstacleShape::Circle, ObstacleShape::Polygon, ObstacleShape::Mixed}) {
    INFO(obstacle_shape_name(shape));
    CHECK(parse_obstacle_shape(obstacle_shape_name(shape)) == shape);
  }
  CHECK(obstacle_shape_names() == std::vector<std::string>{"box", "circle", "polygon", "mixed"});
  CHECK_FALSE(parse_obstacle_shape("ellipse"));
  CHECK_FALSE(parse_obstacle_shape("Box"));
  CHECK_FALSE(parse_obstacle_shape(""));
}

TEST_CASE("generated obstacles of every shape fit their size range and the map", "[generator]") {
  for (const ObstacleShape shape :
       {ObstacleShape::Box, ObstacleShape::Circle, ObstacleShape::Polygon, ObstacleShape::Mixed}) {
    INFO(obstacle_shape_name(shape));
    GeneratorSettings s = crowded();
    s.obstacles = 40;
    s.obstacle_shape = shape;
    Rng rng(5);
    const Scenario sc = generate_scenario(s, rng, kAlways);
    CHECK(find_scenario_problems(sc).empty());
    REQUIRE(sc.map.obstacles.size() == 40);
    int kinds[3] = {0, 0, 0};
    for (const Obstacle& o : sc.map.obstacles) {
      ++kinds[static_cast<int>(o.kind())];
      const Rect b = o.bounding_box();
      CHECK(b.min.x() >= 0);
      CHECK(b.max.x() <= 300);
      CHECK(b.min.y() >= 0);
      CHECK(b.max.y() <= 200);
      if (o.is_circle()) {
        CHECK(2 * o.radius() >= 5);
        CHECK(2 * o.radius() <= 40);
      }
      if (o.is_polygon()) {
        CHECK(o.vertices().size() >= 3);
        CHECK(o.vertices().size() <= 8);
        CHECK(b.width() <= 40);
        CHECK(b.height() <= 40);
      }
    }
    if (shape == ObstacleShape::Mixed) {
      for (int k : kinds) CHECK(k > 0);
    } else {
      CHECK(kinds[static_cast<int>(shape)] == 40);
    }
    // The same seed gives the same file.
    Rng again(5);
    CHECK(scenario_to_yaml(generate_scenario(s, again, kAlways)) == scenario_to_yaml(sc));
  }
}
