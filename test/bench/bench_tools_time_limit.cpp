// How well `solve` keeps its time limit (tools/checked_solve.hpp): the wall
// time of a run against its limit, counted as `cecbs solve` counts it, from
// before the scenario is read. The timing claims that tests may not assert:
//  - test/data/scenarios/unreachable.yaml: found infeasible before the search;
//  - test/data/scenarios/hard_room.yaml with a 2 s limit: ends with timeout;
//  - a file of N agents in a row on an empty map (written to /tmp), read and
//    checked under a 1 s limit: reading spends the budget too.
//   build/bin/bench_tools_time_limit [agents (default 20000)]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/tools/checked_solve.hpp"

using namespace cecbs;
using namespace cecbs::tools;

namespace {

using Clock = std::chrono::steady_clock;

// Reads and solves `path` under `limit_s` from before the read; prints the status and wall time.
void run(const std::string& label, const std::string& path, double limit_s) {
  const auto t0 = Clock::now();
  const Scenario sc = load_scenario(path);
  SettingOverrides o;
  o.set("seed", "1");
  o.set("time_limit", std::to_string(limit_s));
  const SolverSettings settings = resolve_settings(sc, o);
  const double read_s = std::chrono::duration<double>(Clock::now() - t0).count();
  const CheckedSolve r = solve_checked(sc, settings, TerminationCondition(), t0);
  const double wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("%-44s limit %6.2f s  read %6.3f s  wall %6.3f s  status %s\n", label.c_str(), limit_s, read_s,
              wall_s, std::string(to_string(r.result.solution.status)).c_str());
}

// N disk agents of radius 0.4 on a row, each moving one unit up.
std::string agents_in_a_row(int n) {
  std::string out = "map: {bounds: [[0, 0], [" + std::to_string(n + 1) + ", 4]]}\n";
  out += "defaults: {radius: 0.4, speed: 1}\nagents:\n";
  for (int k = 0; k < n; ++k) {
    const std::string x = std::to_string(k + 1);
    out += "  - {name: a" + std::to_string(k) + ", start: [" + x + ", 1], goal: [" + x + ", 2]}\n";
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const int agents = argc > 1 ? std::max(1, std::atoi(argv[1])) : 20000;
  const std::string src = CECBS_SOURCE_DIR;
  run("unreachable.yaml", src + "/test/data/scenarios/unreachable.yaml", 60.0);
  run("hard_room.yaml", src + "/test/data/scenarios/hard_room.yaml", 2.0);
  const std::string path = "/tmp/bench_tools_time_limit_" + std::to_string(agents) + ".yaml";
  std::ofstream(path) << agents_in_a_row(agents);
  run(std::to_string(agents) + " agents in a row", path, 1.0);
  std::remove(path.c_str());
  return 0;
}
