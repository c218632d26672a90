// Cars (kinematics.hpp): the scenario and solution formats, and the
// validator's car rules and exact checks along arcs.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <string>

#include "../support/scenario_error.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "cecbs/free_space/car_curve.hpp"

using namespace cecbs;

namespace {

constexpr double kPi = std::numbers::pi;

std::string scene(const std::string& agents, const std::string& obstacles = "[]") {
  return "map:\n  bounds: [[0, 0], [100, 100]]\n  obstacles: " + obstacles + "\nagents:\n" + agents;
}

const std::string kCar =
    "  - {name: c0, start: [10, 10, 0], goal: [40, 40, 90], shape: {type: polygon, vertices: [[3, -1], [3, "
    "1], "
    "[-1, 1], [-1, -1]]}, speed: 1, kinematics: {type: car, turning_radius: 5, reverse: true}}\n";

Solution plan_of(const std::vector<std::pair<std::string, Trajectory>>& plans) {
  Solution s;
  s.status = Status::Solved;
  for (const auto& [name, tr] : plans) s.agents.push_back({name, tr, std::nullopt, {}, true});
  s.update_costs(Objective::Flowtime);
  return s;
}

std::vector<Violation> violations(const Scenario& sc, const Solution& sol) {
  return validate_plan(sc, sol).violations;
}

std::string only_message(const Scenario& sc, const Solution& sol, Violation::Kind kind) {
  const std::vector<Violation> v = violations(sc, sol);
  for (const Violation& x : v)
    if (x.kind == kind) return x.message;
  std::string all;
  for (const Violation& x : v) all += x.message + "\n";
  FAIL("no violation of that kind; got:\n" << all);
  return "";
}

Trajectory curve_plan(const Agent& a, double radius, bool reverse, double speed) {
  const Pose from{a.start, a.start_theta};
  const Pose to{a.goal, a.goal_theta.value_or(0.0)};
  return car_trajectory(shortest_car_curve(from, to, radius, reverse), speed);
}

}  // namespace

TEST_CASE("a car scenario reads its kinematics and headings and writes them back", "[car]") {
  const Scenario sc = parse_scenario(scene(kCar), "s.yaml");
  REQUIRE(sc.agents.size() == 1);
  const Agent& a = sc.agents[0];
  CHECK(a.is_car());
  CHECK(a.has_heading());
  CHECK(a.kinematics.turning_radius == 5.0);
  CHECK(a.kinematics.reverse);
  CHECK(a.start_theta == 0.0);
  REQUIRE(a.goal_theta);
  CHECK(*a.goal_theta == Approx(kPi / 2));
  const Scenario back = parse_scenario(scenario_to_yaml(sc), "back.yaml");
  CHECK(back.agents[0].kinematics == a.kinematics);
  CHECK(back.agents[0].start_theta == a.start_theta);
  CHECK(*back.agents[0].goal_theta == *a.goal_theta);
  // A goal without a heading: any heading there; defaults apply kinematics too.
  const Scenario any = parse_scenario(
      "map: {bounds: [[0, 0], [50, 50]]}\ndefaults: {radius: 1, speed: 2, kinematics: {type: car, "
      "turning_radius: 2}}\n"
      "agents:\n  - {name: a, start: [5, 5, 45], goal: [40, 40]}\n",
      "d.yaml");
  CHECK(any.agents[0].is_car());
  CHECK_FALSE(any.agents[0].kinematics.reverse);
  CHECK_FALSE(any.agents[0].goal_theta);
}

TEST_CASE("car kinematics errors name the file, line and field", "[car][reject]") {
  const std::string pre =
      "  - {name: c, start: [10, 10, 0], goal: [40, 40], radius: 1, speed: 1, kinematics: ";
  CHECK(test::scenario_error(scene(pre + "{type: car}}\n")) ==
        "s.yaml:5:84: agents[0].kinematics: missing key 'turning_radius'");
  CHECK(test::scenario_error(scene(pre + "{type: tank, turning_radius: 1}}\n")) ==
        "s.yaml:5:91: agents[0].kinematics.type: unknown kinematics type 'tank' (expected holonomic or car)");
  CHECK(test::scenario_error(scene(pre + "{type: car, turning_radius: 0}}\n")) ==
        "s.yaml:5:112: agents[0].kinematics.turning_radius: turning_radius must be > 0 (got 0)");
  CHECK(test::scenario_error(scene(pre + "{type: car, turning_radius: 1, reverse: yes}}\n")) ==
        "s.yaml:5:124: agents[0].kinematics.reverse: expected true or false, got 'yes'");
  CHECK(test::scenario_error(scene(pre + "{type: car, turning_radius: 1, revers: true}}\n"))
            .find("agents[0].kinematics.revers: unknown key 'revers' (did you mean 'reverse'?)") !=
        std::string::npos);
  CHECK(test::scenario_error(scene(pre + "{type: holonomic, turning_radius: 1}}\n")) ==
        "s.yaml:5:118: agents[0].kinematics.turning_radius: 'turning_radius' applies only to kinematics of "
        "type car");
  CHECK(test::scenario_error(scene("  - {name: c, start: [10, 10], goal: [40, 40], radius: 1, speed: 1, "
                                   "kinematics: {type: car, turning_radius: 1}}\n")) ==
        "s.yaml:5:22: agents[0].start: a car starts at a heading: give start as [x, y, heading in degrees]");
  CHECK(test::scenario_error(
            scene("  - {name: c, start: [10, 10, 0], goal: [40, 40], shape: {type: box, size: [2, "
                  "1]}, heading: fixed, speed: 1, kinematics: {type: car, turning_radius: 1}}\n"))
            .find("agents[0].heading: a car takes no heading (a car's heading is the tangent of its path") !=
        std::string::npos);
  CHECK(test::scenario_error(
            scene("  - {name: c, start: [10, 10], goal: [40, 40, 90], radius: 1, speed: 1}\n")) ==
        "s.yaml:5:38: agents[0].goal: a heading in goal ([x, y, degrees]) applies only to a car (kinematics: "
        "{type: car, turning_radius: R})");
  // A car's body at its start heading must be clear: the box reaches x = 13.
  CHECK(
      test::scenario_error(scene(kCar, "[{min: [12.5, 5], max: [20, 9.5]}]")).find("agents[0].start: body") !=
      std::string::npos);
}

TEST_CASE("shortest car curves are valid car plans, forward and in reverse", "[car]") {
  const Scenario sc = parse_scenario(scene(kCar), "s.yaml");
  const Agent& a = sc.agents[0];
  for (const bool reverse : {false, true}) {
    const Solution sol = plan_of({{"c0", curve_plan(a, 5.0, reverse, 1.0)}});
    const ValidationReport r = validate_plan(sc, sol);
    INFO((r.valid() ? std::string() : r.violations.front().message));
    CHECK(r.valid());
    // Written and read back: the same arcs, still valid.
    const Solution back = parse_solution(solution_to_yaml(sol), "sol.yaml");
    REQUIRE(back.agents.size() == 1);
    CHECK(back.agents[0].trajectory.follows_arcs());
    CHECK(back.agents[0].trajectory.points().size() == sol.agents[0].trajectory.points().size());
    CHECK(validate_plan(sc, back).valid());
  }
}

TEST_CASE("the validator rejects what a car cannot drive", "[car][reject]") {
  const Scenario sc = parse_scenario(scene(kCar), "s.yaml");
  const Agent& a = sc.agents[0];
  SECTION("a kink: a sideways step") {
    const Trajectory kink(
        {{{10, 10}, 0.0, 0.0}, {{40, 10}, 30.0, 0.0}, {{40, 40}, 60.0, 0.0}, {{40, 40}, 60.0, kPi / 2}},
        Trajectory::Segments::Arcs);
    CHECK(only_message(sc, plan_of({{"c0", kink}}), Violation::Kind::CarMotion) ==
          "agent 'c0' (car): moves 90 deg off its heading 0 deg (a kink or a sideways step: a car moves only "
          "along "
          "its heading) at (40, 10) t=30");
  }
  SECTION("a turn in place") {
    const Trajectory spin({{{10, 10}, 0.0, 0.0},
                           {{10, 10}, 2.0, kPi / 4},
                           {{40, 40}, 50.0, kPi / 4},
                           {{40, 40}, 52.0, kPi / 2}},
                          Trajectory::Segments::Arcs);
    CHECK(only_message(sc, plan_of({{"c0", spin}}), Violation::Kind::CarMotion) ==
          "agent 'c0' (car): turns in place by 45 deg (a car turns only while it drives) at (10, 10) t=0");
  }
  SECTION("too fast") {
    CHECK(only_message(sc, plan_of({{"c0", curve_plan(a, 5.0, true, 2.0)}}), Violation::Kind::TooFast)
              .find("speed 2 exceeds 1") != std::string::npos);
  }
  SECTION("tighter than the turning radius") {
    CHECK(only_message(sc, plan_of({{"c0", curve_plan(a, 2.0, true, 1.0)}}), Violation::Kind::CarMotion)
              .find("tighter than its turning radius 5") != std::string::npos);
  }
  SECTION("straight segments are not a car's schedule") {
    const Trajectory straight({{{10, 10}, 0.0, 0.0}, {{40, 40}, 50.0, kPi / 2}});
    CHECK(only_message(sc, plan_of({{"c0", straight}}), Violation::Kind::MalformedSchedule) ==
          "agent 'c0': is a car, but its schedule is straight segments (a car's schedule gives each piece's "
          "curvature and gear)");
  }
  SECTION("the wrong start heading") {
    const Scenario turned = parse_scenario(scene(kCar), "s.yaml");
    Trajectory tr = curve_plan(a, 5.0, true, 1.0);
    std::vector<TimedPoint> pts = tr.points();
    for (TimedPoint& q : pts) q.theta += 2.0 * kPi;  // the same heading, once round: fine
    CHECK(validate_plan(turned, plan_of({{"c0", Trajectory(pts, Trajectory::Segments::Arcs)}})).valid());
    const CarCurve off = shortest_car_curve({a.start, 0.5}, {a.goal, kPi / 2}, 5.0, true);
    CHECK(only_message(turned, plan_of({{"c0", car_trajectory(off, 1.0)}}), Violation::Kind::CarMotion)
              .find("starts at heading 28.6478897") != std::string::npos);
  }
}

TEST_CASE("a forward-only car may not reverse", "[car][reject]") {
  std::string forward = kCar;
  forward.replace(forward.find("reverse: true"), 13, "reverse: false");
  const Scenario sc = parse_scenario(scene(forward), "s.yaml");
  // Straight back, then on to the goal: the Reeds-Shepp curve reverses first.
  const Agent& a = sc.agents[0];
  const CarCurve back =
      shortest_car_curve({a.start, 0.0}, {a.start - Vec2(0, 0) + Vec2(-5, 0), 0.0}, 5.0, true);
  REQUIRE(back.reverses());
  CarCurve whole = back;
  const CarCurve on = shortest_car_curve(back.end(), {a.goal, kPi / 2}, 5.0, false);
  whole.pieces.insert(whole.pieces.end(), on.pieces.begin(), on.pieces.end());
  CHECK(
      only_message(sc, plan_of({{"c0", car_trajectory(whole, 1.0)}}), Violation::Kind::CarMotion) ==
      "agent 'c0' (car): drives backwards, but may not reverse (kinematics: reverse: false) at (10, 10) t=0");
  CHECK(validate_plan(sc, plan_of({{"c0", curve_plan(a, 5.0, false, 1.0)}})).valid());
}

TEST_CASE("a car's body is checked along its arc, not its chord", "[car]") {
  // A quarter turn of radius 10 from (10, 10) heading +x to (20, 20) heading
  // +y bulges to (17.07, 12.93); the chord passes 4.1 away from there.
  const std::string disk_car =
      "  - {name: c0, start: [10, 10, 0], goal: [20, 20, 90], radius: 0.5, speed: 1, kinematics: {type: car, "
      "turning_radius: 10}}\n";
  const Trajectory arc =
      car_trajectory(shortest_car_curve({Vec2(10, 10), 0.0}, {Vec2(20, 20), kPi / 2}, 10.0, false), 1.0);
  REQUIRE(arc.size() == 2);
  const Scenario open = parse_scenario(scene(disk_car), "s.yaml");
  CHECK(validate_plan(open, plan_of({{"c0", arc}})).valid());
  const Scenario pillar =
      parse_scenario(scene(disk_car, "[{type: circle, center: [17.0711, 12.9289], radius: 0.3}]"), "s.yaml");
  CHECK(only_message(pillar, plan_of({{"c0", arc}}), Violation::Kind::ObstacleContact)
            .find("touches obstacle 0") != std::string::npos);
  // The same pillar beside the chord's midpoint is clear of the arc.
  const Scenario beside =
      parse_scenario(scene(disk_car, "[{type: circle, center: [15, 15], radius: 0.3}]"), "s.yaml");
  CHECK(validate_plan(beside, plan_of({{"c0", arc}})).valid());
}

TEST_CASE("cars are checked against every other agent along their arcs", "[car]") {
  // c0 turns left through the bulge at (17.07, 12.93) at t = 7.85; the disk
  // d waits there until t = 8 and then leaves: contact. Leaving at t = 5 instead, it is gone in time.
  const std::string agents =
      "  - {name: c0, start: [10, 10, 0], goal: [20, 20, 90], radius: 0.5, speed: 1, kinematics: {type: car, "
      "turning_radius: 10}}\n"
      "  - {name: d, start: [17.0711, 12.9289], goal: [17.0711, 1], radius: 0.5, speed: 1}\n";
  const Scenario sc = parse_scenario(scene(agents), "s.yaml");
  const Trajectory arc =
      car_trajectory(shortest_car_curve({Vec2(10, 10), 0.0}, {Vec2(20, 20), kPi / 2}, 10.0, false), 1.0);
  const auto leave_at = [](double t) {
    return Trajectory({{{17.0711, 12.9289}, 0.0}, {{17.0711, 12.9289}, t}, {{17.0711, 1}, t + 11.9289}});
  };
  Solution late = plan_of({{"c0", arc}, {"d", leave_at(8.0)}});
  late.agents[1].has_heading = false;
  const ValidationReport r = validate_plan(sc, late);
  REQUIRE_FALSE(r.valid());
  REQUIRE(r.first_conflict);
  CHECK(r.first_conflict->t_enter == Approx(7.85 - 1.0).margin(0.3));
  CHECK(r.violations.front().message.find("agents 'c0' and 'd' touch at t=") == 0);
  Solution early = plan_of({{"c0", arc}, {"d", leave_at(2.0)}});
  early.agents[1].has_heading = false;
  CHECK(validate_plan(sc, early).valid());
  // A car that waits at its start for 5 is run into by the one behind it.
  const std::string two =
      "  - {name: a, start: [10, 10, 0], goal: [20, 20, 90], radius: 0.5, speed: 1, kinematics: {type: car, "
      "turning_radius: 10}}\n"
      "  - {name: b, start: [8, 10, 0], goal: [20, 30, 90], radius: 0.5, speed: 1, kinematics: {type: car, "
      "turning_radius: 10}}\n";
  const Scenario pair = parse_scenario(scene(two), "s.yaml");
  const CarCurve follow = shortest_car_curve({Vec2(8, 10), 0.0}, {Vec2(20, 30), kPi / 2}, 10.0, false);
  std::vector<TimedPoint> waits =
      car_trajectory(shortest_car_curve({Vec2(10, 10), 0.0}, {Vec2(20, 20), kPi / 2}, 10.0, false), 1.0, 5.0)
          .points();
  waits.insert(waits.begin(), TimedPoint{Vec2(10, 10), 0.0, 0.0});
  const Solution chase =
      plan_of({{"a", Trajectory(waits, Trajectory::Segments::Arcs)}, {"b", car_trajectory(follow, 1.0)}});
  const ValidationReport hit = validate_plan(pair, chase);
  REQUIRE_FALSE(hit.valid());
  REQUIRE(hit.first_conflict);
  // Contact where the centres come 1 apart (about t = 1), not before.
  const double t = hit.first_conflict->t_enter;
  const Trajectory& ta = chase.agents[0].trajectory;
  const Trajectory& tb = chase.agents[1].trajectory;
  CHECK((ta.position_at(t) - tb.position_at(t)).norm() == Approx(1.0).margin(1e-6));
  for (int k = 0; k < 100; ++k)
    CHECK((ta.position_at(t * k / 100.0) - tb.position_at(t * k / 100.0)).norm() > 1.0);
  const Solution apart = plan_of({{"a", arc}, {"b", car_trajectory(follow, 1.0)}});
  CHECK(validate_plan(pair, apart).valid());
}

TEST_CASE("a car's stated pieces must match its points", "[car][reject]") {
  const Scenario sc = parse_scenario(scene(kCar), "s.yaml");
  const Solution sol = plan_of({{"c0", curve_plan(sc.agents[0], 5.0, true, 1.0)}});
  const std::string text = solution_to_yaml(sol);
  // The first piece that turns: its stated curvature, half as large again.
  std::size_t at = text.find("curvature: ");
  while (at != std::string::npos && text.compare(at + 11, 2, "0,") == 0)
    at = text.find("curvature: ", at + 1);
  REQUIRE(at != std::string::npos);
  const std::size_t end = text.find(',', at);
  const double stated = std::stod(text.substr(at + 11, end - at - 11));
  CHECK(std::abs(stated) == Approx(0.2));
  std::string bad_curvature = text;
  bad_curvature.replace(at + 11, end - at - 11, std::to_string(1.5 * stated));
  CHECK_THROWS_WITH(
      parse_solution(bad_curvature, "bad.yaml"),
      Catch::Contains("does not match the points: the arc from here to the next point has curvature"));
  std::string bad_gear = text;
  const std::size_t g = bad_gear.find("gear: forward");
  REQUIRE(g != std::string::npos);
  bad_gear.replace(g, 13, "gear: reverse");
  CHECK_THROWS_WITH(parse_solution(bad_gear, "bad.yaml"),
                    Catch::Contains("gear reverse does not match the points"));
  std::string odd_gear = text;
  odd_gear.replace(g, 13, "gear: drive");
  CHECK_THROWS_WITH(parse_solution(odd_gear, "bad.yaml"),
                    Catch::Contains("unknown gear 'drive' (expected forward, reverse or stop)"));
}

TEST_CASE("first_schedule_contact agrees with the exact disk conflict on straight schedules", "[car]") {
  const Body d = Body::disk(1.0);
  const Trajectory a = Trajectory::from_polyline({{0, 0}, {10, 0}}, 1.0);
  const Trajectory b = Trajectory::from_polyline({{10, 0}, {0, 0}}, 1.0);
  const auto t = first_schedule_contact(d, a, d, b);
  REQUIRE(t);
  // Exact: the centres are 2 apart at t = 4.
  CHECK(*t == Approx(4.0).margin(1e-5));
  CHECK(*t <= 4.0);
  const Trajectory c = Trajectory::from_polyline({{0, 5}, {10, 5}}, 1.0);
  CHECK_FALSE(first_schedule_contact(d, a, d, c));
}

TEST_CASE("a car already at its goal has a schedule of one point, before and after a file", "[car]") {
  const Scenario sc = parse_scenario(scene("  - {name: c0, start: [10, 10, 30], goal: [10, 10, 30], radius: "
                                           "1, speed: 1, kinematics: {type: car, "
                                           "turning_radius: 2}}\n"),
                                     "s.yaml");
  const Pose here{Vec2(10, 10), sc.agents[0].start_theta};
  const Trajectory stay = car_trajectory(shortest_car_curve(here, here, 2.0, false), 1.0);
  REQUIRE(stay.size() == 1);
  const Solution sol = plan_of({{"c0", stay}});
  CHECK(validate_plan(sc, sol).valid());
  const Solution back = parse_solution(solution_to_yaml(sol), "sol.yaml");
  CHECK_FALSE(back.agents[0].trajectory.follows_arcs());
  CHECK(validate_plan(sc, back).valid());
}
