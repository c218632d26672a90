#include "high_level_search.hpp"

#include <array>
#include <chrono>
#include <cmath>
#include <future>
#include <iterator>
#include <sstream>
#include <tuple>
#include <utility>

#include "cecbs/core/random.hpp"
#include "cecbs/highlevel/conflict_constraint.hpp"
#include "solver_parts.hpp"

namespace cecbs {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

SearchLimits SearchLimits::make(const TerminationCondition& caller, const HighLevelSettings& high) {
  SearchLimits limits;
  limits.node_limit_hit = std::make_shared<std::atomic<bool>>(false);
  std::vector<TerminationCondition> parts{caller};
  if (std::isfinite(high.time_limit_s)) parts.push_back(TerminationCondition::time_limit(high.time_limit_s));
  // Raised only between expansions, so the last allowed expansion's low-level calls run to their end.
  std::shared_ptr<const std::atomic<bool>> flag = limits.node_limit_hit;
  parts.push_back(TerminationCondition::predicate([flag] { return flag->load(); }, Status::NodeLimit));
  limits.stop = TerminationCondition::any_of(std::move(parts));
  return limits;
}

HighLevelSearch::HighLevelSearch(const Scenario& scenario, const SolverSettings& settings,
                                 const LowLevelPlanner& planner, const SearchLimits& limits,
                                 HighLevelStats& stats)
    : scenario_(&scenario), settings_(&settings), planner_(&planner), limits_(&limits), stats_(&stats) {
  for (const Agent& a : scenario.agents) radii_.push_back(a.radius());
}

std::shared_ptr<ConflictDetector> HighLevelSearch::make_detector() const {
  // Disks only: the detector of radii, the one disk scenarios have always had.
  bool all_disks = true;
  std::vector<Body> bodies;
  for (const Agent& a : scenario_->agents) {
    all_disks = all_disks && a.body.is_disk();
    bodies.push_back(a.body);
  }
  if (all_disks) return std::make_shared<ConflictDetector>(radii_, settings_->high.at_goal);
  return std::make_shared<ConflictDetector>(std::move(bodies), settings_->high.at_goal);
}

bool HighLevelSearch::Before::operator()(const Open& a, const Open& b) const {
  return std::make_tuple(a.node->cost(), a.node->conflicts(), a.node->id()) <
         std::make_tuple(b.node->cost(), b.node->conflicts(), b.node->id());
}

HighLevelSearch::OpenList::const_iterator HighLevelSearch::focal_pick(const OpenList& open) const {
  // The open list is sorted by cost, so FOCAL is a prefix of it; scanning it in
  // that order and keeping the first node with strictly fewer conflicts breaks
  // ties by cost, then id.
  const double bound = settings_->high.suboptimality * open.begin()->node->cost();
  auto best = open.begin();
  for (auto it = std::next(best); it != open.end() && it->node->cost() <= bound; ++it) {
    if (best->node->conflicts() == 0) break;
    if (it->node->conflicts() < best->node->conflicts()) best = it;
  }
  return best;
}

HighLevelSearch::Replan HighLevelSearch::plan_agent(int agent, const std::vector<Constraint>& constraints,
                                                    std::uint64_t rng_seed) const {
  Replan r;
  if (limits_->stop.should_stop()) {
    r.status = limits_->stop.reason().value_or(Status::Timeout);
    return r;
  }
  Rng rng(rng_seed);
  r.calls = 1;
  const auto t0 = Clock::now();
  LowLevelResult res =
      planner_->plan(scenario_->agents[static_cast<std::size_t>(agent)], constraints, rng, limits_->stop);
  r.seconds = seconds_since(t0);
  r.status = res.status;
  r.stats = res.stats;
  if (res.status == Status::Solved) r.plan = planned_path(std::move(res), settings_->low.waiting);
  return r;
}

void HighLevelSearch::account(const Replan& r) {
  add_low_level(*stats_, r.stats, r.calls, r.seconds);
  stats_->relaxed_children += r.relaxed ? 1 : 0;
}

std::optional<HighLevelSearch::Open> HighLevelSearch::plan_root(SearchOutcome& failure) {
  const int n = static_cast<int>(scenario_->agents.size());
  std::vector<Replan> results(static_cast<std::size_t>(n));
  auto work = [&](int first, int stride) {
    for (int k = first; k < n; k += stride)
      results[static_cast<std::size_t>(k)] =
          plan_agent(k, {}, derive_seed(settings_->high.seed, kRootStream + static_cast<std::uint64_t>(k)));
  };
  const auto t0 = Clock::now();
  if (settings_->high.threads == 2 && n > 1) {
    auto other = std::async(std::launch::async, work, 1, 2);
    work(0, 2);
    other.get();
  } else {
    work(0, 1);
  }
  batch_wall_s_ += seconds_since(t0);
  for (const Replan& r : results) account(r);
  // One agent failing alone outranks a stop: more time would not change it (the
  // low level has used its replans down to eta_min). Not a proof: Failed.
  for (int k = 0; k < n; ++k) {
    if (results[static_cast<std::size_t>(k)].status != Status::Infeasible) continue;
    std::ostringstream msg;
    msg << "agent '" << scenario_->agents[static_cast<std::size_t>(k)].name
        << "' has no path on its own: the low level failed at eta_min = " << settings_->low.eta_min
        << " after " << settings_->low.max_replans << " replans";
    failure = {Status::Failed, msg.str(), nullptr};
    return std::nullopt;
  }
  for (const Replan& r : results) {
    if (r.status == Status::Solved) continue;
    failure = stopped(nullptr);
    return std::nullopt;
  }
  auto detector = make_detector();
  std::vector<std::shared_ptr<const PlannedPath>> plans;
  std::vector<std::shared_ptr<const Trajectory>> trajectories;
  for (const Replan& r : results) {
    plans.push_back(r.plan);
    trajectories.push_back(r.plan->trajectory);
  }
  detector->set_trajectories(std::move(trajectories));  // one sweep for all pairs
  ++stats_->generated;
  auto root = CtNode::root(next_id_++, std::move(plans), detector->conflict_count());
  return Open{std::move(root), detector, detector->earliest_conflict()};
}

HighLevelSearch::Replan HighLevelSearch::replan_side(const Open& parent, int side,
                                                     std::shared_ptr<ConflictDetector> detector) const {
  const Conflict& c = *parent.conflict;
  const int agent = side == 0 ? c.agent_i : c.agent_j;
  const int other = side == 0 ? c.agent_j : c.agent_i;
  const Body& body_agent = scenario_->agents[static_cast<std::size_t>(agent)].body;
  const Body& body_other = scenario_->agents[static_cast<std::size_t>(other)].body;
  const double r_agent = radii_[static_cast<std::size_t>(agent)];
  const double r_other = radii_[static_cast<std::size_t>(other)];
  const Trajectory& own = *parent.node->plan(agent)->trajectory;
  const Trajectory& theirs = *parent.node->plan(other)->trajectory;
  const HighLevelSettings& high = settings_->high;
  const double margin =
      high.unsafe_margin.value_or(r_agent / scenario_->agents[static_cast<std::size_t>(agent)].speed);
  const std::uint64_t stream_seed =
      derive_seed(high.seed, parent.node->id() * 2 + static_cast<std::uint64_t>(side));

  std::vector<Constraint> constraints = parent.node->constraints(agent);
  constraints.push_back(constraint_for(agent, body_agent, other, body_other, theirs, c.t_enter, c.t_exit,
                                       margin, high.at_goal));
  Replan r = plan_agent(agent, constraints, stream_seed);
  if (r.status == Status::Infeasible && high.relax_on_failure) {
    constraints.back() =
        relaxed_constraint_for(agent, r_agent, own, other, r_other, theirs, c.t_enter, c.t_exit, margin);
    Replan retry = plan_agent(agent, constraints, derive_seed(stream_seed, kRelaxStream));
    retry.stats += r.stats;
    retry.seconds += r.seconds;
    retry.calls += r.calls;
    retry.relaxed = true;
    r = std::move(retry);
  }
  r.constraint = std::move(constraints.back());
  if (r.status == Status::Solved) {
    // Only the replanned agent's row of pair conflicts is recomputed.
    detector->set_trajectory(agent, r.plan->trajectory);
    r.detector = std::move(detector);
  }
  return r;
}

bool HighLevelSearch::expand(const Open& top, std::vector<Open>& children, SearchOutcome& outcome) {
  // Each side gets its own copy of the parent's detector (copies share the
  // unchanged rows) and recomputes only its agent's row.
  std::array<std::shared_ptr<ConflictDetector>, 2> detectors{
      std::make_shared<ConflictDetector>(*top.detector), std::make_shared<ConflictDetector>(*top.detector)};
  std::array<Replan, 2> r;
  const auto t0 = Clock::now();
  if (settings_->high.threads == 2) {
    auto side1 = std::async(std::launch::async, [&] { return replan_side(top, 1, detectors[1]); });
    r[0] = replan_side(top, 0, detectors[0]);
    r[1] = side1.get();
  } else {
    r[0] = replan_side(top, 0, detectors[0]);
    r[1] = replan_side(top, 1, detectors[1]);
  }
  batch_wall_s_ += seconds_since(t0);
  account(r[0]);
  account(r[1]);
  for (const Replan& side : r) {
    if (side.status == Status::Solved || side.status == Status::Infeasible) continue;
    outcome = stopped(top.node);
    return false;
  }
  for (Replan& side : r) {
    if (side.status == Status::Infeasible) {
      ++stats_->dropped_children;  // the low level's own limit: this branch is given up
      continue;
    }
    ++stats_->generated;
    auto node = CtNode::child(top.node, next_id_++, std::move(side.constraint), side.plan,
                              side.detector->conflict_count());
    children.push_back(Open{std::move(node), side.detector, side.detector->earliest_conflict()});
  }
  return true;
}

SearchOutcome HighLevelSearch::stopped(const std::shared_ptr<const CtNode>& best) const {
  const Status reason = limits_->stop.reason().value_or(Status::Timeout);
  std::ostringstream msg;
  if (reason == Status::NodeLimit)
    msg << "node limit of " << settings_->high.node_limit << " expansions reached";
  else if (reason == Status::Timeout)
    msg << "time limit reached after " << stats_->expanded << " expansions";
  else
    msg << to_string(reason) << " after " << stats_->expanded << " expansions";
  return {reason, msg.str(), best};
}

SearchOutcome HighLevelSearch::run() {
  SearchOutcome outcome;
  std::optional<Open> root = plan_root(outcome);
  if (!root) return outcome;
  OpenList open;
  open.insert(std::move(*root));
  std::vector<Open> children;
  while (!open.empty()) {
    if (stats_->expanded >= settings_->high.node_limit) limits_->node_limit_hit->store(true);
    if (limits_->stop.should_stop()) return stopped(open.begin()->node);
    const double lowest_cost = open.begin()->node->cost();
    const auto pick = focal_pick(open);
    const Open top = *pick;
    open.erase(pick);
    ++stats_->expanded;
    if (!top.conflict) {
      stats_->focal_lower_bound = lowest_cost;
      return {Status::Solved, "", top.node};
    }
    children.clear();
    if (!expand(top, children, outcome)) return outcome;
    for (Open& child : children) open.insert(std::move(child));
  }
  std::ostringstream msg;
  // Not a proof: the low level gave up within its own limits on every branch.
  msg << "every branch of the constraint tree ended in a failed replan (" << stats_->dropped_children
      << " children dropped within the low level's limits)";
  return {Status::Failed, msg.str(), nullptr};
}

}  // namespace cecbs
