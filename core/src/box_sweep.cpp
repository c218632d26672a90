#include <algorithm>
#include <limits>

#include "box_sweep_internal.hpp"

namespace cecbs::detail {

namespace {

bool finite(const Rect& r) {
  return r.min.allFinite() && r.max.allFinite();
}

bool meet(const Rect& p, const Rect& q) {
  return p.min.x() <= q.max.x() && q.min.x() <= p.max.x() && p.min.y() <= q.max.y() && q.min.y() <= p.max.y();
}

// 0 for x, 1 for y: the axis of the wider spread of the box centres.
int sweep_axis(const std::vector<const std::vector<Rect>*>& sets) {
  Vec2 lo = Vec2::Constant(std::numeric_limits<double>::infinity());
  Vec2 hi = -lo;
  for (const std::vector<Rect>* set : sets)
    for (const Rect& r : *set) {
      if (!finite(r)) continue;
      const Vec2 c = 0.5 * (r.min + r.max);
      lo = lo.cwiseMin(c);
      hi = hi.cwiseMax(c);
    }
  return (hi.y() - lo.y()) > (hi.x() - lo.x()) ? 1 : 0;
}

// A box in the sweep: which list it comes from (0 = a, 1 = b) and its index there.
struct Item {
  int set;
  std::size_t index;
};

}  // namespace

std::vector<std::pair<std::size_t, std::size_t>> meeting_boxes(const std::vector<Rect>& a,
                                                               const std::vector<Rect>& b, bool self) {
  const std::vector<Rect>* lists[2] = {&a, self ? &a : &b};
  const int axis = sweep_axis(self ? std::vector<const std::vector<Rect>*>{&a}
                                   : std::vector<const std::vector<Rect>*>{&a, &b});
  const auto box = [&](const Item& it) -> const Rect& { return (*lists[it.set])[it.index]; };
  std::vector<Item> order;
  for (int set = 0; set < (self ? 1 : 2); ++set)
    for (std::size_t k = 0; k < lists[set]->size(); ++k)
      if (finite((*lists[set])[k])) order.push_back({set, k});
  std::sort(order.begin(), order.end(), [&](const Item& p, const Item& q) {
    const double lp = box(p).min[axis], lq = box(q).min[axis];
    return lp != lq ? lp < lq : (p.set != q.set ? p.set < q.set : p.index < q.index);
  });
  // Boxes whose stretch on the axis may still reach the next ones, per list.
  std::vector<std::size_t> active[2];
  std::vector<std::pair<std::size_t, std::size_t>> out;
  for (const Item& it : order) {
    const Rect& r = box(it);
    for (std::vector<std::size_t>& list : active) {
      const int set = &list == &active[0] ? 0 : 1;
      std::erase_if(list, [&](std::size_t k) { return (*lists[set])[k].max[axis] < r.min[axis]; });
    }
    const int other = self ? 0 : 1 - it.set;
    for (const std::size_t k : active[other]) {
      if (!meet(r, (*lists[other])[k])) continue;
      if (self)
        out.emplace_back(std::min(k, it.index), std::max(k, it.index));
      else
        out.emplace_back(it.set == 0 ? it.index : k, it.set == 0 ? k : it.index);
    }
    active[it.set].push_back(it.index);
  }
  if (self)
    std::sort(out.begin(), out.end(), [](const auto& p, const auto& q) {
      return p.second != q.second ? p.second < q.second : p.first < q.first;
    });
  else
    std::sort(out.begin(), out.end());
  return out;
}

}  // namespace cecbs::detail
