// Prioritized planning as an algorithm of the driver (solver.hpp): the orders
// and their restarts.

#include "cecbs/highlevel/pp_solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>
#include <utility>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/logger.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/lowlevel/guide.hpp"
#include "priority_planner.hpp"
#include "solver.hpp"
#include "solver_parts.hpp"

namespace cecbs {

namespace {

using Order = std::vector<int>;

// Order number a draws its low-level seeds from derive_seed(seed, a), its
// random successor from derive_seed(seed, kOrderStream + a).
constexpr std::uint64_t kOrderStream = 0x4000'0000'0000'0000ULL;

Order first_order(const Scenario& scenario, PriorityOrder rule) {
  Order order(scenario.agents.size());
  std::iota(order.begin(), order.end(), 0);
  if (rule == PriorityOrder::Scenario) return order;
  const LowerBound bound = lower_bound(scenario);
  std::vector<double> time(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) time[k] = bound.agents[k].length / scenario.agents[k].speed;
  const bool longest = rule == PriorityOrder::LongestFirst;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const double ta = time[static_cast<std::size_t>(a)];
    const double tb = time[static_cast<std::size_t>(b)];
    return longest ? ta > tb : ta < tb;
  });
  return order;
}

Order shuffled(Order order, std::uint64_t seed) {
  Rng rng(seed);
  for (std::size_t k = order.size(); k > 1; --k)
    std::swap(order[k - 1], order[static_cast<std::size_t>(uniform_index(rng, k))]);
  return order;
}

// True if agent j's trajectory comes within reach of agent f standing at p:
// closer than the sum of their covering radii at some point of it.
bool passes(const Scenario& scenario, const PlannedPath& j_plan, int j, int f, const Vec2& p) {
  const double reach = scenario.agents[static_cast<std::size_t>(j)].body.bounding_radius() +
                       scenario.agents[static_cast<std::size_t>(f)].body.bounding_radius();
  const Trajectory& tr = *j_plan.trajectory;
  if (tr.size() == 1) return (tr.front().p - p).norm() < reach;
  for (std::size_t k = 0; k + 1 < tr.size(); ++k)
    if (point_segment_distance(p, tr[k].p, tr[k + 1].p) < reach) return true;
  return false;
}

// True if agent j is a likely blocker of f: its trajectory passes f's start
// or goal (f must dodge j at its start, or j crosses f's goal after f parks),
// or j parks on f's guide (f's shortest path, when it has one).
bool blocks(const Scenario& scenario, const PlannedPath& j_plan, int j, int f, const Guide* f_guide) {
  const Agent& a = scenario.agents[static_cast<std::size_t>(f)];
  if (passes(scenario, j_plan, j, f, a.start) || passes(scenario, j_plan, j, f, a.goal)) return true;
  if (!f_guide) return false;
  const Vec2 parked = j_plan.trajectory->back().p;
  const double reach = scenario.agents[static_cast<std::size_t>(j)].body.bounding_radius() +
                       scenario.agents[static_cast<std::size_t>(f)].body.bounding_radius();
  const std::vector<Vec2>& g = f_guide->points;
  for (std::size_t k = 0; k + 1 < g.size(); ++k)
    if (point_segment_distance(parked, g[k], g[k + 1]) < reach) return true;
  return false;
}

// The next order and how many of its first agents keep their plans. With
// FailedFirst, in turn, the first order not tried yet of:
//  1. f ahead of its blockers B (the agents before it that block it: blocks), B right
//     after f in their order, everyone else in place: only f and B are
//     planned again. The result is valid whatever B was: f is planned against
//     everyone kept, and each of B against everyone kept, f and the B before it.
//  2. f ahead of the first of B (at the front when B is empty): the agents
//     ahead of that place keep their plans, all after it are planned again.
//  3. a random order.
std::pair<Order, std::size_t> next_order(const Scenario& scenario, const Order& order,
                                         const PriorityPlanner::Outcome& out, PriorityRestart rule,
                                         std::uint64_t seed, const std::set<Order>& tried,
                                         const std::vector<std::shared_ptr<const PlannedPath>>& plans,
                                         GuideCache& guides) {
  if (rule == PriorityRestart::FailedFirst) {
    const auto failed_at = static_cast<std::size_t>(out.position);
    const int f = order[failed_at];
    const Agent& a = scenario.agents[static_cast<std::size_t>(f)];
    const std::shared_ptr<const Guide> guide = guides.guide(a.body.bounding_radius(), a.start, a.goal);
    Order before;
    Order blockers;
    for (std::size_t pos = 0; pos < failed_at; ++pos) {
      const int j = order[pos];
      (blocks(scenario, *plans[static_cast<std::size_t>(j)], j, f, guide.get()) ? blockers : before)
          .push_back(j);
    }
    if (!blockers.empty()) {
      Order lifted = before;
      lifted.push_back(f);
      lifted.insert(lifted.end(), blockers.begin(), blockers.end());
      lifted.insert(lifted.end(), order.begin() + static_cast<std::ptrdiff_t>(failed_at) + 1, order.end());
      if (!tried.count(lifted)) return {std::move(lifted), before.size()};
    }
    const std::size_t slot =
        blockers.empty() ? 0
                         : static_cast<std::size_t>(std::find(order.begin(), order.end(), blockers.front()) -
                                                    order.begin());
    Order moved = order;
    const auto first = moved.begin() + static_cast<std::ptrdiff_t>(slot);
    const auto at = moved.begin() + static_cast<std::ptrdiff_t>(failed_at);
    std::rotate(first, at, at + 1);
    if (!tried.count(moved)) return {std::move(moved), slot};
  }
  return {shuffled(order, seed), 0};
}

std::string stop_message(Status reason, std::uint64_t orders) {
  std::ostringstream msg;
  msg << (reason == Status::Timeout ? std::string("time limit reached") : std::string(to_string(reason)))
      << " after " << orders << " priority order(s)";
  return msg.str();
}

// Orders are tried until one plans every agent; the improvement stages then
// continue on the same planner and its index of the plans.
class PpSolver final : public PlanningSolver {
 public:
  explicit PpSolver(const PpSettings& pp) : pp_(pp) {}

  FirstPlan first_plan(const SolveContext& ctx) override {
    const Scenario& scenario = ctx.scenario;
    const SolverSettings& settings = ctx.settings;
    sequence_ = std::make_shared<PriorityPlanner>(scenario, settings, *ctx.planner, ctx.stop, ctx.stats);
    FirstPlan first;
    first.sequence = sequence_;
    const std::uint64_t seed = settings.high.seed;
    std::set<Order> tried;
    GuideCache guides(scenario.map);  // the failed agents' shortest paths, for their blockers
    Order order = first_order(scenario, pp_.order);
    std::size_t kept = 0;  // the first agents of the order that keep their plans
    Plans plans(scenario.agents.size());
    for (std::uint64_t attempt = 0;; ++attempt) {
      if (attempt >= settings.high.node_limit) {
        first.status = Status::NodeLimit;
        first.message = "node limit of " + std::to_string(settings.high.node_limit) +
                        " priority orders reached, each leaving an agent without a plan";
        break;
      }
      tried.insert(order);
      for (std::size_t pos = kept; pos < order.size(); ++pos)
        plans[static_cast<std::size_t>(order[pos])].reset();
      ++ctx.stats.expanded;
      const Order rest(order.begin() + static_cast<std::ptrdiff_t>(kept), order.end());
      PriorityPlanner::Outcome out = sequence_->plan_in_order(rest, plans, derive_seed(seed, attempt));
      if (out.position >= 0) out.position += static_cast<int>(kept);
      if (out.status == Status::Solved) {
        first.status = Status::Solved;
        first.plans = std::move(plans);
        break;
      }
      if (out.status != Status::Infeasible) {
        first.status = out.status;
        first.message = stop_message(out.status, attempt + 1);
        break;
      }
      const Agent& failed = scenario.agents[static_cast<std::size_t>(out.failed)];
      if (out.alone) {
        first.status = Status::Failed;
        first.message = no_path_alone_message(failed, settings.low);
        break;
      }
      std::ostringstream note;
      note << "pp: order " << attempt + 1 << " failed at agent '" << failed.name << "' (position "
           << out.position + 1 << " of " << order.size() << ")";
      log(LogLevel::Debug, note.str());
      std::tie(order, kept) = next_order(scenario, order, out, pp_.restart,
                                         derive_seed(seed, kOrderStream + attempt), tried, plans, guides);
    }
    first.low_level_wall_s = ctx.stats.low_level_time_s;
    return first;
  }

  Counters counters(const HighLevelStats& s, const SolveOutcome&) const override {
    auto count = [](std::uint64_t v) { return static_cast<double>(v); };
    // The improvement stages plan on the same planner, so its count of failed calls includes theirs.
    return {{"pp_orders", count(s.expanded)},
            {"pp_restarts", count(s.expanded > 0 ? s.expanded - 1 : 0)},
            {"pp_failed_calls", count(sequence_ ? sequence_->failed_calls() : 0)},
            {"pp_batch_replans", count(sequence_ ? sequence_->batch_replans() : 0)}};
  }

 private:
  PpSettings pp_;
  std::shared_ptr<PriorityPlanner> sequence_;
};

}  // namespace

std::unique_ptr<Solver> make_pp_solver(const SolverSettings& settings) {
  return std::make_unique<PpSolver>(settings.pp);
}

SolveResult solve_pp(const Scenario& scenario, const SolverSettings& settings,
                     const TerminationCondition& stop) {
  return solve_as("pp", scenario, settings, stop);
}

}  // namespace cecbs
