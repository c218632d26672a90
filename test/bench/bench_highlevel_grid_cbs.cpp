// Grid CBS, the discrete baseline (issue 5): the three-agent star on the
// 540 x 540 grid of cells of side 1 (the paper's comparison reports 1866 for
// grid CBS on its own three-agent scene), and the 4 x 4 rooms with cells of 1.
//
//   bench_highlevel_grid_cbs [--repeat N] [--time-limit S] [--cell C] [--inflate]
//                            [--no-star] [--no-rooms]
//
// Each case runs N times (default 3; the plan is deterministic, so only the time
// varies) and prints the median wall-clock and CPU runtime (the CPU time is the
// steadier one on a shared machine), the sum of path lengths (what the
// validator measures), the CBS objective (moves and waits on the grid), the
// high-level expansions and the A* states expanded.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/highlevel/grid_cbs.hpp"

using namespace cecbs;

namespace {

struct Options {
  int repeat = 3;
  double time_limit_s = 60.0;
  double cell = 1.0;
  bool inflate = false;
  bool star = true;
  bool rooms = true;
};

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "missing value after %s\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--repeat") {
      o.repeat = std::max(1, std::stoi(next()));
    } else if (a == "--time-limit") {
      o.time_limit_s = std::stod(next());
    } else if (a == "--cell") {
      o.cell = std::stod(next());
    } else if (a == "--inflate") {
      o.inflate = true;
    } else if (a == "--no-star") {
      o.star = false;
    } else if (a == "--no-rooms") {
      o.rooms = false;
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  return o;
}

double counter(const Solution& s, const std::string& name) {
  return s.counter(name).value_or(0.0);
}

void run_case(const std::string& name, const Options& o, double cell) {
  const Scenario s = load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
  SolverSettings settings;
  settings.grid.cell = cell;
  settings.grid.inflate = o.inflate;
  settings.high.time_limit_s = o.time_limit_s;
  settings.high.node_limit = 1000000;
  std::vector<double> times, cpu;
  SolveResult last;
  for (int k = 0; k < o.repeat; ++k) {
    const std::clock_t c0 = std::clock();
    last = solve_grid_cbs(s, settings);
    cpu.push_back(static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    times.push_back(last.solution.runtime_s);
  }
  std::sort(times.begin(), times.end());
  std::sort(cpu.begin(), cpu.end());
  const Solution& sol = last.solution;
  const bool ok = sol.status == Status::Solved;
  std::printf(
      "%-20s cell %-5g %-8s %-10s median %9.4f s (cpu %9.4f s)  sum_of_costs %9.3f  objective %9.3f  "
      "expanded %6.0f  "
      "generated %6.0f  A* states %10.0f  grid %.0f x %.0f\n",
      name.c_str(), cell, o.inflate ? "inflate" : "plain", std::string(to_string(sol.status)).c_str(),
      times[times.size() / 2], cpu[cpu.size() / 2], ok ? sol.sum_of_costs.value() : 0.0,
      ok ? counter(sol, "grid_cbs_objective") : 0.0, counter(sol, "high_level_expanded"),
      counter(sol, "high_level_generated"), counter(sol, "low_level_expanded"), counter(sol, "grid_cols"),
      counter(sol, "grid_rows"));
  if (!ok) std::printf("%-20s %s\n", "", sol.message.c_str());
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::printf("grid CBS bench: %d runs per case, time limit %.1f s\n\n", o.repeat, o.time_limit_s);
  if (o.star) run_case("star3", o, o.cell);
  if (o.rooms)
    for (const char* room :
         {"room4x4_2", "room4x4_3", "room4x4_4", "room4x4_obstacle_2", "room4x4_obstacle_3"})
      run_case(room, o, 1.0);
  return 0;
}
