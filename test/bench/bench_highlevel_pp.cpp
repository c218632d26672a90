// Benchmark of prioritized planning's first order and restart rule
// (solver_settings.hpp PpSettings): generated 540 x 540 scenes with 20 rectangles
// (10-60 a side), agents of radius 5 at speed 1, as `cecbs generate`; per
// (order, restart) the scenes solved within the time limit, the median orders
// tried, the median runtime and the median sum of costs over the lower bound.
//
// Usage: bench_highlevel_pp [agents=40] [scenes=3] [time_limit=60]

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../support/median.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "cecbs/highlevel/pp_solver.hpp"

using namespace cecbs;
using cecbs::test::median;

namespace {

const char* name(PriorityOrder o) {
  return o == PriorityOrder::LongestFirst    ? "longest_first"
         : o == PriorityOrder::ShortestFirst ? "shortest_first"
                                             : "scenario";
}

}  // namespace

int main(int argc, char** argv) {
  const int agents = argc > 1 ? std::atoi(argv[1]) : 40;
  const int scenes = argc > 2 ? std::atoi(argv[2]) : 3;
  const double limit = argc > 3 ? std::atof(argv[3]) : 60.0;
  std::vector<Scenario> all;
  for (int g = 1; g <= scenes; ++g) {
    GeneratorSettings gs;
    gs.obstacles = 20;
    gs.agents = agents;
    Rng rng(static_cast<std::uint64_t>(g));
    all.push_back(generate_scenario(gs, rng, make_reachability_check()));
  }
  std::printf("%d agents, %d scenes, %.0f s\n%-15s %-12s %7s %7s %9s %7s\n", agents, scenes, limit, "order",
              "restart", "solved", "orders", "runtime", "ratio");
  for (const PriorityOrder order : {PriorityOrder::LongestFirst, PriorityOrder::ShortestFirst}) {
    for (const PriorityRestart restart : {PriorityRestart::FailedFirst, PriorityRestart::Random}) {
      int solved = 0;
      std::vector<double> orders;
      std::vector<double> runtime;
      std::vector<double> ratio;
      for (const Scenario& s : all) {
        SolverSettings settings;
        settings.high.time_limit_s = limit;
        settings.pp = {order, restart};
        const SolveResult r = solve_pp(s, settings);
        orders.push_back(r.solution.counter("pp_orders").value_or(0));
        runtime.push_back(r.solution.runtime_s);
        if (r.solution.status != Status::Solved) continue;
        ++solved;
        ratio.push_back(r.solution.sum_of_costs.value() /
                        objective_bound(s, lower_bound(s), Objective::Flowtime));
      }
      std::printf("%-15s %-12s %4d/%-2d %7.1f %9.1f %7.3f\n", name(order),
                  restart == PriorityRestart::FailedFirst ? "failed_first" : "random", solved, scenes,
                  median(orders), median(runtime), median(ratio));
    }
  }
  return 0;
}
