#include <catch2/catch.hpp>

#include <sstream>
#include <string>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/formats/solution_io.hpp"

using namespace cecbs;

// Hand-made plans for test/data/validator/scene.yaml (sketch in that file):
// two agents of radius 0.5 along y = 1 and y = 9, an obstacle [4,6] x [4,6].
namespace {
const std::string kDir = std::string(CECBS_SOURCE_DIR) + "/test/data/validator/";

ValidationReport check(const std::string& plan, AtGoal at_goal = AtGoal::Park) {
  const Scenario sc = load_scenario(kDir + "scene.yaml");
  const Solution sol = read_solution(kDir + plan);
  return validate_plan(sc, sol, at_goal);
}

bool has(const ValidationReport& r, Violation::Kind kind, const std::string& text) {
  for (const Violation& v : r.violations)
    if (v.kind == kind && v.message.find(text) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_CASE("validator accepts a valid plan", "[validator]") {
  const ValidationReport r = check("valid.yaml");
  CHECK(r.valid());
  CHECK_FALSE(r.first_conflict.has_value());
  CHECK(check("obstacle_clear.yaml").valid());  // 1e-4 of clearance is clearance
}

TEST_CASE("validator catches each kind of violation", "[validator]") {
  using K = Violation::Kind;
  CHECK(has(check("missing_agent.yaml"), K::MissingAgent, "agent 'b' has no schedule"));
  CHECK(has(check("unknown_agent.yaml"), K::UnknownAgent, "unknown agent 'c'"));
  CHECK(has(check("time_decreases.yaml"), K::MalformedSchedule, "time decreases at point 2"));
  CHECK(has(check("wrong_start.yaml"), K::WrongStart, "not at its start (1, 1) t=0"));
  CHECK(has(check("late_start.yaml"), K::WrongStart, "t=1"));
  CHECK(has(check("wrong_goal.yaml"), K::WrongGoal, "not at its goal (9, 1)"));
  CHECK(has(check("too_fast.yaml"), K::TooFast, "speed 2 exceeds 1"));
  CHECK(has(check("out_of_bounds.yaml"), K::OutOfBounds, "leaves the bounds [[0, 0], [10, 10]] at (5, 0.4)"));
  CHECK(has(check("obstacle_touch.yaml"), K::ObstacleContact, "touches obstacle 0 [[4, 4], [6, 6]]"));
  CHECK(has(check("obstacle_through.yaml"), K::ObstacleContact, "touches obstacle 0"));
  CHECK(has(check("cost_mismatch.yaml"), K::CostMismatch, "reported sum_of_costs 17.5 differs"));
}

TEST_CASE("validator finds agent overlaps exactly, parked agents included", "[validator]") {
  const ValidationReport moving = check("agent_overlap.yaml");
  REQUIRE(moving.first_conflict.has_value());
  CHECK(has(moving, Violation::Kind::AgentOverlap, "agents 'a' and 'b' overlap"));
  // b reaches (5, 1.6) at t = 8.41 while a is at (5.41, 1): they came within 1 before that.
  CHECK(moving.first_conflict->t_enter < 8.42);
  CHECK(moving.first_conflict->t_enter > 7.5);

  const ValidationReport parked = check("parked_overlap.yaml");
  CHECK(has(parked, Violation::Kind::AgentOverlap, "agents 'a' and 'b' overlap"));
  REQUIRE(parked.first_conflict.has_value());
  CHECK(parked.first_conflict->t_enter > 8.0);  // after a parked
  CHECK(parked.first_conflict->pos_i.isApprox(Vec2(9, 1)));
  // With agents vanishing at their goals, the parked "overlap" is not one.
  CHECK(check("parked_overlap.yaml", AtGoal::Vanish).valid());
}

// Plans with shaped bodies, written inline: the scenario and solution formats
// with shapes and theta, end to end.
namespace {

ValidationReport check_text(const std::string& scenario, const std::string& plan) {
  return validate_plan(parse_scenario(scenario, "s.yaml"), parse_solution(plan, "p.yaml"));
}

// Two 4 x 2 boxes at a fixed 45 degrees. a stays at (10, 10); b comes down
// x = 11.41421 from y = 20 to `b_end`. Their corners, a's top (0.7071, 2.1213)
// and b's bottom (-0.7071, -2.1213) from the centres, meet when b's centre is
// at y = 10 + 4.2426: the boxes touch only corner to corner there.
//        /\      b
//        \/
//        /\      a
//        \/
std::string corner_scenario() {
  return R"(map: {bounds: [[0, 0], [30, 30]]}
defaults: {shape: {type: box, size: [4, 2]}, heading: fixed, theta: 45, speed: 1}
agents:
  - {name: a, start: [10, 10], goal: [10, 10]}
  - {name: b, start: [11.414213562373095, 20], goal: [11.414213562373095, 16]}
)";
}

std::string corner_plan(double b_end) {
  std::string out =
      "status: solved\nstatistics: {sum_of_costs: " + std::to_string(20 - b_end) + "}\nschedule:\n";
  out += "  a: [{x: 10, y: 10, t: 0, theta: 0.7853981633974483}]\n";
  out +=
      "  b: [{x: 11.414213562373095, y: 20, t: 0, theta: 0.7853981633974483}, {x: 11.414213562373095, y: " +
      std::to_string(b_end) + ", t: " + std::to_string(20 - b_end) + ", theta: 0.7853981633974483}]\n";
  return out;
}

}  // namespace

TEST_CASE("validator flags two rotated boxes that touch only at their corners", "[validator][shape]") {
  const std::string scenario = corner_scenario();
  // b stops with its corner exactly on a's: contact (shaped bodies may not touch).
  std::string touching = corner_plan(14.242640687119286);
  // Goal and scenario must agree: write the goal into the scenario too.
  auto with_goal = [&](double y) {
    std::string s = scenario;
    s.replace(s.find("goal: [11.414213562373095, 16]"), 30,
              "goal: [11.414213562373095, " + std::to_string(y) + "]");
    return s;
  };
  const ValidationReport touch = check_text(with_goal(14.242640687119286), touching);
  CHECK(has(touch, Violation::Kind::AgentOverlap, "agents 'a' and 'b' overlap"));
  REQUIRE(touch.first_conflict);
  CHECK(touch.first_conflict->t_enter == Approx(20 - 14.242640687119286).margin(1e-4));
  // A thousandth higher they are apart (the bounding circles do overlap).
  const ValidationReport apart = check_text(with_goal(14.2436), corner_plan(14.2436));
  INFO((apart.valid() ? "" : apart.violations.front().message));
  CHECK(apart.valid());
}

TEST_CASE("validator checks shaped bodies against obstacles at their headings", "[validator][shape]") {
  // A corridor y in [4, 6] through a wall x in [8, 12]; a 6 x 1 box.
  const std::string scenario =
      R"(map: {bounds: [[0, 0], [20, 10]], obstacles: [{min: [8, 0], max: [12, 4]}, {min: [8, 6], max: [12, 10]}]}
agents:
  - {name: a, start: [4, 5], goal: [16, 5], speed: 1, shape: {type: box, size: [6, 1]}}
)";
  const std::string along =
      "status: solved\nstatistics: {sum_of_costs: 12}\nschedule:\n  a: [{x: 4, y: 5, t: 0, theta: 0}, {x: "
      "16, y: 5, t: 12, theta: 0}]\n";
  CHECK(check_text(scenario, along).valid());
  // Sliding sideways (heading 90 degrees across the motion) breaks the tangent
  // rule and, 6 long across a corridor 2 wide, hits the walls.
  const std::string across =
      "status: solved\nstatistics: {sum_of_costs: 12}\nschedule:\n  a: [{x: 4, y: 5, t: 0, theta: "
      "1.5707963267948966}, {x: 16, y: 5, t: 12, theta: 1.5707963267948966}]\n";
  const ValidationReport r = check_text(scenario, across);
  CHECK(has(r, Violation::Kind::WrongHeading, "tangent heading: off by 90 deg > 10 deg"));
  CHECK(has(r, Violation::Kind::ObstacleContact, "touches obstacle 0 [[8, 0], [12, 4]]"));
  // No theta at all for a body with a heading.
  const std::string bare =
      "status: solved\nstatistics: {sum_of_costs: 12}\nschedule:\n  a: [{x: 4, y: 5, t: 0}, {x: 16, y: 5, t: "
      "12}]\n";
  CHECK(has(check_text(scenario, bare), Violation::Kind::WrongHeading, "the schedule carries no theta"));
  // A turn in zero time, in the open before the wall.
  const std::string snap =
      "status: solved\nstatistics: {sum_of_costs: 12}\nschedule:\n  a: [{x: 4, y: 5, t: 0, theta: 0.5}, {x: "
      "4, y: 5, t: 0, theta: 0}, {x: 16, y: 5, t: 12, theta: 0}]\n";
  CHECK(has(check_text(scenario, snap), Violation::Kind::WrongHeading, "turns by -28.6479 deg in zero time"));
}

TEST_CASE("validator skips the heading of motions under 1e-9 of the body's radius, at any scale",
          "[validator][shape]") {
  // A 6 x 1 box (covering radius 3.04) scaled by f drives along y = 5 f and,
  // on a last segment of 1e-3 (whatever f), turns by 1 rad: that motion has a
  // direction for the box at f = 1 (1e-3 > 3e-9) and none at f = 1e6 (1e-3 <
  // 3e-3).
  auto verdict = [](double f) {
    std::ostringstream sc;
    std::ostringstream plan;
    sc.precision(17);
    plan.precision(17);
    sc << "map: {bounds: [[0, 0], [" << 20 * f << ", " << 10 * f << "]]}\nagents:\n  - {name: a, start: ["
       << 4 * f << ", " << 5 * f << "], goal: [" << 16 * f << ", " << 5 * f
       << "], speed: 1, shape: {type: box, size: [" << 6 * f << ", " << f << "]}}\n";
    plan << "status: solved\nstatistics: {sum_of_costs: " << 12 * f << "}\nschedule:\n  a: [{x: " << 4 * f
         << ", y: " << 5 * f << ", t: 0, theta: 0}, {x: " << 16 * f - 1e-3 << ", y: " << 5 * f
         << ", t: " << 12 * f - 1e-3 << ", theta: 0}, {x: " << 16 * f << ", y: " << 5 * f << ", t: " << 12 * f
         << ", theta: 1}]\n";
    return check_text(sc.str(), plan.str());
  };
  CHECK(has(verdict(1.0), Violation::Kind::WrongHeading, "tangent heading: off by 57.2958 deg"));
  const ValidationReport big = verdict(1e6);
  INFO((big.valid() ? std::string() : big.violations.front().message));
  CHECK(big.valid());
}

TEST_CASE("validator keeps fixed headings fixed", "[validator][shape]") {
  const std::string scenario = R"(map: {bounds: [[0, 0], [20, 10]]}
agents:
  - {name: a, start: [3, 5], goal: [17, 5], speed: 1, shape: {type: box, size: [2, 1]}, heading: fixed, theta: 90}
)";
  const std::string keeps =
      "status: solved\nstatistics: {sum_of_costs: 14}\nschedule:\n  a: [{x: 3, y: 5, t: 0, theta: "
      "1.5707963267948966}, {x: 17, y: 5, t: 14, theta: 1.5707963267948966}]\n";
  CHECK(check_text(scenario, keeps).valid());
  const std::string turns =
      "status: solved\nstatistics: {sum_of_costs: 14}\nschedule:\n  a: [{x: 3, y: 5, t: 0, theta: "
      "1.5707963267948966}, {x: 17, y: 5, t: 14, theta: 0}]\n";
  CHECK(has(check_text(scenario, turns), Violation::Kind::WrongHeading,
            "heading is fixed at 90 deg but theta is 0 deg"));
}

// Plans with waits on the fixture scene: a stands at (5, 1) from t = 4 to 7.
namespace {
std::string waiting_plan(const std::string& statistics, const std::string& settings, const std::string& a) {
  return "status: solved\nstatistics: {" + statistics + "}\n" + settings + "schedule:\n  a: " + a +
         "\n  b: [{x: 1, y: 9, t: 0}, {x: 9, y: 9, t: 8}]\n";
}
ValidationReport check_plan_text(const std::string& plan) {
  return validate_plan(load_scenario(kDir + "scene.yaml"), parse_solution(plan, "p.yaml"));
}
const std::string kWaitA =
    "[{x: 1, y: 1, t: 0}, {x: 5, y: 1, t: 4}, {x: 5, y: 1, t: 7}, {x: 9, y: 1, t: 11}]";
}  // namespace

TEST_CASE("validator accepts waits and checks the objective of the plan's waiting setting",
          "[validator][wait]") {
  using K = Violation::Kind;
  // Arrival times 11 + 8 = 19, lengths 8 + 8 = 16, standing 3.
  const std::string parts = "flowtime: 19, sum_of_lengths: 16, total_wait: 3";
  CHECK(check_plan_text(waiting_plan("sum_of_costs: 19, " + parts, "settings: {waiting: allowed}\n", kWaitA))
            .valid());
  CHECK(check_plan_text(waiting_plan("sum_of_costs: 16, " + parts, "settings: {waiting: never}\n", kWaitA))
            .valid());
  // Without the setting (another planner's plan) either objective is accepted.
  CHECK(check_plan_text(waiting_plan("sum_of_costs: 19", "", kWaitA)).valid());
  CHECK(check_plan_text(waiting_plan("sum_of_costs: 16", "", kWaitA)).valid());
  CHECK(has(check_plan_text(waiting_plan("sum_of_costs: 16", "settings: {waiting: allowed}\n", kWaitA)),
            K::CostMismatch, "reported sum_of_costs 16 differs from the measured arrival times 19"));
  CHECK(has(check_plan_text(waiting_plan("sum_of_costs: 19, total_wait: 2", "", kWaitA)), K::CostMismatch,
            "reported total_wait 2 differs from the measured time standing still 3"));
  CHECK(has(check_plan_text(waiting_plan("sum_of_costs: 19, flowtime: 18", "", kWaitA)), K::CostMismatch,
            "reported flowtime 18"));
  // A wait does not excuse a teleport or a sprint after it.
  const std::string teleport =
      "[{x: 1, y: 1, t: 0}, {x: 5, y: 1, t: 4}, {x: 5, y: 1, t: 7}, {x: 7, y: 1, t: 7}, "
      "{x: 9, y: 1, t: 9}]";
  CHECK(has(check_plan_text(waiting_plan("sum_of_costs: 17", "", teleport)), K::MalformedSchedule, ""));
  const std::string sprint =
      "[{x: 1, y: 1, t: 0}, {x: 5, y: 1, t: 4}, {x: 5, y: 1, t: 7}, {x: 9, y: 1, t: 9}]";
  CHECK(has(check_plan_text(waiting_plan("sum_of_costs: 17", "", sprint)), K::TooFast, "speed 2 exceeds 1"));
}

// A disk (r = 1) and a 2 x 1 box drive along y = 5 past a circle (centre
// (10, 7.5), R = 1.5) and under a triangle (apex (10, 6.5)): the disk's top
// touches the circle's bottom at exactly y = 6; the box's top (y = 5.5) is 1
// below the apex, and driving along y = 6 its top touches the apex exactly.
// The messages name each obstacle by its describe() text.
//        (o)       circle, bottom at y = 6
//   a ======> b    y = 5
TEST_CASE("validator names circles and polygons it is touched by, exactly", "[validator][shape]") {
  const std::string circle = "{type: circle, center: [10, 7.5], radius: 1.5}";
  const std::string triangle = "{type: polygon, vertices: [[10, 6.5], [12, 9], [8, 9]]}";
  const auto scenario = [](const std::string& obstacle, const std::string& shape) {
    return "map: {bounds: [[0, 0], [20, 10]], obstacles: [" + obstacle + "]}\nagents:\n" +
           "  - {name: a, start: [2, 5], goal: [18, 5], speed: 1, shape: " + shape + "}\n";
  };
  const auto plan = [](double y) {
    std::ostringstream out;
    out.precision(17);
    out << "status: solved\nstatistics: {sum_of_costs: 16}\nschedule:\n  a: [{x: 2, y: " << y
        << ", t: 0, theta: 0}, {x: 18, y: " << y << ", t: 16, theta: 0}]\n";
    return out.str();
  };
  const std::string disk = "{type: disk, radius: 1}";
  const ValidationReport touch = check_text(scenario(circle, disk), plan(5.0));
  CHECK(has(touch, Violation::Kind::ObstacleContact,
            "touches obstacle 0 {type: circle, center: [10, 7.5], radius: 1.5} at ("));
  CHECK(check_text(scenario(circle, disk), plan(5.0 - 0x1p-20)).valid());
  const std::string box = "{type: box, size: [2, 1]}";
  CHECK(check_text(scenario(triangle, box), plan(5.0)).valid());
  CHECK(has(check_text(scenario(triangle, box), plan(6.0)), Violation::Kind::ObstacleContact,
            "touches obstacle 0 {type: polygon, vertices: [[10, 6.5], [12, 9], [8, 9]]}"));
  CHECK(has(check_text(scenario(circle, box), plan(6.0)), Violation::Kind::ObstacleContact,
            "touches obstacle 0 {type: circle, center: [10, 7.5], radius: 1.5}"));
}
