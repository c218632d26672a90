// Benchmark of the lower bound (free_space/lower_bound.hpp): the time of one
// lower_bound() call, which builds the tangent graph once per radius and runs
// one query per agent, on the bundled star3 scene, on imported MovingAI maps
// with 10 random agents, and on generated maps of growing obstacle counts.
//   build/bin/bench_highlevel_lower_bound [repetitions]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cecbs/formats/movingai.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/free_space/scenario_generator.hpp"

using namespace cecbs;

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) {
  return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Median wall time of lower_bound(s) over `reps` calls.
double time_bound(const Scenario& s, int reps, double& sum) {
  std::vector<double> t;
  for (int k = 0; k < reps; ++k) {
    const auto t0 = Clock::now();
    sum = lower_bound(s).sum;
    t.push_back(ms_since(t0));
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

void report(const std::string& name, const Scenario& s, int reps) {
  double sum = 0.0;
  const double ms = time_bound(s, reps, sum);
  const DiskShortestPaths graph(s.map, s.agents.front().radius());
  std::printf("%-34s rects %4zu  agents %3zu  corners %5zu  nodes %7zu  edges %7zu  bound %10.3f  %8.2f ms\n",
              name.c_str(), s.map.obstacles.size(), s.agents.size(), graph.corner_count(), graph.node_count(),
              graph.edge_count(), sum, ms);
}

}  // namespace

int main(int argc, char** argv) {
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 5;
  std::printf("lower_bound(), median of %d calls (graph built in every call)\n", reps);
  report("data/star3.yaml", load_scenario(std::string(CECBS_SOURCE_DIR) + "/data/star3.yaml"), reps);
  const std::string maps = std::string(CECBS_SHARED_DIR) + "/movingai/";
  for (const char* name :
       {"random-32-32-10", "room-32-32-4", "warehouse-10-20-10-2-1", "den312d", "den520d"}) {
    const GridMap grid = load_movingai_map(maps + name + ".map");
    GridImportSettings s;
    s.agents = 10;
    Rng rng(1);
    report(std::string(name) + " (10 random agents)", import_movingai_random(grid, s, rng), reps);
  }
  for (const int n : {10, 40, 160, 640}) {
    GeneratorSettings g;
    g.obstacles = n;
    g.obstacle_min = 5;
    g.obstacle_max = 30;
    g.agents = 10;
    Rng rng(1);
    report("generated 540 x 540, " + std::to_string(n) + " rects",
           generate_scenario(g, rng, make_reachability_check()), reps);
  }
  return 0;
}
