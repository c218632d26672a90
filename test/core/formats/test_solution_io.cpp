#include <catch2/catch.hpp>

#include <bit>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "cecbs/core/agent.hpp"
#include "cecbs/core/errors.hpp"
#include "cecbs/core/input_limits.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/formats/solution_io.hpp"

#include "../../support/nested_aliases.hpp"

using namespace cecbs;
namespace fs = std::filesystem;

namespace {

bool same_bits(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b);
}

// Any finite double, from subnormals to 1e308, with either sign: a random bit
// pattern, redrawn while it is NaN or infinite.
double any_finite(Rng& rng) {
  for (;;) {
    const double d = std::bit_cast<double>(rng());
    if (std::isfinite(d)) return d;
  }
}

// Any double the reader takes as a coordinate or time: as any_finite, redrawn
// while its magnitude exceeds limits::kMaxMagnitude.
double any_coordinate(Rng& rng) {
  for (;;) {
    const double d = any_finite(rng);
    if (std::abs(d) <= limits::kMaxMagnitude) return d;
  }
}

Solution random_solution(Rng& rng) {
  Solution s;
  s.status = static_cast<Status>(uniform_index(rng, 6));
  s.message = "line one\nsays \"why\"\t\\ and: more # not a comment";
  s.sum_of_costs = uniform(rng, 0, 5000);
  s.makespan = any_finite(rng);
  s.runtime_s = uniform01(rng);
  s.seed = rng();
  s.counters = {{"high_level_expanded", std::floor(uniform(rng, 0, 1e6))}, {"time low", any_finite(rng)}};
  for (std::uint64_t k = 0, n = uniform_index(rng, 4); k < n; ++k)
    s.cost_curve.push_back({uniform(rng, 0, 60), uniform(rng, 0, 5000)});
  s.settings = {
      {"eta_max", "5000"}, {"fit", "smoothing"}, {"s_schedule", "[0, 0.5, 2]"}, {"note", "\"a: b\""}};
  for (const char* name : {"zeta", "alpha", "agent 7", "true"}) {
    AgentPlan plan;
    plan.name = name;
    std::vector<TimedPoint> points;
    // theta is written (and read back) only for plans with a heading, which
    // an empty schedule cannot show.
    const std::uint64_t n = uniform_index(rng, 6);
    plan.has_heading = n > 0 && uniform01(rng) < 0.5;
    for (std::uint64_t k = 0; k < n; ++k)
      points.push_back({Vec2(any_coordinate(rng), uniform(rng, -1, 1)), any_coordinate(rng),
                        plan.has_heading ? any_coordinate(rng) : 0.0});
    plan.trajectory = Trajectory(points);
    if (uniform01(rng) < 0.7) {
      SplineData spline;
      spline.degree = 1 + static_cast<int>(uniform_index(rng, 3));
      const std::size_t n_points = static_cast<std::size_t>(spline.degree) + 1 + uniform_index(rng, 4);
      for (std::size_t k = 0; k < n_points; ++k)
        spline.control_points.emplace_back(any_coordinate(rng), uniform01(rng));
      double knot = 0.0;
      for (std::size_t k = 0; k < n_points + static_cast<std::size_t>(spline.degree) + 1; ++k)
        spline.knots.push_back(knot += uniform01(rng) < 0.5 ? 0.0 : uniform01(rng));
      plan.spline = spline;
    }
    for (std::uint64_t k = 0, n = uniform_index(rng, 3); k < n; ++k)
      plan.raw_path.emplace_back(any_coordinate(rng), any_coordinate(rng));
    s.agents.push_back(plan);
  }
  return s;
}

void require_same(const Solution& a, const Solution& b) {
  CHECK(a.status == b.status);
  CHECK(a.message == b.message);
  // The costs are written for a status with a plan only, never as 0 for the others.
  if (has_plan(a.status)) {
    REQUIRE(b.sum_of_costs);
    REQUIRE(b.makespan);
    CHECK(same_bits(*a.sum_of_costs, *b.sum_of_costs));
    CHECK(same_bits(*a.makespan, *b.makespan));
  } else {
    CHECK(!b.sum_of_costs);
    CHECK(!b.makespan);
  }
  CHECK(same_bits(a.runtime_s, b.runtime_s));
  CHECK(a.seed == b.seed);
  REQUIRE(a.counters.size() == b.counters.size());
  for (std::size_t k = 0; k < a.counters.size(); ++k) {
    CHECK(a.counters[k].first == b.counters[k].first);
    CHECK(same_bits(a.counters[k].second, b.counters[k].second));
  }
  REQUIRE(a.cost_curve.size() == b.cost_curve.size());
  for (std::size_t k = 0; k < a.cost_curve.size(); ++k) {
    CHECK(same_bits(a.cost_curve[k].time_s, b.cost_curve[k].time_s));
    CHECK(same_bits(a.cost_curve[k].sum_of_costs, b.cost_curve[k].sum_of_costs));
  }
  CHECK(a.settings == b.settings);
  REQUIRE(a.agents.size() == b.agents.size());
  for (std::size_t i = 0; i < a.agents.size(); ++i) {
    const AgentPlan& p = a.agents[i];
    const AgentPlan& q = b.agents[i];
    CHECK(p.name == q.name);
    REQUIRE(p.trajectory.size() == q.trajectory.size());
    for (std::size_t k = 0; k < p.trajectory.size(); ++k) {
      CHECK(same_bits(p.trajectory[k].p.x(), q.trajectory[k].p.x()));
      CHECK(same_bits(p.trajectory[k].p.y(), q.trajectory[k].p.y()));
      CHECK(same_bits(p.trajectory[k].t, q.trajectory[k].t));
      CHECK(same_bits(p.trajectory[k].theta, q.trajectory[k].theta));
    }
    CHECK(p.has_heading == q.has_heading);
    REQUIRE(p.spline.has_value() == q.spline.has_value());
    if (p.spline) {
      CHECK(p.spline->degree == q.spline->degree);
      CHECK(p.spline->knots == q.spline->knots);
      CHECK(p.spline->control_points == q.spline->control_points);
    }
    CHECK(p.raw_path == q.raw_path);
  }
}

std::string read_error(const std::string& text) {
  try {
    parse_solution(text, "p.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  FAIL("parse_solution accepted:\n" << text);
  return "";
}

// A fresh empty folder under the build tree for the file tests.
fs::path scratch_dir(const std::string& name) {
  const fs::path dir = fs::path(CECBS_BINARY_DIR) / "test_solution_io" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

}  // namespace

TEST_CASE("solutions round-trip exactly: random doubles, names, settings, splines", "[solution_io]") {
  Rng rng(31337);
  for (int round = 0; round < 200; ++round) {
    const Solution s = random_solution(rng);
    const std::string text = solution_to_yaml(s);
    INFO(text);
    require_same(s, parse_solution(text, "round.yaml"));
  }
}

// YAML reads U+0085, U+2028 and U+2029 as line breaks and refuses the other C1
// controls and U+FFFE / U+FFFF in a file: the writer escapes them, so a message
// holding them reads back the same and writes the same text again (a fuzz finding:
// a raw U+0085 came back as a space).
TEST_CASE("a message with YAML's Unicode line breaks and non-printables round-trips", "[solution_io]") {
  for (const std::string odd : {"\u0085", "\u2028", "\u2029", "\u0080", "\u009f", "\uFFFE", "\uFFFF",
                                "\\\u0085ULL", "\u00a0\u00e9"}) {
    Solution s;
    s.status = Status::Failed;
    s.message = "a" + odd + "b";
    const std::string text = solution_to_yaml(s);
    INFO(text);
    const Solution back = parse_solution(text, "odd.yaml");
    CHECK(back.message == s.message);
    CHECK(solution_to_yaml(back) == text);
  }
}

TEST_CASE("statistics keep NaN and infinities - an unset seed stays unset", "[solution_io]") {
  Solution s;
  s.status = Status::Timeout;
  s.runtime_s = std::numeric_limits<double>::infinity();
  s.counters = {{"lower_bound", -std::numeric_limits<double>::infinity()}, {"gap", std::nan("")}};
  const Solution back = parse_solution(solution_to_yaml(s), "");
  CHECK(back.status == Status::Timeout);
  CHECK(back.runtime_s == std::numeric_limits<double>::infinity());
  CHECK(back.counters[0].second == -std::numeric_limits<double>::infinity());
  CHECK(std::isnan(back.counters[1].second));
  CHECK_FALSE(back.seed.has_value());
  CHECK(back.agents.empty());
}

TEST_CASE("a solution without a plan leaves its costs out instead of writing 0", "[solution_io]") {
  Solution s;
  s.status = Status::Timeout;
  s.sum_of_costs = 12.5;  // e.g. of a partial plan: not a cost of any solution
  s.makespan = 3.0;
  s.flowtime = 12.5;
  const std::string text = solution_to_yaml(s);
  CHECK(text.find("sum_of_costs") == std::string::npos);
  CHECK(text.find("makespan") == std::string::npos);
  CHECK(text.find("flowtime") == std::string::npos);
  const Solution back = parse_solution(text, "");
  CHECK_FALSE(back.sum_of_costs.has_value());
  CHECK_FALSE(back.makespan.has_value());
}

TEST_CASE("a schedule alone reads as a claimed solution whose costs are unknown", "[solution_io]") {
  const Solution s = parse_solution("schedule:\n  a: [{x: 1, y: 1, t: 0}, {x: 3, y: 1, t: 2}]\n", "p.yaml");
  CHECK(s.status == Status::Solved);
  CHECK_FALSE(s.sum_of_costs.has_value());
  CHECK_FALSE(s.makespan.has_value());
  CHECK_FALSE(s.flowtime.has_value());
  REQUIRE(s.agents.size() == 1);
  CHECK(s.agents[0].trajectory.size() == 2);
  // Statistics that are given are read, those that are not stay unknown.
  const Solution partial = parse_solution("statistics: {makespan: 2}\nschedule: {a: []}\n", "p.yaml");
  CHECK(partial.makespan == 2.0);
  CHECK_FALSE(partial.sum_of_costs.has_value());
}

TEST_CASE("the written text has the documented shape", "[solution_io]") {
  Solution s;
  s.status = Status::Solved;
  s.seed = 1;
  AgentPlan plan;
  plan.name = "a0";
  plan.trajectory = Trajectory::from_polyline({{20, 20}, {21, 20.5}, {0.1, 1e-5}}, 1.0);
  s.agents = {plan};
  s.update_costs();
  const std::string text = solution_to_yaml(s);
  std::istringstream lines(text);
  std::string line;
  std::vector<std::string> all;
  while (std::getline(lines, line)) all.push_back(line);
  REQUIRE(all.size() == 14);
  CHECK(all[0] == "status: solved");
  CHECK(all[1] == "statistics:");
  CHECK(all[2].rfind("  sum_of_costs: ", 0) == 0);
  CHECK(all[3].rfind("  makespan: ", 0) == 0);
  CHECK(all[4].rfind("  flowtime: ", 0) == 0);
  CHECK(all[5].rfind("  sum_of_lengths: ", 0) == 0);
  CHECK(all[6] == "  total_wait: 0");
  CHECK(all[8] == "  seed: 1");
  CHECK(all[9] == "schedule:");
  CHECK(all[10] == "  a0:");
  CHECK(all[11] == "    - {x: 20, y: 20, t: 0}");
  // 0.1 and 1e-5 are written as their shortest exact forms, the exponent with a
  // ".0" so that YAML 1.1 readers see a float too
  CHECK(all[12].rfind("    - {x: 21, y: 20.5, t: 1.118033988749895}", 0) == 0);
  CHECK(all[13].rfind("    - {x: 0.1, y: 1.0e-05, t: ", 0) == 0);
}

TEST_CASE("theta is written for plans with a heading and required on all their points", "[solution_io]") {
  Solution s;
  s.status = Status::Solved;
  AgentPlan plan;
  plan.name = "box";
  plan.has_heading = true;
  plan.trajectory = Trajectory({{{0, 0}, 0.0, 0.5}, {{1, 0}, 1.0, 0.25}});
  s.agents = {plan};
  const std::string text = solution_to_yaml(s);
  CHECK(text.find("    - {x: 0, y: 0, t: 0, theta: 0.5}\n    - {x: 1, y: 0, t: 1, theta: 0.25}\n") !=
        std::string::npos);
  CHECK(read_error("status: solved\nschedule:\n  a: [{x: 0, y: 0, t: 0, theta: 1}, {x: 1, y: 0, t: 1}]\n") ==
        "p.yaml:3:37: schedule.a[1]: missing key 'theta' (point 0 has one: all points or none)");
  CHECK(read_error("status: solved\nschedule:\n  a: [{x: 0, y: 0, t: 0}, {x: 1, y: 0, t: 1, theta: 1}]\n") ==
        "p.yaml:3:53: schedule.a[1].theta: theta given here but not on point 0 (all points or none)");
}

TEST_CASE("write_solution replaces the file whole and leaves no temporary", "[solution_io]") {
  const fs::path dir = scratch_dir("write");
  const std::string path = (dir / "plan.yaml").string();
  Rng rng(5);
  const Solution first = random_solution(rng);
  write_solution(path, first);
  require_same(first, read_solution(path));
  const Solution second = random_solution(rng);
  write_solution(path, second);  // over an existing file
  require_same(second, read_solution(path));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);
}

TEST_CASE("write_solution failures name the path and leave nothing behind", "[solution_io]") {
  const fs::path dir = scratch_dir("fail");
  const Solution s;
  const std::string missing = (dir / "no" / "such" / "plan.yaml").string();
  CHECK_THROWS_AS(write_solution(missing, s), std::runtime_error);
  CHECK_THROWS_WITH(write_solution(missing, s), "cannot write '" + missing + "': its folder '" +
                                                    (dir / "no" / "such").string() + "' does not exist");
  // A folder in the way is refused (formats/atomic_write.hpp); the folder and its content stay.
  const fs::path folder = dir / "plan.yaml";
  fs::create_directories(folder / "inside");
  CHECK_THROWS_WITH(write_solution(folder.string(), s),
                    "cannot write '" + folder.string() + "': it is a directory");
  CHECK(fs::is_directory(folder / "inside"));
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  CHECK(files == 1);
}

TEST_CASE("solution_to_yaml refuses what the reader would reject or misread", "[solution_io]") {
  Solution s;
  s.agents.resize(2);
  s.agents[0].name = "a";
  s.agents[1].name = "a";
  CHECK_THROWS_WITH(solution_to_yaml(s), "solution_to_yaml: repeated agent 'a'");
  s.agents[1].name = "";
  CHECK_THROWS_WITH(solution_to_yaml(s), "solution_to_yaml: agent 1 has an empty name");
  s.agents[1].name = std::string(kMaxAgentNameBytes + 1, 'b');
  CHECK_THROWS_WITH(solution_to_yaml(s),
                    "solution_to_yaml: agent 1: agent name is 257 bytes long (at most 256)");
  s.agents[1].name = "b\nc";
  CHECK_THROWS_WITH(
      solution_to_yaml(s),
      "solution_to_yaml: agent 1: agent name holds the control character 0x0a (a name is one line "
      "of text)");
  s.agents.pop_back();
  s.counters = {{"seed", 3.0}};
  CHECK_THROWS_WITH(solution_to_yaml(s),
                    "solution_to_yaml: counter 'seed' has the name of a fixed statistic");
  s.counters.clear();
  s.agents[0].spline = SplineData{3, {0, 0, 0, 1, 1, 1}, {{0, 0}, {1, 0}, {2, 0}, {3, 0}}};
  CHECK_THROWS_WITH(
      solution_to_yaml(s),
      "solution_to_yaml: spline of agent 'a': expected control points + degree + 1 = 8 knots (got 6)");
}

TEST_CASE("the longest agent name in its longest quoted form is written and read back", "[solution_io]") {
  Solution s;
  s.status = Status::Solved;
  s.agents.resize(2);
  s.agents[0].name = std::string(kMaxAgentNameBytes, '"');  // each byte written as \"
  s.agents[1].name = std::string(kMaxAgentNameBytes / 2, '\\') + std::string(kMaxAgentNameBytes / 2, 'x');
  const Solution back = parse_solution(solution_to_yaml(s), "p.yaml");
  REQUIRE(back.agents.size() == 2);
  CHECK(back.agents[0].name == s.agents[0].name);
  CHECK(back.agents[1].name == s.agents[1].name);
}

TEST_CASE("rejected solutions: file, syntax, status, unknown keys", "[solution_io][reject]") {
  CHECK_THROWS_WITH(read_solution("/nonexistent/p.yaml"),
                    "/nonexistent/p.yaml: cannot read file: No such file or directory");
  CHECK(read_error("status: [solved\n") == "p.yaml:2:1: YAML syntax error: end of sequence flow not found");
  CHECK(read_error("message: hi\n") == "p.yaml:1:1: missing key 'status'");
  CHECK(read_error("status: sovled\n") ==
        "p.yaml:1:9: status: unknown status 'sovled' (did you mean 'solved'?)");
  CHECK(
      read_error("status: done\n") ==
      "p.yaml:1:9: status: unknown status 'done' (expected one of: solved, timeout, node_limit, infeasible, "
      "cancelled, invalid_input, error, solved_on_grid, failed)");
  CHECK(read_error("status: solved\nschedul: {}\n") ==
        "p.yaml:2:1: schedul: unknown key 'schedul' (did you mean 'schedule'?)");
  CHECK(read_error("status: solved\nschedule:\n  a0:\n    - {x: 1, y: 2, z: 3}\n") ==
        "p.yaml:4:20: schedule.a0[0].z: unknown key 'z' (did you mean 'x'?)");
  CHECK(read_error("status: solved\nsplines:\n  a0: {degre: 3}\nschedule: {a0: []}\n") ==
        "p.yaml:3:8: splines.a0.degre: unknown key 'degre' (did you mean 'degree'?)");
}

TEST_CASE("rejected solutions: a scenario given as a solution is named as one", "[solution_io][reject]") {
  CHECK(read_error("map: {dimensions: [9, 9]}\nagents: []\n") ==
        "p.yaml:1:1: map: this is a scenario file, not a solution (a solution has 'status' or 'schedule'); "
        "validate and render take the scenario first, then the solution");
  CHECK(read_error("status: solved\nagents: []\n") ==
        "p.yaml:2:1: agents: unknown key 'agents' (expected one of: status, message, statistics, settings, "
        "schedule, splines, raw_paths)");
}

TEST_CASE("rejected solutions: numbers, points, names, splines", "[solution_io][reject]") {
  const std::string head = "status: solved\nschedule:\n  a0:\n";
  CHECK(read_error(head + "    - {x: 1, y: two, t: 0}\n") ==
        "p.yaml:4:17: schedule.a0[0].y: expected a number, got 'two'");
  CHECK(read_error(head + "    - {x: 1, y: 2, t: .nan}\n") ==
        "p.yaml:4:23: schedule.a0[0].t: expected a finite number, got NaN ('.nan')");
  CHECK(read_error(head + "    - {x: 1, y: 2, t: 0}\n    - {x: 1, y: 2}\n") ==
        "p.yaml:5:7: schedule.a0[1]: missing key 't'");
  CHECK(read_error(head + "    - [1, 2, 0]\n") ==
        "p.yaml:4:7: schedule.a0[0]: expected a map, got a list of 3 items");
  CHECK(read_error("status: solved\nschedule:\n  " + std::string(300, 'n') + ": []\n") ==
        "p.yaml:3:3: schedule: agent name is 300 bytes long (at most 256)");
  CHECK(read_error("status: solved\nschedule:\n  \"a\\tb\": []\n") ==
        "p.yaml:3:3: schedule: agent name holds the control character 0x09 (a name is one line of text)");
  CHECK(read_error(head + "    - {x: 1, y: 2, t: 0}\n  a0: []\n") ==
        "p.yaml:5:3: schedule.a0: duplicate agent name 'a0' (first given at line 3)");
  CHECK(read_error("status: solved\nstatistics: {seed: -1}\n") ==
        "p.yaml:2:20: statistics.seed: expected a non-negative integer below 2^64, got '-1'");
  CHECK(read_error(head + "    - {x: 1, y: \"2\", t: 0}\n") ==
        "p.yaml:4:17: schedule.a0[0].y: expected a number, got the string \"2\" (numbers are not quoted)");
  CHECK(read_error(head + "    - {x: 1, y: 2, t: !sec 0}\n") ==
        "p.yaml:4:23: schedule.a0[0].t: expected a number, got '0' tagged '!sec' (numbers carry no tag)");
  CHECK(read_error("status: solved\nstatistics: {seed: '3'}\n") ==
        "p.yaml:2:20: statistics.seed: expected a non-negative integer below 2^64, got the string \"3\" "
        "(numbers are not quoted)");
  CHECK(read_error("status: solved\nstatistics: {makespan: soon}\n") ==
        "p.yaml:2:24: statistics.makespan: expected a number, got 'soon'");
  CHECK(read_error("status: solved\nschedule: {a0: []}\nraw_paths: {b: [[1, 2]]}\n") ==
        "p.yaml:3:13: raw_paths.b: agent 'b' is not in schedule");
  CHECK(read_error("status: solved\nschedule: {a0: []}\nraw_paths: {a0: [[1, 2, 3]]}\n") ==
        "p.yaml:3:18: raw_paths.a0[0]: expected a point [x, y] of two numbers, got a list of 3 items");
  CHECK(read_error("status: solved\nschedule: {a0: []}\nsplines:\n  a0: {degree: 1, knots: [0, 1, 0.5, 1], "
                   "control_points: [[0, 0], [1, 1]]}\n") ==
        "p.yaml:4:7: splines.a0: knots decrease at knot 2 (1 -> 0.5)");
  CHECK(read_error("status: solved\nschedule: {a0: []}\nsplines:\n  a0: {degree: 0, knots: [], "
                   "control_points: []}\n") ==
        "p.yaml:4:16: splines.a0.degree: degree must be >= 1 (got '0')");
}

TEST_CASE("a hand-written solution is read with the file's agent order", "[solution_io]") {
  const Solution s = parse_solution(R"(# from the README
status: solved
message: fine
statistics:
  sum_of_costs: 1523.4
  makespan: 540.2
  runtime_s: 0.83
  seed: 1
  rrt_nodes: 10000
settings: {eta_max: 5000, fit: control_points, s_schedule: [0, 1]}
schedule:
  b:
    - {x: 20, y: 20, t: 0}
    - {x: 21, y: 20.5, t: 1.118}
  a: []
)",
                                    "readme.yaml");
  CHECK(s.status == Status::Solved);
  CHECK(s.message == "fine");
  CHECK(s.sum_of_costs == 1523.4);
  CHECK(s.seed == std::optional<std::uint64_t>(1));
  REQUIRE(s.counters.size() == 1);
  CHECK(s.counters[0] == std::pair<std::string, double>("rrt_nodes", 10000.0));
  REQUIRE(s.settings.size() == 3);
  CHECK(s.settings[2] == std::pair<std::string, std::string>("s_schedule", "[0, 1]"));
  REQUIRE(s.agents.size() == 2);
  CHECK(s.agents[0].name == "b");
  CHECK(s.agents[1].name == "a");
  CHECK(s.agents[0].trajectory.size() == 2);
  CHECK(s.agents[0].trajectory[1].p == Vec2(21, 20.5));
  CHECK(s.agents[1].trajectory.empty());
  CHECK(s.find_agent("a") == 1);
}

TEST_CASE("rejected solutions: beyond the limits of core/input_limits.hpp", "[solution_io][reject][limits]") {
  const std::string head = "status: solved\nschedule:\n  a0:\n";
  CHECK(read_error(head + "    - {x: 1e155, y: 2, t: 0}\n") ==
        "p.yaml:4:11: schedule.a0[0].x: number '1e155' exceeds the limit of 1.0e+12 in magnitude (on "
        "coordinates, lengths, speeds, times and angles)");
  CHECK(read_error(head + "    - {x: 1, y: 2, t: -3e12}\n") ==
        "p.yaml:4:23: schedule.a0[0].t: number '-3e12' exceeds the limit of 1.0e+12 in magnitude (on "
        "coordinates, lengths, speeds, times and angles)");
  // Nested aliases in settings: 10^6 copies from a few hundred bytes.
  const std::string bomb = "status: solved\nsettings:\n" + test::nested_aliases(5);
  CHECK_THAT(read_error(bomb), Catch::EndsWith("YAML aliases expand the document to more than " +
                                               std::to_string(bomb.size() + limits::kAliasNodeSlack) +
                                               " nodes (its size in bytes plus 100000); write repeated parts "
                                               "out instead of nesting aliases (*name)"));
}

TEST_CASE("a statistic or setting without a name is refused where it stands", "[solution_io]") {
  // The writer refuses empty names, so a plan read with one could not be written back (fuzzing).
  const std::string head = "status: solved\nschedule:\n  a: [{x: 0, y: 0, t: 0}]\n";
  CHECK_THAT(read_error(head + "settings:\n  \"\": b1\n"),
             Catch::Contains("p.yaml:5:3: settings: a key is empty: every entry of settings needs a name"));
  CHECK_THAT(read_error(head + "statistics:\n  '': 3\n"),
             Catch::Contains("p.yaml:5:3: statistics: a key is empty"));
}
