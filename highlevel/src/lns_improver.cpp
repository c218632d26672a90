#include "lns_improver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <utility>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/highlevel/lower_bound.hpp"

namespace cecbs {

namespace {

using Clock = std::chrono::steady_clock;
using Plans = std::vector<std::shared_ptr<const PlannedPath>>;

// The choices draw from derive_seed(seed, kChoiceStream), iteration i's
// low-level calls from derive_seed(seed, kReplanStream + i): apart from the
// streams of pp's restarts (pp_solver.cpp) and of the constraint tree
// (high_level_search.cpp).
constexpr std::uint64_t kChoiceStream = 0x6000'0000'0000'0000ULL;
constexpr std::uint64_t kReplanStream = 0x7000'0000'0000'0000ULL;

enum Rule : std::size_t { RandomAgents, MostDelayed, NearOnePlace, kRules };

// ALNS reaction factor: a rule's weight after an iteration is
// (1 - r) x weight + r x (cost saved per replanned agent). 0.1 forgets a rule's
// old success within a few tens of iterations; kMinWeight keeps every rule
// drawn now and then after its weight has decayed.
constexpr double kReaction = 0.1;
constexpr double kMinWeight = 1e-3;

double total_cost(const Plans& plans) {
  double sum = 0.0;
  for (const auto& p : plans) sum += p->cost;
  return sum;
}

// Index drawn with probability proportional to weights[i] (all >= 0, sum > 0);
// never one of weight 0, even when rounding puts x at the very end.
std::size_t draw_weighted(Rng& rng, const std::vector<double>& weights) {
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  double x = uniform(rng, 0.0, total);
  std::size_t last = 0;
  for (std::size_t i = 0; i < weights.size(); ++i) {
    if (weights[i] <= 0.0) continue;
    if (x < weights[i]) return i;
    x -= weights[i];
    last = i;
  }
  return last;
}

std::vector<int> random_agents(Rng& rng, std::size_t n, std::size_t k) {
  std::vector<int> all(n);
  std::iota(all.begin(), all.end(), 0);
  for (std::size_t i = 0; i < k; ++i) std::swap(all[i], all[i + uniform_index(rng, n - i)]);
  all.resize(k);
  return all;
}

// k agents drawn without replacement, each with probability proportional to
// its delay (plus a small share, so agents without delay can fill the rest).
std::vector<int> delayed_agents(Rng& rng, const Plans& plans, const std::vector<double>& own, std::size_t k) {
  std::vector<double> weight(plans.size());
  for (std::size_t a = 0; a < plans.size(); ++a) weight[a] = std::max(0.0, plans[a]->cost - own[a]) + 1e-9;
  std::vector<int> out;
  for (std::size_t i = 0; i < k; ++i) {
    const std::size_t a = draw_weighted(rng, weight);
    out.push_back(static_cast<int>(a));
    weight[a] = 0.0;
  }
  return out;
}

double distance_to(const Vec2& p, const Trajectory& tr) {
  if (tr.size() == 1) return (tr.front().p - p).norm();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t s = 0; s + 1 < tr.size(); ++s)
    best = std::min(best, point_segment_distance(p, tr[s].p, tr[s + 1].p));
  return best;
}

// A random point of a random agent's trajectory and the k agents whose
// trajectories pass nearest to it (that agent first, at distance 0).
std::vector<int> agents_near_one_place(Rng& rng, const Plans& plans, std::size_t k) {
  const Trajectory& tr = *plans[uniform_index(rng, plans.size())]->trajectory;
  const Vec2 p = tr[uniform_index(rng, tr.size())].p;
  std::vector<std::pair<double, int>> by_distance;
  for (std::size_t a = 0; a < plans.size(); ++a)
    by_distance.emplace_back(distance_to(p, *plans[a]->trajectory), static_cast<int>(a));
  std::partial_sort(by_distance.begin(), by_distance.begin() + static_cast<std::ptrdiff_t>(k),
                    by_distance.end());
  std::vector<int> out;
  for (std::size_t i = 0; i < k; ++i) out.push_back(by_distance[i].second);
  return out;
}

// Each agent's own shortest-path cost under the solve's objective.
std::vector<double> own_costs(const Scenario& scenario, const SolverSettings& settings) {
  const LowerBound bound = lower_bound(scenario);
  const bool flowtime = objective_of(settings.low.waiting) == Objective::Flowtime;
  std::vector<double> own(scenario.agents.size());
  for (std::size_t a = 0; a < own.size(); ++a)
    own[a] = flowtime ? bound.agents[a].length / scenario.agents[a].speed : bound.agents[a].length;
  return own;
}

}  // namespace

LnsReport improve_by_lns(const Scenario& scenario, const SolverSettings& settings, PriorityPlanner& sequence,
                         const TerminationCondition& stop, Plans& plans, Clock::time_point t0) {
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  LnsReport report;
  double cost = total_cost(plans);
  report.curve.push_back({seconds(), cost});
  const auto n = static_cast<std::uint64_t>(plans.size());
  const std::size_t k =
      static_cast<std::size_t>(std::min<std::uint64_t>(settings.lns.neighbourhood, n > 1 ? n - 1 : 1));
  const std::vector<double> own = own_costs(scenario, settings);
  const std::uint64_t seed = settings.high.seed;
  Rng rng(derive_seed(seed, kChoiceStream));
  std::vector<double> weights(kRules, 1.0);
  while (!stop.should_stop() &&
         (settings.lns.iterations == 0 || report.iterations < settings.lns.iterations)) {
    const auto rule = static_cast<Rule>(draw_weighted(rng, weights));
    std::vector<int> group = rule == RandomAgents  ? random_agents(rng, plans.size(), k)
                             : rule == MostDelayed ? delayed_agents(rng, plans, own, k)
                                                   : agents_near_one_place(rng, plans, k);
    for (std::size_t i = group.size(); i > 1; --i) std::swap(group[i - 1], group[uniform_index(rng, i)]);
    Plans old(group.size());
    for (std::size_t i = 0; i < group.size(); ++i)
      old[i] = std::move(plans[static_cast<std::size_t>(group[i])]);
    const PriorityPlanner::Outcome out =
        sequence.plan_in_order(group, plans, derive_seed(seed, kReplanStream + report.iterations));
    ++report.iterations;
    const double new_cost = out.status == Status::Solved ? total_cost(plans) : cost;
    const double saved = cost - new_cost;
    if (saved > 0.0) {
      cost = new_cost;
      ++report.improvements;
      report.curve.push_back({seconds(), cost});
    } else {
      for (std::size_t i = 0; i < group.size(); ++i)
        plans[static_cast<std::size_t>(group[i])] = std::move(old[i]);
    }
    weights[rule] = std::max(kMinWeight, (1.0 - kReaction) * weights[rule] +
                                             kReaction * std::max(0.0, saved) / static_cast<double>(k));
  }
  return report;
}

void add_lns_statistics(Solution& solution, const LnsReport& lns) {
  solution.cost_curve = lns.curve;
  solution.counters.emplace_back("lns_iterations", static_cast<double>(lns.iterations));
  solution.counters.emplace_back("lns_improvements", static_cast<double>(lns.improvements));
  solution.counters.emplace_back("first_solution_time_s", lns.curve.front().time_s);
  solution.counters.emplace_back("first_sum_of_costs", lns.curve.front().sum_of_costs);
}

}  // namespace cecbs
