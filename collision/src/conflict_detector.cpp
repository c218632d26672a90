#include "cecbs/collision/conflict_detector.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

#include "cecbs/collision/shaped_motion.hpp"
#include "conflict_batch.hpp"
#include "conflict_slabs.hpp"
#include "conflict_windows.hpp"

namespace cecbs {

namespace {

// Slab indices stay far from int64 overflow and exactly representable as doubles.
constexpr double kMaxSlabIndex = 0x1.0p50;

using Row = std::vector<Conflict>;

bool earlier(const Conflict& a, const Conflict& b) {
  return std::tie(a.t_enter, a.agent_i, a.agent_j) < std::tie(b.t_enter, b.agent_i, b.agent_j);
}

std::int64_t slab_cap(const Trajectory& tr) {
  return std::max<std::int64_t>(4096, 4 * static_cast<std::int64_t>(tr.size()));
}

// Automatic slab width (ConflictDetectorSettings): about 2 mean radii of motion
// per slab at the trajectory's mean speed over t >= 0; 8 segments per slab for
// a body that does not move or has no size. 0 when the trajectory has no
// duration after 0 and so says nothing about time scales.
double automatic_width(const Trajectory& tr, double mean_radius) {
  const double t_lo = std::max(tr.start_time(), 0.0);
  const double duration = tr.end_time() - t_lo;
  if (!(duration > 0.0)) return 0.0;
  const double speed = (tr.length() - tr.length_until(t_lo)) / duration;
  if (speed > 0.0 && mean_radius > 0.0) return std::min(2.0 * mean_radius / speed, duration);
  return duration * 8.0 / static_cast<double>(tr.size() - 1);
}

// The conditions of Trajectory::check() without its messages. check() builds
// an ostringstream per point (about 0.6 ms for 700 points, more than the whole
// search), so it runs only to word the error once this cheap scan fails.
bool plainly_well_formed(const Trajectory& tr) {
  for (std::size_t k = 0; k < tr.size(); ++k) {
    const TimedPoint& q = tr[k];
    if (!std::isfinite(q.p.x()) || !std::isfinite(q.p.y()) || !std::isfinite(q.t) || !std::isfinite(q.theta))
      return false;
    if (k > 0 && (q.t < tr[k - 1].t || (q.t == tr[k - 1].t && q.p != tr[k - 1].p))) return false;
    if (k > 0 && !(std::abs(q.theta - tr[k - 1].theta) < std::numbers::pi)) return false;
  }
  return !tr.empty();
}

// Throws the set_trajectory / set_trajectories errors of the header.
void require_well_formed(const char* where, std::size_t agent, const Trajectory* tr) {
  const std::string prefix = std::string(where) + ": agent " + std::to_string(agent) + ": ";
  if (!tr) throw std::invalid_argument(prefix + "null trajectory");
  if (!plainly_well_formed(*tr))
    if (auto problem = tr->check()) throw std::invalid_argument(prefix + *problem);
}

// Walks the slabs where at least one of the pair is active (moving or about to).
// Where both are stationary (before both starts, between one's arrival and the
// other's start, after both arrivals) nothing needs testing: their boxes there
// are contained in those of the active slab just before (or, before both
// starts, just after), and the merged piece has no breakpoint inside, so the
// exact sweep of that slab's window already covers the stationary stretch.
std::optional<Conflict> pair_conflict(const detail::PairCheck& check, const detail::AgentSlabs& a,
                                      const detail::AgentSlabs& b, const detail::SlabGrid& grid) {
  detail::PairWindow window;
  const std::int64_t s_end = std::max(a.last, b.last);
  for (std::int64_t s = std::min(a.first, b.first); s <= s_end; ++s) {
    if (!a.active(s) && !b.active(s)) {
      s = std::max(a.first, b.first) - 1;  // the gap ends where the later agent starts
      continue;
    }
    const detail::SlabBox* box_a = a.at(s);
    const detail::SlabBox* box_b = b.at(s);
    if (!box_a || !box_b || !box_a->overlaps(*box_b)) continue;
    if (auto c = detail::add_window(window, grid.start(s), grid.start(s + 1), check)) return c;
  }
  return detail::flush_window(window, check);
}

}  // namespace

void ConflictDetectorSettings::validate() const {
  if (std::isfinite(slab_width) && slab_width >= 0.0) return;
  std::ostringstream msg;
  msg << "ConflictDetectorSettings: slab_width must be finite and >= 0 (got " << slab_width << ")";
  throw std::invalid_argument(msg.str());
}

struct ConflictDetector::Impl {
  std::vector<double> radii;
  std::vector<Body> bodies;  // empty when built from radii
  AtGoal at_goal = AtGoal::Park;
  detail::SlabGrid grid;
  bool width_fixed = false;
  double mean_radius = 0.0;
  std::vector<std::shared_ptr<const Trajectory>> trajectories;
  std::vector<std::shared_ptr<const detail::AgentSlabs>> slabs;
  // rows[k]: agent k's conflicts with every agent, computed when k was last set.
  // The pair (i, j) is read from the row of whichever of i, j was set later
  // (higher stamp): the other row's entry may predate a replacement.
  std::vector<std::shared_ptr<const Row>> rows;
  std::vector<std::uint64_t> stamps;  // 0 = never set
  std::uint64_t clock = 0;

  bool valid_in_row(int k, const Conflict& c) const {
    const int other = c.agent_i == k ? c.agent_j : c.agent_i;
    return stamps[static_cast<std::size_t>(k)] > stamps[static_cast<std::size_t>(other)];
  }
  template <class F>
  void for_each_conflict(F&& f) const {
    for (std::size_t k = 0; k < rows.size(); ++k) {
      if (!rows[k]) continue;
      for (const Conflict& c : *rows[k])
        if (valid_in_row(static_cast<int>(k), c)) f(c);
    }
  }

  const Body* body(std::size_t k) const { return bodies.empty() ? nullptr : &bodies[k]; }
  // A pair with a car's schedule (arcs): first_conflict's shaped overload on
  // the whole schedules, which follows the arcs (the slabs' boxes are the
  // chords').
  std::optional<Conflict> arc_pair_conflict(std::size_t i, std::size_t j) const {
    const auto shape = [&](std::size_t k) { return bodies.empty() ? Body::disk(radii[k]) : bodies[k]; };
    return first_conflict(*trajectories[i], shape(i), *trajectories[j], shape(j), at_goal);
  }
  bool any_arcs() const {
    return std::any_of(trajectories.begin(), trajectories.end(),
                       [](const auto& tr) { return tr && tr->follows_arcs(); });
  }
  bool widen_for(const Trajectory& tr);
  void rebuild_slabs();
  std::shared_ptr<const Row> compute_row(int k) const;
};

// Fixes the automatic width at the first moving trajectory, then widens the
// slabs while this trajectory would need too many (a long wait, a far time).
// True when the width changed (the caller rebuilds the boxes).
bool ConflictDetector::Impl::widen_for(const Trajectory& tr) {
  const double old_width = grid.width;
  if (!width_fixed) {
    const double w = automatic_width(tr, mean_radius);
    if (w > 0.0) {
      grid.width = w;
      width_fixed = true;
    }
  }
  while (slab_count(tr, grid) > slab_cap(tr) || std::max(tr.end_time(), 0.0) / grid.width > kMaxSlabIndex)
    grid.width *= 2.0;
  return grid.width != old_width;
}

void ConflictDetector::Impl::rebuild_slabs() {
  for (std::size_t k = 0; k < trajectories.size(); ++k) {
    if (!trajectories[k]) continue;
    slabs[k] = std::make_shared<const detail::AgentSlabs>(
        detail::build_agent_slabs(*trajectories[k], radii[k], grid, at_goal));
  }
}

std::shared_ptr<const Row> ConflictDetector::Impl::compute_row(int k) const {
  auto row = std::make_shared<Row>();
  const auto uk = static_cast<std::size_t>(k);
  for (std::size_t j = 0; j < trajectories.size(); ++j) {
    if (j == uk || !trajectories[j]) continue;
    // Orient every pair as (lower, higher) index, as the brute-force search does.
    const std::size_t i_lo = std::min(uk, j);
    const std::size_t i_hi = std::max(uk, j);
    const detail::PairCheck check{trajectories[i_lo].get(),
                                  trajectories[i_hi].get(),
                                  radii[i_lo] + radii[i_hi],
                                  at_goal,
                                  body(i_lo),
                                  body(i_hi)};
    auto c = trajectories[i_lo]->follows_arcs() || trajectories[i_hi]->follows_arcs()
                 ? arc_pair_conflict(i_lo, i_hi)
                 : pair_conflict(check, *slabs[i_lo], *slabs[i_hi], grid);
    if (!c) continue;
    c->agent_i = static_cast<int>(i_lo);
    c->agent_j = static_cast<int>(i_hi);
    row->push_back(*c);
  }
  return row;
}

ConflictDetector::ConflictDetector(std::vector<double> radii, AtGoal at_goal)
    : ConflictDetector(std::move(radii), at_goal, ConflictDetectorSettings{}) {}

ConflictDetector::ConflictDetector(std::vector<double> radii, AtGoal at_goal,
                                   const ConflictDetectorSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  settings.validate();
  double sum = 0.0;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    if (std::isfinite(radii[k]) && radii[k] >= 0.0) {
      sum += radii[k];
      continue;
    }
    std::ostringstream msg;
    msg << "ConflictDetector: radius of agent " << k << " must be finite and >= 0 (got " << radii[k] << ")";
    throw std::invalid_argument(msg.str());
  }
  const std::size_t n = radii.size();
  impl_->mean_radius = n > 0 ? sum / static_cast<double>(n) : 0.0;
  impl_->radii = std::move(radii);
  impl_->at_goal = at_goal;
  if (settings.slab_width > 0.0) {
    impl_->grid.width = settings.slab_width;
    impl_->width_fixed = true;
  }
  impl_->trajectories.resize(n);
  impl_->slabs.resize(n);
  impl_->rows.resize(n);
  impl_->stamps.assign(n, 0);
}

namespace {

// The broadphase radius of a body: its bounding radius, grown for polygons so
// that every pair's box overlap covers shaped_reach (a disk paired with a
// polygon is grown too, as the pair's reach is).
std::vector<double> broadphase_radii(const std::vector<Body>& bodies) {
  std::vector<double> radii;
  radii.reserve(bodies.size());
  for (const Body& b : bodies) radii.push_back(b.bounding_radius() * (1.0 + 2.0 * kShapedClearance));
  return radii;
}

}  // namespace

ConflictDetector::ConflictDetector(std::vector<Body> bodies, AtGoal at_goal,
                                   const ConflictDetectorSettings& settings)
    : ConflictDetector(broadphase_radii(bodies), at_goal, settings) {
  impl_->bodies = std::move(bodies);
}

ConflictDetector::~ConflictDetector() = default;

ConflictDetector::ConflictDetector(const ConflictDetector& other)
    : impl_(std::make_unique<Impl>(*other.impl_)) {}

ConflictDetector& ConflictDetector::operator=(const ConflictDetector& other) {
  if (this != &other) impl_ = std::make_unique<Impl>(*other.impl_);
  return *this;
}

std::size_t ConflictDetector::size() const {
  return impl_->radii.size();
}

double ConflictDetector::slab_width() const {
  return impl_->grid.width;
}

void ConflictDetector::set_trajectory(int agent, std::shared_ptr<const Trajectory> trajectory) {
  Impl& im = *impl_;
  if (agent < 0 || static_cast<std::size_t>(agent) >= im.radii.size()) {
    std::ostringstream msg;
    msg << "ConflictDetector::set_trajectory: agent " << agent << " out of range [0, " << im.radii.size()
        << ")";
    throw std::out_of_range(msg.str());
  }
  require_well_formed("ConflictDetector::set_trajectory", static_cast<std::size_t>(agent), trajectory.get());
  const auto k = static_cast<std::size_t>(agent);
  im.trajectories[k] = std::move(trajectory);
  const Trajectory& tr = *im.trajectories[k];
  if (im.widen_for(tr))
    im.rebuild_slabs();
  else
    im.slabs[k] = std::make_shared<const detail::AgentSlabs>(
        detail::build_agent_slabs(tr, im.radii[k], im.grid, im.at_goal));
  im.stamps[k] = ++im.clock;
  im.rows[k] = im.compute_row(agent);
}

void ConflictDetector::set_trajectories(std::vector<std::shared_ptr<const Trajectory>> trajectories) {
  Impl& im = *impl_;
  if (trajectories.size() != im.radii.size()) {
    std::ostringstream msg;
    msg << "ConflictDetector::set_trajectories: got " << trajectories.size() << " trajectories for "
        << im.radii.size() << " agents";
    throw std::invalid_argument(msg.str());
  }
  for (std::size_t k = 0; k < trajectories.size(); ++k)
    require_well_formed("ConflictDetector::set_trajectories", k, trajectories[k].get());
  im.trajectories = std::move(trajectories);
  for (const auto& tr : im.trajectories) im.widen_for(*tr);
  im.rebuild_slabs();
  if (im.any_arcs()) {
    // Row by row, as set_trajectory for k = 0, 1, ... (each pair read from the later row).
    for (std::size_t k = 0; k < im.trajectories.size(); ++k) {
      im.stamps[k] = ++im.clock;
      im.rows[k] = im.compute_row(static_cast<int>(k));
    }
    return;
  }
  std::vector<detail::BatchAgent> agents;
  for (std::size_t k = 0; k < im.trajectories.size(); ++k)
    agents.push_back({im.trajectories[k].get(), im.slabs[k].get(), im.radii[k], im.body(k)});
  // Stamps rise with the index, so pair (i < j) lives in row j.
  std::vector<Row> rows(im.trajectories.size());
  for (const Conflict& c : detail::all_pairs_first_conflicts(agents, im.at_goal, im.grid))
    rows[static_cast<std::size_t>(c.agent_j)].push_back(c);
  for (std::size_t k = 0; k < rows.size(); ++k) {
    im.stamps[k] = ++im.clock;
    im.rows[k] = std::make_shared<const Row>(std::move(rows[k]));
  }
}

std::optional<Conflict> ConflictDetector::earliest_conflict() const {
  std::optional<Conflict> best;
  impl_->for_each_conflict([&](const Conflict& c) {
    if (!best || earlier(c, *best)) best = c;
  });
  return best;
}

std::vector<Conflict> ConflictDetector::all_conflicts() const {
  std::vector<Conflict> out;
  impl_->for_each_conflict([&](const Conflict& c) { out.push_back(c); });
  std::sort(out.begin(), out.end(), earlier);
  return out;
}

std::size_t ConflictDetector::conflict_count() const {
  std::size_t n = 0;
  impl_->for_each_conflict([&](const Conflict&) { ++n; });
  return n;
}

}  // namespace cecbs
