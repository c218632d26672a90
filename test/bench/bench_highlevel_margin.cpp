// The unsafe margin's effect (HighLevelSettings::unsafe_margin): on each
// bundled scenario, for margins of k body-radius travel times (k * r / v, r and
// v of the scenario's first agent), the median over seeds of runtime, CE-CBS
// expansions, low-level calls and sum of costs.
//
//   bench_highlevel_margin [--seeds N] [--time-limit S] [--factors 0,0.5,1,2,4]
//                          [--eta-max N] [SCENARIO.yaml ...]
//
// Without scenario arguments it runs every bundled scenario of data/.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "../support/median.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"

using namespace cecbs;

namespace {

using test::median;

std::vector<double> parse_list(const std::string& text) {
  std::vector<double> out;
  std::stringstream list(text);
  for (std::string item; std::getline(list, item, ',');) out.push_back(std::stod(item));
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  int seeds = 10;
  double time_limit = 30.0;
  std::size_t eta_max = 5000;
  std::vector<double> factors{0.0, 0.5, 1.0, 2.0, 4.0};
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--seeds" && has_value) {
      seeds = std::stoi(argv[++i]);
    } else if (a == "--time-limit" && has_value) {
      time_limit = std::stod(argv[++i]);
    } else if (a == "--factors" && has_value) {
      factors = parse_list(argv[++i]);
    } else if (a == "--eta-max" && has_value) {
      eta_max = static_cast<std::size_t>(std::stoul(argv[++i]));
    } else if (!a.empty() && a[0] != '-') {
      files.push_back(a);
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (files.empty())
    for (const char* name : {"swap_gap", "star3", "corridor", "room4x4_2", "room4x4_3", "room4x4_4",
                             "room4x4_obstacle_2", "room4x4_obstacle_3"})
      files.push_back(std::string(CECBS_SOURCE_DIR) + "/data/" + name + ".yaml");
  std::printf("unsafe margin sweep: %d seeds, eta_max %zu, time limit %.0f s; medians over seeds\n", seeds,
              eta_max, time_limit);
  std::printf("%-22s %6s %8s %8s %9s %8s %10s\n", "scenario", "k", "margin", "solved", "runtime_s",
              "expanded", "cost");
  for (const std::string& file : files) {
    const Scenario s = load_scenario(file);
    const double scale = s.agents.front().radius() / s.agents.front().speed;
    for (double k : factors) {
      std::vector<double> times, expanded, costs;
      int solved = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        SolverSettings settings;
        settings.high.seed = static_cast<std::uint64_t>(seed);
        settings.high.time_limit_s = time_limit;
        settings.high.unsafe_margin = k * scale;
        settings.low.eta_max = eta_max;
        const SolveResult r = solve_cecbs(s, settings);
        times.push_back(r.solution.runtime_s);
        expanded.push_back(static_cast<double>(r.stats.expanded));
        if (r.solution.status == Status::Solved) {
          ++solved;
          costs.push_back(r.solution.sum_of_costs.value());
        }
      }
      const std::string name = file.substr(file.find_last_of('/') + 1);
      std::printf("%-22s %6.2f %8.3f %5d/%-2d %9.3f %8.0f %10.2f\n", name.c_str(), k, k * scale, solved,
                  seeds, median(times), median(expanded), median(costs));
      std::fflush(stdout);
    }
  }
  return 0;
}
