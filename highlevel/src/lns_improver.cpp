#include "lns_improver.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/lower_bound.hpp"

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
// The polish's replan of the i-th agent it tries draws from
// derive_seed(seed, kPolishStream + i).
constexpr std::uint64_t kPolishStream = 0x5000'0000'0000'0000ULL;

enum Rule : std::size_t { RandomAgents, MostDelayed, NearOnePlace, kRules };

// ALNS reaction factor: a rule's weight after an iteration is
// (1 - r) x weight + r x (cost saved per replanned agent). 0.1 forgets a rule's
// old success within a few tens of iterations; kMinWeight keeps every rule
// drawn now and then after its weight has decayed.
constexpr double kReaction = 0.1;
constexpr double kMinWeight = 1e-3;

// The polish skips agents whose cost exceeds their own shortest-path cost by
// at most this fraction of it. A replan cannot save more than the delay, and
// such agents mostly carry the sampling's own slack, which one more search
// rarely removes, at the price of a full try each.
constexpr double kPolishMinDelay = 0.005;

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

// Removes the plans of `group`, replans those agents in that order against
// everybody else's trajectories and keeps the new plans only if the sum of
// costs falls below `cost` (then updated); else restores the old ones.
// Returns the cost saved (0 when nothing was kept).
double replan_if_cheaper(PriorityPlanner& sequence, const std::vector<int>& group, Plans& plans,
                         std::uint64_t seed, double& cost) {
  Plans old(group.size());
  for (std::size_t i = 0; i < group.size(); ++i)
    old[i] = std::move(plans[static_cast<std::size_t>(group[i])]);
  const PriorityPlanner::Outcome out = sequence.plan_in_order(group, plans, seed);
  const double new_cost = out.status == Status::Solved ? total_cost(plans) : cost;
  if (new_cost < cost) {
    const double saved = cost - new_cost;
    cost = new_cost;
    return saved;
  }
  for (std::size_t i = 0; i < group.size(); ++i)
    plans[static_cast<std::size_t>(group[i])] = std::move(old[i]);
  return 0.0;
}

}  // namespace

LnsReport start_improvement(const Plans& plans, Clock::time_point t0) {
  LnsReport report;
  report.curve.push_back({std::chrono::duration<double>(Clock::now() - t0).count(), total_cost(plans)});
  return report;
}

void polish_plans(const Scenario& scenario, const SolverSettings& settings, PriorityPlanner& sequence,
                  const TerminationCondition& stop, Plans& plans, Clock::time_point t0, LnsReport& report) {
  if (stop.should_stop()) return;
  const std::vector<double> own = own_costs(scenario, settings);
  std::vector<std::pair<double, int>> delayed;
  for (std::size_t a = 0; a < plans.size(); ++a) {
    const double delay = plans[a]->cost - own[a];
    if (delay > kPolishMinDelay * own[a]) delayed.emplace_back(-delay, static_cast<int>(a));
  }
  std::sort(delayed.begin(), delayed.end());
  // Each replan is one try: one search at eta_max, no replans at smaller or
  // larger budgets. The agent already has a valid plan, so a try that fails or only
  // finds a dearer one costs about one call; where the sampling struggles (a
  // body that must wait close beside another) full replans would cost tens.
  LowLevelSettings one_try = sequence.planner().settings();
  one_try.eta_min = one_try.eta_cap = one_try.eta_max;
  one_try.max_replans = 0;
  const LowLevelPlanner try_planner = sequence.planner().with_settings(one_try);
  PriorityPlanner tries = sequence.with_planner(try_planner);
  // With waits allowed each agent is also tried by the low level without
  // waits (its plans are as valid, costed by their arrival): the safe-interval
  // search tends to find a wait where a slight detour arrives earlier.
  std::optional<LowLevelPlanner> no_wait_planner;
  std::optional<PriorityPlanner> no_wait;
  if (settings.low.waiting == Waiting::Allowed) {
    one_try.waiting = Waiting::Never;
    no_wait_planner.emplace(sequence.planner().with_settings(one_try));
    no_wait.emplace(sequence.with_planner(*no_wait_planner));
  }
  double cost = total_cost(plans);
  auto replan = [&](PriorityPlanner& by, int agent) {
    const std::uint64_t seed = derive_seed(settings.high.seed, kPolishStream + report.polish_replans);
    ++report.polish_replans;
    if (replan_if_cheaper(by, {agent}, plans, seed, cost) > 0.0) {
      ++report.polish_improvements;
      report.curve.push_back({std::chrono::duration<double>(Clock::now() - t0).count(), cost});
    }
  };
  for (const auto& [minus_delay, agent] : delayed) {
    if (stop.should_stop()) break;
    replan(tries, agent);
    if (no_wait && !stop.should_stop()) replan(*no_wait, agent);
  }
}

void improve_by_lns(const Scenario& scenario, const SolverSettings& settings, PriorityPlanner& sequence,
                    const TerminationCondition& stop, Plans& plans, Clock::time_point t0, LnsReport& report) {
  auto seconds = [&] { return std::chrono::duration<double>(Clock::now() - t0).count(); };
  double cost = total_cost(plans);
  const auto n = static_cast<std::uint64_t>(plans.size());
  const auto k = static_cast<std::size_t>(settings.lns.neighbourhood_for(n));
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
    const double saved =
        replan_if_cheaper(sequence, group, plans, derive_seed(seed, kReplanStream + report.iterations), cost);
    ++report.iterations;
    if (saved > 0.0) {
      ++report.improvements;
      report.curve.push_back({seconds(), cost});
    }
    weights[rule] =
        std::max(kMinWeight, (1.0 - kReaction) * weights[rule] + kReaction * saved / static_cast<double>(k));
  }
}

void add_lns_statistics(Solution& solution, const LnsReport& lns, bool anytime) {
  if (anytime) {
    solution.cost_curve = lns.curve;
    solution.counters.emplace_back("lns_iterations_done", static_cast<double>(lns.iterations));
    solution.counters.emplace_back("lns_improvements", static_cast<double>(lns.improvements));
  }
  solution.counters.emplace_back("polish_replans", static_cast<double>(lns.polish_replans));
  solution.counters.emplace_back("polish_improvements", static_cast<double>(lns.polish_improvements));
  solution.counters.emplace_back("first_solution_time_s", lns.curve.front().time_s);
  solution.counters.emplace_back("first_sum_of_costs", lns.curve.front().sum_of_costs);
}

}  // namespace cecbs
