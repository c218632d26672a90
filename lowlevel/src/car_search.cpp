#include "car_search.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>

namespace cecbs::car_detail {

namespace {

// Nodes compared by curve length when steering: the few nearest by distance.
constexpr std::size_t kNearestByDistance = 6;
// Neighbours considered for the parent and for rewiring: the nearest within the radius.
constexpr std::size_t kMaxNeighbours = 10;
// A path found is improved until the tree has grown by this share of its size
// since the last improvement (plus kPatienceNodes).
constexpr double kPatienceShare = 0.5;
constexpr std::size_t kPatienceNodes = 50;
// Samples drawn per node of the budget at most (most are blocked in a cramped map).
constexpr std::size_t kSamplesPerNode = 4;
// The straight drives out of the start and into the goal: kLeads lengths from
// the body's covering radius on, each twice the last.
constexpr int kLeads = 4;

struct Node {
  Pose q;
  int parent = -1;
  double cost = 0.0;
  CarCurve in;  // from the parent's pose (empty for the root)
  std::vector<int> children;
};

// The first `length` of the curve.
CarCurve cut(const CarCurve& c, double length) {
  CarCurve out{c.start, {}};
  double left = length;
  for (const CurvePiece& p : c.pieces) {
    if (left <= 0.0) break;
    CurvePiece q = p;
    q.length = std::min(p.length, left);
    left -= q.length;
    out.pieces.push_back(q);
  }
  return out;
}

class Search {
 public:
  Search(const Agent& agent, const Rect& region, const CarSearchSettings& s, const MotionCheck& clear,
         Rng& rng, const TerminationCondition& stop)
      : agent_(agent), region_(region), s_(s), clear_(clear), rng_(rng), stop_(stop) {
    R_ = agent.kinematics.turning_radius;
    reverse_ = agent.kinematics.reverse;
    for (double d = agent.body.bounding_radius(), k = 0; k < kLeads; ++k, d *= 2.0) leads_.push_back(d);
    gamma_ = 2.0 * std::sqrt(1.5 * region.area() / std::numbers::pi);
  }

  CarSearchResult run() {
    CarSearchResult out;
    const Pose start{agent_.start, agent_.start_theta};
    nodes_.push_back({start, -1, 0.0, {}, {}});
    for (const bool back : {false, true}) {
      if (back && !reverse_) continue;
      for (const double d : leads_) {
        CarCurve lead{start, {{d, 0.0, back}}};
        if (!curve_clear(clear_, lead)) break;
        const Pose q = lead.end();
        nodes_.push_back({q, 0, d, std::move(lead), {}});
        nodes_[0].children.push_back(static_cast<int>(nodes_.size() - 1));
      }
    }
    const std::size_t first = nodes_.size();
    if (s_.direct) {
      for (std::size_t k = 0; k < first; ++k) try_goal(static_cast<int>(k), true);
      if (!links_.empty()) return path(out);
    }
    std::size_t last_better = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t samples = 0;
         nodes_.size() < s_.nodes && samples < kSamplesPerNode * s_.nodes && !stop_.should_stop();
         ++samples) {
      const std::optional<int> added = grow();
      if (!added) continue;
      try_goal(*added, false);
      const double now = best_cost();
      if (now < best) {
        best = now;
        last_better = nodes_.size();
      }
      if (std::isfinite(best) &&
          static_cast<double>(nodes_.size()) >=
              static_cast<double>(last_better) * (1.0 + kPatienceShare) + static_cast<double>(kPatienceNodes))
        break;
    }
    return path(out);
  }

 private:
  CarSearchResult& path(CarSearchResult& out) const {
    out.nodes = nodes_.size();
    const std::optional<std::size_t> link = best_link();
    if (!link) return out;
    const auto& [node, curve] = links_[*link];
    for (int k = node; k > 0; k = nodes_[static_cast<std::size_t>(k)].parent)
      out.curves.push_back(nodes_[static_cast<std::size_t>(k)].in);
    std::reverse(out.curves.begin(), out.curves.end());
    out.curves.push_back(curve);
    return out;
  }

  std::vector<Pose> goal_poses(const Pose& from) const {
    if (agent_.goal_theta) return {{agent_.goal, *agent_.goal_theta}};
    std::vector<Pose> out;
    for (int k = 0; k < kGoalHeadings; ++k)
      out.push_back({agent_.goal, 2.0 * std::numbers::pi * k / kGoalHeadings});
    const Vec2 d = agent_.goal - from.p;
    if (d.norm() > 0.0) out.push_back({agent_.goal, std::atan2(d.y(), d.x())});
    return out;
  }

  // The shortest clear way from `from` to the goal shorter than `limit`: a
  // shortest curve, or one to a body radius before the goal and the straight
  // drive in.
  std::optional<CarCurve> best_goal_curve(const Pose& from, double limit) const {
    std::vector<std::pair<double, CarCurve>> candidates;
    const auto add = [&](CarCurve c) {
      const double len = c.length();
      if (len < limit) candidates.emplace_back(len, std::move(c));
    };
    for (const Pose& g : goal_poses(from)) {
      add(shortest_car_curve(from, g, R_, reverse_));
      const Vec2 h(std::cos(g.theta), std::sin(g.theta));
      for (const bool back : {false, true}) {
        if (back && !reverse_) continue;
        for (const double d : leads_) {
          const Pose before{g.p + (back ? d : -d) * h, g.theta};
          CarCurve c = shortest_car_curve(from, before, R_, reverse_);
          c.pieces.push_back({d, 0.0, back});
          add(std::move(c));
        }
      }
    }
    std::stable_sort(candidates.begin(), candidates.end(),
                     [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto& [len, c] : candidates)
      if (curve_clear(clear_, c)) return std::move(c);
    return std::nullopt;
  }

  Pose sample() {
    const double u = uniform01(rng_);
    const double theta = uniform(rng_, -std::numbers::pi, std::numbers::pi);
    if (u < s_.goal_bias) return {agent_.goal, agent_.goal_theta.value_or(theta)};
    const Rect& b = region_;
    const auto [x, y] = uniform_xy(rng_, b.min.x(), b.max.x(), b.min.y(), b.max.y());
    return {{x, y}, theta};
  }

  // Indices of the nodes nearest to p by distance, at most `count`, within `radius`.
  std::vector<int> nearest(const Vec2& p, std::size_t count, double radius) const {
    std::vector<std::pair<double, int>> near;
    const double r2 = radius * radius;
    for (std::size_t k = 0; k < nodes_.size(); ++k) {
      const double d2 = (nodes_[k].q.p - p).squaredNorm();
      if (d2 <= r2) near.emplace_back(d2, static_cast<int>(k));
    }
    const std::size_t keep = std::min(count, near.size());
    std::partial_sort(near.begin(), near.begin() + static_cast<std::ptrdiff_t>(keep), near.end());
    std::vector<int> out;
    for (std::size_t k = 0; k < keep; ++k) out.push_back(near[k].second);
    return out;
  }

  double neighbour_radius() const {
    const double n = static_cast<double>(nodes_.size() + 1);
    return std::min(s_.radius_cap, std::max(s_.step, gamma_ * std::sqrt(std::log(n) / n)));
  }

  std::optional<int> grow() {
    const Pose target = sample();
    int from = -1;
    double from_len = std::numeric_limits<double>::infinity();
    for (int k : nearest(target.p, kNearestByDistance, std::numeric_limits<double>::infinity())) {
      const double len = car_distance(nodes_[static_cast<std::size_t>(k)].q, target, R_, reverse_);
      if (len < from_len) {
        from_len = len;
        from = k;
      }
    }
    if (from < 0 || !(from_len > 1e-9 * std::max(1.0, R_))) return std::nullopt;
    CarCurve steer = shortest_car_curve(nodes_[static_cast<std::size_t>(from)].q, target, R_, reverse_);
    if (steer.length() > s_.step) steer = cut(steer, s_.step);
    if (!curve_clear(clear_, steer)) return std::nullopt;
    const Pose q = steer.end();
    // Choose the parent: the cheapest clear one among the neighbours.
    int parent = from;
    double cost = nodes_[static_cast<std::size_t>(from)].cost + steer.length();
    CarCurve in = std::move(steer);
    const std::vector<int> near = nearest(q.p, kMaxNeighbours, neighbour_radius());
    std::vector<std::pair<double, int>> options;
    for (int k : near) {
      if (k == from) continue;
      const double c = nodes_[static_cast<std::size_t>(k)].cost +
                       car_distance(nodes_[static_cast<std::size_t>(k)].q, q, R_, reverse_);
      if (c < cost) options.emplace_back(c, k);
    }
    std::stable_sort(options.begin(), options.end());
    for (const auto& [c, k] : options) {
      CarCurve alt = shortest_car_curve(nodes_[static_cast<std::size_t>(k)].q, q, R_, reverse_);
      if (!curve_clear(clear_, alt)) continue;
      parent = k;
      cost = nodes_[static_cast<std::size_t>(k)].cost + alt.length();
      in = std::move(alt);
      break;
    }
    const int id = static_cast<int>(nodes_.size());
    nodes_.push_back({q, parent, cost, std::move(in), {}});
    nodes_[static_cast<std::size_t>(parent)].children.push_back(id);
    rewire(id, near);
    return id;
  }

  void rewire(int id, const std::vector<int>& near) {
    for (int m : near) {
      Node& nm = nodes_[static_cast<std::size_t>(m)];
      if (m == nodes_[static_cast<std::size_t>(id)].parent || m == 0) continue;
      CarCurve c = shortest_car_curve(nodes_[static_cast<std::size_t>(id)].q, nm.q, R_, reverse_);
      const double cost = nodes_[static_cast<std::size_t>(id)].cost + c.length();
      if (!(cost < nm.cost * (1.0 - 1e-12)) || !curve_clear(clear_, c)) continue;
      auto& siblings = nodes_[static_cast<std::size_t>(nm.parent)].children;
      siblings.erase(std::find(siblings.begin(), siblings.end(), m));
      nm.parent = id;
      nm.in = std::move(c);
      nodes_[static_cast<std::size_t>(id)].children.push_back(m);
      lower_costs(m, cost - nm.cost);
    }
  }

  // Adds `delta` (< 0) to the cost of node m and of its subtree.
  void lower_costs(int m, double delta) {
    std::vector<int> subtree{m};
    while (!subtree.empty()) {
      const int k = subtree.back();
      subtree.pop_back();
      Node& n = nodes_[static_cast<std::size_t>(k)];
      n.cost += delta;
      subtree.insert(subtree.end(), n.children.begin(), n.children.end());
    }
  }

  // Links node `id` to the goal when that is cheaper than the best way so
  // far; only from nodes near the goal unless `anywhere`.
  void try_goal(int id, bool anywhere) {
    const Node& n = nodes_[static_cast<std::size_t>(id)];
    if (!anywhere && (n.q.p - agent_.goal).norm() > std::max(2.0 * s_.step, neighbour_radius())) return;
    const double limit = best_cost() - n.cost;
    if (!(limit > 0.0)) return;
    if (auto c = best_goal_curve(n.q, limit)) links_.emplace_back(id, std::move(*c));
  }

  std::optional<std::size_t> best_link() const {
    std::optional<std::size_t> best;
    double cost = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < links_.size(); ++k) {
      const double c = nodes_[static_cast<std::size_t>(links_[k].first)].cost + links_[k].second.length();
      if (c < cost) {
        cost = c;
        best = k;
      }
    }
    return best;
  }

  double best_cost() const {
    const std::optional<std::size_t> k = best_link();
    if (!k) return std::numeric_limits<double>::infinity();
    return nodes_[static_cast<std::size_t>(links_[*k].first)].cost + links_[*k].second.length();
  }

  const Agent& agent_;
  const Rect& region_;
  const CarSearchSettings& s_;
  const MotionCheck& clear_;
  Rng& rng_;
  const TerminationCondition& stop_;
  double R_ = 1.0;
  bool reverse_ = false;
  std::vector<double> leads_;  // the straight drives out of the start and into the goal
  double gamma_ = 1.0;
  std::vector<Node> nodes_;
  std::vector<std::pair<int, CarCurve>> links_;  // a node and its clear curve to the goal
};

}  // namespace

bool curve_clear(const MotionCheck& clear, const CarCurve& curve) {
  const Trajectory tr = car_trajectory(curve, 1.0);
  if (tr.size() == 1) return clear({tr[0].p, tr[0].theta}, {tr[0].p, tr[0].theta});
  for (std::size_t k = 0; k + 1 < tr.size(); ++k)
    if (!clear({tr[k].p, tr[k].theta}, {tr[k + 1].p, tr[k + 1].theta})) return false;
  return true;
}

CarSearchResult car_search(const Agent& agent, const Rect& region, const CarSearchSettings& settings,
                           const MotionCheck& clear, Rng& rng, const TerminationCondition& stop) {
  Search search(agent, region, settings, clear, rng, stop);
  return search.run();
}

std::vector<CarCurve> shortcut_curves(const Agent& agent, std::vector<CarCurve> curves,
                                      const MotionCheck& clear, const TerminationCondition& stop) {
  if (curves.size() < 2) return curves;
  const double R = agent.kinematics.turning_radius;
  const bool reverse = agent.kinematics.reverse;
  std::vector<CarCurve> out;
  std::size_t i = 0;
  while (i < curves.size()) {
    bool joined = false;
    double along = 0.0;
    for (std::size_t k = i; k < curves.size(); ++k) along += curves[k].length();
    for (std::size_t j = curves.size(); j > i + 1 && !stop.should_stop(); --j) {
      CarCurve c = shortest_car_curve(curves[i].start, curves[j - 1].end(), R, reverse);
      if (c.length() < along * (1.0 - 1e-12) && curve_clear(clear, c)) {
        out.push_back(std::move(c));
        i = j;
        joined = true;
        break;
      }
      along -= curves[j - 1].length();
    }
    if (!joined) out.push_back(std::move(curves[i++]));
  }
  return out;
}

}  // namespace cecbs::car_detail
