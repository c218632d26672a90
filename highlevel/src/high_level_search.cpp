#include "high_level_search.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <utility>

#include "cecbs/core/random.hpp"
#include "conflict_constraint.hpp"
#include "solver_parts.hpp"

namespace cecbs {

namespace {
using Clock = std::chrono::steady_clock;

bool involves(const std::vector<Conflict>& conflicts, int agent) {
  for (const Conflict& c : conflicts)
    if (c.agent_i == agent || c.agent_j == agent) return true;
  return false;
}
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

HighLevelSearch::HighLevelSearch(const Scenario& scenario, const SolverSettings& settings,
                                 const LowLevelPlanner& planner, const TerminationCondition& stop,
                                 HighLevelStats& stats)
    : scenario_(&scenario), settings_(&settings), planner_(&planner), stop_(&stop), stats_(&stats) {
  for (const Agent& a : scenario.agents) radii_.push_back(a.radius());
  if (settings.high.avoidance() > 0.0) {
    LowLevelSettings once = planner.settings();
    once.eta_min = once.eta_max;
    once.max_replans = 0;
    once.eta_cap = once.eta_max;
    avoider_ = planner.with_settings(once);
    bodies_ = std::make_unique<MovingBodies>(scenario.agents, scenario.map.bounds, settings.high.at_goal);
  }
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

HighLevelSearch::Child HighLevelSearch::plan_agent(int agent, const std::vector<Constraint>& constraints,
                                                   std::uint64_t rng_seed, const LowLevelPlanner* planner,
                                                   const MovingBodies* others) const {
  if (!planner) planner = planner_;
  Child r;
  if (stop_->should_stop()) {
    r.status = stop_->reason().value_or(Status::Timeout);
    return r;
  }
  Rng rng(rng_seed);
  r.calls = 1;
  const auto t0 = Clock::now();
  LowLevelResult res = planner->plan(scenario_->agents[static_cast<std::size_t>(agent)], constraints, others,
                                     agent, rng, *stop_);
  r.seconds = seconds_since(t0);
  r.status = res.status;
  r.stats = res.stats;
  if (res.status == Status::Solved) r.plan = planned_path(std::move(res), settings_->low.waiting);
  return r;
}

void HighLevelSearch::account(const Child& r) {
  add_low_level(*stats_, r.stats, r.calls, r.seconds);
  stats_->relaxed_children += r.relaxed ? 1 : 0;
  stats_->avoidance_calls += r.avoidance_call ? 1 : 0;
  stats_->avoiding_children += r.plan && r.plan->unpreferred_cost ? 1 : 0;
}

void HighLevelSearch::prefer_avoiding(const CtNode& parent, int agent,
                                      const std::vector<Constraint>& constraints, std::uint64_t rng_seed,
                                      Child& r) const {
  {
    // The node's other agents as moving bodies: the index follows the node
    // being expanded (its two children, maybe on two threads, share it; the
    // second finds it up to date).
    const std::lock_guard<std::mutex> lock(bodies_mutex_);
    follow_plans(*bodies_, parent.plans());  // one walk to the root
  }
  Child avoiding =
      plan_agent(agent, constraints, derive_seed(rng_seed, kAvoidStream), &*avoider_, bodies_.get());
  r.stats += avoiding.stats;
  r.seconds += avoiding.seconds;
  r.calls += avoiding.calls;
  r.avoidance_call = avoiding.calls > 0;
  if (avoiding.status != Status::Solved) {
    // No plan within one budget keeps the first; a stop ends the child.
    if (avoiding.status != Status::Infeasible) r.status = avoiding.status;
    return;
  }
  const double first = r.plan->cost;
  if (avoiding.plan->cost > first * (1.0 + settings_->high.avoidance())) return;
  auto preferred = std::make_shared<PlannedPath>(*avoiding.plan);
  // A cheaper avoiding plan is simply the better plan; a dearer one keeps the
  // first's cost as the node's bound.
  if (preferred->cost > first) preferred->unpreferred_cost = first;
  r.plan = std::move(preferred);
}

bool HighLevelSearch::plan_root(std::vector<std::shared_ptr<const PlannedPath>>& plans, State& state,
                                SearchOutcome& failure) {
  const int n = static_cast<int>(scenario_->agents.size());
  std::vector<Child> results(static_cast<std::size_t>(n));
  const auto t0 = Clock::now();
  run_indexed(results.size(), settings_->high.threads == 2, [&](std::size_t k) {
    results[k] = plan_agent(static_cast<int>(k), {},
                            derive_seed(settings_->high.seed, kRootStream + static_cast<std::uint64_t>(k)));
  });
  batch_wall_s_ += seconds_since(t0);
  for (const Child& r : results) account(r);
  // One agent failing alone outranks a stop: more time would not change it (the
  // low level has used its replans down to eta_min). Not a proof: Failed.
  for (int k = 0; k < n; ++k) {
    if (results[static_cast<std::size_t>(k)].status != Status::Infeasible) continue;
    failure = {Status::Failed,
               no_path_alone_message(scenario_->agents[static_cast<std::size_t>(k)], settings_->low),
               nullptr};
    return false;
  }
  for (const Child& r : results) {
    if (r.status == Status::Solved) continue;
    failure = stopped(stop_->reason().value_or(Status::Timeout), nullptr);
    return false;
  }
  auto detector = make_detector();
  std::vector<std::shared_ptr<const Trajectory>> trajectories;
  for (const Child& r : results) {
    plans.push_back(r.plan);
    trajectories.push_back(r.plan->trajectory);
  }
  detector->set_trajectories(std::move(trajectories));  // one sweep for all pairs
  state.conflict = detector->earliest_conflict();
  state.detector = std::move(detector);
  return true;
}

HighLevelSearch::Child HighLevelSearch::replan(const CtNode& parent, const State& state, const Conflict& c,
                                               int side) const {
  const int agent = side == 0 ? c.agent_i : c.agent_j;
  const int other = side == 0 ? c.agent_j : c.agent_i;
  const Body& body_agent = scenario_->agents[static_cast<std::size_t>(agent)].body;
  const Body& body_other = scenario_->agents[static_cast<std::size_t>(other)].body;
  const double r_agent = radii_[static_cast<std::size_t>(agent)];
  const double r_other = radii_[static_cast<std::size_t>(other)];
  const Trajectory& own = *parent.plan(agent)->trajectory;
  const Trajectory& theirs = *parent.plan(other)->trajectory;
  const HighLevelSettings& high = settings_->high;
  const double margin =
      high.unsafe_margin.value_or(r_agent / scenario_->agents[static_cast<std::size_t>(agent)].speed);
  const std::uint64_t stream_seed =
      derive_seed(high.seed, parent.id() * 2 + static_cast<std::uint64_t>(side));

  std::vector<Constraint> constraints = parent.constraints(agent);
  constraints.push_back(constraint_for(agent, body_agent, other, body_other, theirs, c.t_enter, c.t_exit,
                                       margin, high.at_goal));
  Child r = plan_agent(agent, constraints, stream_seed);
  if (r.status == Status::Infeasible && high.relax_on_failure) {
    constraints.back() =
        relaxed_constraint_for(agent, r_agent, own, other, r_other, theirs, c.t_enter, c.t_exit, margin);
    Child retry = plan_agent(agent, constraints, derive_seed(stream_seed, kRelaxStream));
    retry.stats += r.stats;
    retry.seconds += r.seconds;
    retry.calls += r.calls;
    retry.relaxed = true;
    r = std::move(retry);
  }
  r.constraint = constraints.back();
  if (r.status != Status::Solved) return r;
  // A copy of the parent's detector (copies share the unchanged rows) in
  // which only the replanned agent's row of pair conflicts is recomputed.
  auto detector = std::make_shared<ConflictDetector>(*state.detector);
  detector->set_trajectory(agent, r.plan->trajectory);
  if (avoider_ && involves(detector->all_conflicts(), agent)) {
    const std::shared_ptr<const PlannedPath> first = r.plan;
    prefer_avoiding(parent, agent, constraints, stream_seed, r);
    if (r.status != Status::Solved) return r;
    if (r.plan != first) detector->set_trajectory(agent, r.plan->trajectory);
  }
  r.conflicts = detector->conflict_count();
  r.state.conflict = detector->earliest_conflict();
  r.state.detector = std::move(detector);
  return r;
}

SearchOutcome HighLevelSearch::stopped(Status reason, std::shared_ptr<const CtNode> best) const {
  std::ostringstream msg;
  if (reason == Status::NodeLimit)
    msg << "node limit of " << settings_->high.node_limit << " expansions reached";
  else if (reason == Status::Timeout)
    msg << "time limit reached after " << stats_->expanded << " expansions";
  else
    msg << to_string(reason) << " after " << stats_->expanded << " expansions";
  return {reason, msg.str(), std::move(best)};
}

SearchOutcome HighLevelSearch::run() {
  SearchOutcome outcome;
  std::vector<std::shared_ptr<const PlannedPath>> plans;
  State root;
  if (!plan_root(plans, root, outcome)) return outcome;
  const std::size_t conflicts = root.detector->conflict_count();
  using Tree = ConstraintTreeSearch<HighLevelSearch>;
  Tree tree(*this, {settings_->high.suboptimality, settings_->high.node_limit}, *stop_, *stats_);
  Tree::Outcome end = tree.run(std::move(plans), conflicts, std::move(root));
  batch_wall_s_ += tree.replan_wall_s();
  switch (end.end) {
    case Tree::Outcome::End::Solved:
      return {Status::Solved, "", std::move(end.node)};
    case Tree::Outcome::End::Stopped:
      return stopped(end.status, std::move(end.node));
    case Tree::Outcome::End::Exhausted:
      break;
  }
  std::ostringstream msg;
  // Not a proof: the low level gave up within its own limits on every branch.
  msg << "every branch of the constraint tree ended in a failed replan (" << stats_->dropped_children
      << " children dropped within the low level's limits)";
  return {Status::Failed, msg.str(), nullptr};
}

}  // namespace cecbs
