// CE-CBS end to end (issue 4, "Speed"): median runtime over seeds, with
// eta_max 5000, of the bundled three-agent star and of random instances with
// 10, 20 and 40 agents among 20 rectangles on 540 x 540.
//
//   bench_highlevel_cecbs [--seeds N] [--time-limit S] [--cpu-limit] [--agents 10,20,40]
//                         [--threads 1|2] [--margin T] [--no-star] [--no-random]
//
// Every run is capped at --time-limit seconds (default 60: the question is how
// far the agent count goes before the median passes 60 s, and a capped run that
// timed out counts as at least the cap). With --cpu-limit the cap is CPU time of
// the solving thread (threads 1 only), so a busy shared machine does not cut runs
// short. Prints one line per run and a summary per case to stdout.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "../support/bench_clock.hpp"
#include "../support/median.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/reachability.hpp"
#include "cecbs/highlevel/cecbs_solver.hpp"

using namespace cecbs;

namespace {

struct Options {
  int seeds = 10;
  double time_limit_s = 60.0;
  bool cpu_limit = false;  // --cpu-limit: the limit counts this thread's CPU time instead
  std::vector<int> agents{10, 20, 40};
  int threads = 1;
  double margin = -1.0;  // < 0: the solver's default
  bool star = true;
  bool random = true;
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
    if (a == "--seeds") {
      o.seeds = std::stoi(next());
    } else if (a == "--time-limit") {
      o.time_limit_s = std::stod(next());
    } else if (a == "--cpu-limit") {
      o.cpu_limit = true;
    } else if (a == "--threads") {
      o.threads = std::stoi(next());
    } else if (a == "--margin") {
      o.margin = std::stod(next());
    } else if (a == "--agents") {
      o.agents.clear();
      std::stringstream list(next());
      for (std::string item; std::getline(list, item, ',');) o.agents.push_back(std::stoi(item));
    } else if (a == "--no-star") {
      o.star = false;
    } else if (a == "--no-random") {
      o.random = false;
    } else {
      std::fprintf(stderr, "unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  return o;
}

// 20 rectangles of 20-80 units a side, then agents of radius 5 whose start and
// goal bodies are clear of the obstacles and of every other start (goal) with a
// gap of one radius, and whose goal the reachability test does not rule out.
Scenario random_instance(int agents, std::uint64_t seed) {
  Rng rng(derive_seed(seed, 0xbe11c));
  Scenario s;
  s.source = "random";
  s.map.bounds = {Vec2(0, 0), Vec2(540, 540)};
  for (int k = 0; k < 20; ++k) {
    const Vec2 size(uniform(rng, 20, 80), uniform(rng, 20, 80));
    const Vec2 lo(uniform(rng, 0, 540 - size.x()), uniform(rng, 0, 540 - size.y()));
    s.map.obstacles.push_back({lo, lo + size});
  }
  const double r = 5.0;
  auto clear = [&](const Vec2& p, bool goal) {
    if (p.x() < r || p.y() < r || p.x() > 540 - r || p.y() > 540 - r) return false;
    for (const Rect& o : bounding_boxes(s.map.obstacles))
      if (o.distance(p) <= r + 1.0) return false;
    for (const Agent& a : s.agents)
      if (((goal ? a.goal : a.start) - p).norm() <= 3.0 * r) return false;
    return true;
  };
  while (static_cast<int>(s.agents.size()) < agents) {
    Agent a;
    a.name = "a" + std::to_string(s.agents.size());
    a.body = Body::disk(r);
    do a.start = Vec2(uniform(rng, 0, 540), uniform(rng, 0, 540));
    while (!clear(a.start, false));
    do a.goal = Vec2(uniform(rng, 0, 540), uniform(rng, 0, 540));
    while (!clear(a.goal, true) || (a.goal - a.start).norm() < 100.0);
    s.agents.push_back(a);
    if (!unreachable_agents(s).empty()) s.agents.pop_back();
  }
  check_scenario(s);
  return s;
}

// CPU seconds of the calling thread: on a shared machine the wall clock also
// counts other processes, this does not (the search runs on this thread with threads = 1).
using test::median;

double thread_cpu_s() {
  return 1e-3 * test::thread_cpu_ms();
}

void run_case(const std::string& name, const Options& o, auto make_scenario) {
  std::vector<double> times, cpu, costs, expanded;
  int solved = 0;
  for (int seed = 1; seed <= o.seeds; ++seed) {
    const Scenario s = make_scenario(static_cast<std::uint64_t>(seed));
    SolverSettings settings;
    settings.high.seed = static_cast<std::uint64_t>(seed);
    settings.high.time_limit_s = o.cpu_limit ? INFINITY : o.time_limit_s;
    settings.high.threads = o.threads;
    if (o.margin >= 0.0) settings.high.unsafe_margin = o.margin;
    settings.low.eta_max = 5000;
    const double cpu0 = thread_cpu_s();
    // With threads = 1 both levels run on this thread, so its CPU clock is the search's.
    const TerminationCondition cpu_stop = TerminationCondition::predicate(
        [&] { return thread_cpu_s() - cpu0 > o.time_limit_s; }, Status::Timeout);
    const SolveResult r = o.cpu_limit ? solve_cecbs(s, settings, cpu_stop) : solve_cecbs(s, settings);
    cpu.push_back(thread_cpu_s() - cpu0);
    const bool ok = r.solution.status == Status::Solved;
    solved += ok;
    times.push_back(r.solution.runtime_s);
    expanded.push_back(static_cast<double>(r.stats.expanded));
    if (ok) costs.push_back(r.solution.sum_of_costs.value());
    std::printf(
        "%-10s seed %2d  %-10s %8.3f s (cpu %8.3f s)  expanded %6llu  low-level calls %6llu  cost %9.1f\n",
        name.c_str(), seed, std::string(to_string(r.solution.status)).c_str(), r.solution.runtime_s,
        cpu.back(), static_cast<unsigned long long>(r.stats.expanded),
        static_cast<unsigned long long>(r.stats.low_level_calls), ok ? r.solution.sum_of_costs.value() : 0.0);
    std::fflush(stdout);
  }
  std::printf(
      "== %-10s solved %d/%d  median runtime %.3f s (cpu %.3f s)  median expanded %.0f  median cost (solved) "
      "%.1f\n\n",
      name.c_str(), solved, o.seeds, median(times), median(cpu), median(expanded),
      costs.empty() ? 0.0 : median(costs));
  std::fflush(stdout);
}

}  // namespace

int main(int argc, char** argv) {
  const Options o = parse(argc, argv);
  std::printf("CE-CBS bench: %d seeds, eta_max 5000, time limit %.1f s per run, threads %d\n\n", o.seeds,
              o.time_limit_s, o.threads);
  if (o.star) {
    const Scenario star = load_scenario(CECBS_SOURCE_DIR "/data/star3.yaml");
    run_case("star3", o, [&](std::uint64_t) { return star; });
  }
  if (o.random)
    for (int n : o.agents)
      run_case("random" + std::to_string(n), o, [n](std::uint64_t seed) { return random_instance(n, seed); });
  return 0;
}
