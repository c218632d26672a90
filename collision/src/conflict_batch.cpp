#include "conflict_batch.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

#include "conflict_windows.hpp"

namespace cecbs::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Index of pair (i, j), i < j, in the packed upper triangle of n agents.
std::size_t pair_index(std::size_t i, std::size_t j, std::size_t n) {
  return i * (2 * n - i - 1) / 2 + (j - i - 1);
}

// The sweep state of one slab: every agent's box (or none where it is gone),
// and the agents ordered by x_lo. The order is kept from the previous slab and
// repaired by insertion sort, which is nearly linear because agents move little
// from one slab to the next.
class SlabSweep {
 public:
  explicit SlabSweep(std::size_t n) : boxes_(n), present_(n), order_(n) {
    for (std::size_t k = 0; k < n; ++k) order_[k] = k;
  }

  void load(const std::vector<BatchAgent>& agents, std::int64_t s) {
    for (std::size_t k = 0; k < agents.size(); ++k) {
      const SlabBox* box = agents[k].slabs->at(s);
      present_[k] = box != nullptr;
      boxes_[k] = box ? *box : SlabBox{kInf, kInf, kInf, kInf};
    }
    for (std::size_t m = 1; m < order_.size(); ++m) {
      const std::size_t k = order_[m];
      std::size_t q = m;
      for (; q > 0 && boxes_[order_[q - 1]].x_lo > boxes_[k].x_lo; --q) order_[q] = order_[q - 1];
      order_[q] = k;
    }
  }

  // Calls f(i, j) with i < j for every pair whose boxes overlap.
  template <class F>
  void for_each_overlap(F&& f) const {
    for (std::size_t m = 0; m < order_.size(); ++m) {
      const std::size_t ka = order_[m];
      if (!present_[ka]) break;  // absent agents sort last
      const SlabBox& a = boxes_[ka];
      for (std::size_t q = m + 1; q < order_.size(); ++q) {
        const std::size_t kb = order_[q];
        const SlabBox& b = boxes_[kb];
        if (!present_[kb] || b.x_lo > a.x_hi) break;
        if (a.y_lo <= b.y_hi && b.y_lo <= a.y_hi) f(std::min(ka, kb), std::max(ka, kb));
      }
    }
  }

 private:
  std::vector<SlabBox> boxes_;
  std::vector<char> present_;
  std::vector<std::size_t> order_;
};

}  // namespace

std::vector<Conflict> all_pairs_first_conflicts(const std::vector<BatchAgent>& agents, AtGoal at_goal,
                                                const SlabGrid& grid) {
  std::vector<Conflict> out;
  const std::size_t n = agents.size();
  if (n < 2) return out;
  std::int64_t s_lo = agents.front().slabs->first;
  std::int64_t s_hi = agents.front().slabs->last;
  for (const BatchAgent& a : agents) {
    s_lo = std::min(s_lo, a.slabs->first);
    s_hi = std::max(s_hi, a.slabs->last);
  }
  std::vector<PairWindow> windows(n * (n - 1) / 2);
  const auto check_of = [&](std::size_t i, std::size_t j) {
    return PairCheck{agents[i].trajectory, agents[j].trajectory, agents[i].radius + agents[j].radius, at_goal,
                     agents[i].body,       agents[j].body};
  };
  const auto record = [&](std::size_t i, std::size_t j, std::optional<Conflict> c) {
    if (!c) return;
    c->agent_i = static_cast<int>(i);
    c->agent_j = static_cast<int>(j);
    out.push_back(*c);
  };
  // Slabs before s_lo or after s_hi hold only stationary agents, covered by the
  // sweeps of the first and last slab (see pair_conflict in conflict_detector.cpp).
  SlabSweep sweep(n);
  for (std::int64_t s = s_lo; s <= s_hi; ++s) {
    sweep.load(agents, s);
    const double t_lo = grid.start(s);
    const double t_hi = grid.start(s + 1);
    sweep.for_each_overlap([&](std::size_t i, std::size_t j) {
      PairWindow& w = windows[pair_index(i, j, n)];
      if (!w.done) record(i, j, add_window(w, t_lo, t_hi, check_of(i, j)));
    });
  }
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      record(i, j, flush_window(windows[pair_index(i, j, n)], check_of(i, j)));
  return out;
}

}  // namespace cecbs::detail
