// DiskShortestPaths: one query joins the start and the goal to the corner graph
// (disk_path_graph.hpp) and runs A* with the straight-line distance to the goal,
// which is consistent because no edge is shorter than its chord.

#include "cecbs/free_space/disk_shortest_path.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <queue>
#include <stdexcept>
#include <unordered_map>
#include <utility>

#include "disk_path_graph.hpp"

namespace cecbs {

namespace {

using disk_path::Corner;
using disk_path::Edge;
using disk_path::Graph;
using disk_path::Node;
using disk_path::Scratch;
using disk_path::Touch;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The nodes and edges one query adds: ids from graph.nodes.size() on; the start
// is the first, the goal the second.
class QueryGraph {
 public:
  QueryGraph(const Graph& g, const Vec2& start, const Vec2& goal)
      : g_(g), base_(static_cast<int>(g.nodes.size())) {
    add({start, -1, 0, 0.0, -1});
    add({goal, -1, 0, 0.0, -1});
  }

  int start() const { return base_; }
  int goal() const { return base_ + 1; }
  int size() const { return base_ + static_cast<int>(local_.size()); }
  const Node& node(int v) const {
    return v < base_ ? g_.nodes[static_cast<std::size_t>(v)] : local_[static_cast<std::size_t>(v - base_)];
  }
  void join(Scratch& scratch);
  template <class Visit>
  void for_edges(int v, Visit&& visit) const {
    if (v >= base_) {
      for (const Edge& e : out_[static_cast<std::size_t>(v - base_)]) visit(e);
      return;
    }
    for (int k = g_.adj_start[static_cast<std::size_t>(v)]; k < g_.adj_start[static_cast<std::size_t>(v) + 1];
         ++k)
      visit(g_.adj[static_cast<std::size_t>(k)]);
    const auto it = extra_.find(v);
    if (it != extra_.end())
      for (const Edge& e : it->second) visit(e);
  }

 private:
  int add(const Node& v) {
    local_.push_back(v);
    out_.emplace_back();
    return base_ + static_cast<int>(local_.size()) - 1;
  }
  void join_end(int corner, bool from_start, Scratch& scratch, std::vector<int>& added);
  void join_on_rail(int v, bool from_start);

  const Graph& g_;
  const int base_;
  std::vector<Node> local_;
  std::vector<std::vector<Edge>> out_;                // out-edges of the local nodes
  std::unordered_map<int, std::vector<Edge>> extra_;  // graph node -> local node (arcs onto goal tangents)
};

// Tangents from the start (or to the goal) to corner k whose touch point is on a
// free piece and whose segment is free.
void QueryGraph::join_end(int k, bool from_start, Scratch& scratch, std::vector<int>& added) {
  const Corner& cn = g_.corners[static_cast<std::size_t>(k)];
  const Vec2 p = node(from_start ? start() : goal()).p;
  for (const Touch& t : disk_path::point_tangents(p, cn.c, cn.rho)) {
    if (!disk_path::in_arc(cn, (t.p - cn.c) / cn.rho)) continue;
    double a = disk_path::local_angle(cn, t.p);
    const int piece = disk_path::find_piece(cn, a);
    if (piece < 0 || !g_.fs.segment_free(p, t.p, scratch)) continue;
    // A path reaching the goal wraps the opposite way to one leaving it.
    const int v = add({t.p, k, from_start ? t.dir : -t.dir, a, piece});
    const double w = (t.p - p).norm();
    if (from_start)
      out_[static_cast<std::size_t>(start() - base_)].push_back({v, w});
    else
      out_[static_cast<std::size_t>(v - base_)].push_back({goal(), w});
    join_on_rail(v, from_start);
    added.push_back(v);
  }
}

// Arc from a start tangent to the next rail node, or from the rail node before a
// goal tangent to it.
void QueryGraph::join_on_rail(int v, bool from_start) {
  const Node& n = node(v);
  const int other = g_.rail_neighbour(n.corner, n.dir, n.angle, from_start);
  if (other < 0 || node(other).piece != n.piece) return;
  const double w = g_.corners[static_cast<std::size_t>(n.corner)].rho * std::abs(node(other).angle - n.angle);
  if (from_start)
    out_[static_cast<std::size_t>(v - base_)].push_back({other, w});
  else
    extra_[other].push_back({v, w});
}

void QueryGraph::join(Scratch& scratch) {
  for (int k = 0; k < static_cast<int>(g_.corners.size()); ++k) {
    std::vector<int> from_start, to_goal;
    join_end(k, true, scratch, from_start);
    join_end(k, false, scratch, to_goal);
    // Start tangent -> goal tangent along the same arc (no graph node between
    // them is needed for this one).
    for (int s : from_start)
      for (int t : to_goal) {
        const Node& a = node(s);
        const Node& b = node(t);
        const double sweep = (b.angle - a.angle) * a.dir;
        if (a.dir == b.dir && a.piece == b.piece && sweep >= 0.0)
          out_[static_cast<std::size_t>(s - base_)].push_back(
              {t, g_.corners[static_cast<std::size_t>(k)].rho * sweep});
      }
  }
}

// A* from the start to the goal; the predecessor of every settled node.
std::pair<double, std::vector<int>> astar(const QueryGraph& q) {
  const Vec2 goal = q.node(q.goal()).p;
  std::vector<double> dist(static_cast<std::size_t>(q.size()), kInf);
  std::vector<int> prev(static_cast<std::size_t>(q.size()), -1);
  using Item = std::pair<double, int>;  // (dist + straight-line estimate, node)
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[static_cast<std::size_t>(q.start())] = 0.0;
  open.push({(goal - q.node(q.start()).p).norm(), q.start()});
  while (!open.empty()) {
    // Plain variables, not a structured binding: the lambda below captures u (clang 14
    // does not capture structured bindings).
    const double f = open.top().first;
    const int u = open.top().second;
    open.pop();
    const double du = dist[static_cast<std::size_t>(u)];
    if (f > du + (goal - q.node(u).p).norm()) continue;  // stale entry
    if (u == q.goal()) break;
    q.for_edges(u, [&](const Edge& e) {
      const double d = du + e.w;
      if (d < dist[static_cast<std::size_t>(e.to)]) {
        dist[static_cast<std::size_t>(e.to)] = d;
        prev[static_cast<std::size_t>(e.to)] = u;
        open.push({d + (goal - q.node(e.to).p).norm(), e.to});
      }
    });
  }
  return {dist[static_cast<std::size_t>(q.goal())], std::move(prev)};
}

// Start, the points where a segment begins or ends, goal (arcs join nodes of
// one corner), and the centre of each leg that is an arc.
void set_waypoints(const QueryGraph& q, const Graph& g, const std::vector<int>& prev, ShortestPath& out) {
  std::vector<int> path;
  for (int v = q.goal(); v >= 0; v = prev[static_cast<std::size_t>(v)]) path.push_back(v);
  std::reverse(path.begin(), path.end());
  const Vec2 straight(kNaN, kNaN);
  // Two corners of one circle (the graph joins them only by arcs and junctions)
  // make one arc leg.
  auto one_circle = [&](int a, int b) {
    if (a == b) return true;
    if (a < 0 || b < 0) return false;
    const Corner& ka = g.corners[static_cast<std::size_t>(a)];
    const Corner& kb = g.corners[static_cast<std::size_t>(b)];
    return ka.c == kb.c && ka.rho == kb.rho;
  };
  for (std::size_t i = 0; i < path.size(); ++i) {
    const int c = q.node(path[i]).corner;
    const bool segment_in = i == 0 || !one_circle(q.node(path[i - 1]).corner, c);
    const bool segment_out = i + 1 == path.size() || !one_circle(q.node(path[i + 1]).corner, c);
    if (!segment_in && !segment_out) continue;
    // A waypoint reached along its corner's rail ends an arc leg.
    if (!out.waypoints.empty()) {
      out.arc_centres.push_back(segment_in ? straight : g.corners[static_cast<std::size_t>(c)].c);
      out.arc_obstacle_radii.push_back(segment_in ? kNaN : g.corners[static_cast<std::size_t>(c)].rho - g.r);
    }
    out.waypoints.push_back(q.node(path[i]).p);
  }
}

}  // namespace

std::vector<Vec2> tangent_polyline(const ShortestPath& path, double radius, double max_turn) {
  if (!(max_turn > 0.0 && max_turn <= std::numbers::pi / 2))
    throw std::invalid_argument("tangent_polyline: max_turn must be in (0, pi/2]");
  std::vector<Vec2> out;
  if (path.waypoints.empty()) return out;
  out.push_back(path.waypoints.front());
  for (std::size_t k = 0; k + 1 < path.waypoints.size(); ++k) {
    const Vec2& a = path.waypoints[k];
    const Vec2& b = path.waypoints[k + 1];
    const Vec2 c = k < path.arc_centres.size() ? path.arc_centres[k] : Vec2(kNaN, kNaN);
    if (c.allFinite()) {
      // The radius about a box corner; larger by R about a circle obstacle.
      const double rho = k < path.arc_obstacle_radii.size() && path.arc_obstacle_radii[k] > 0.0
                             ? radius + path.arc_obstacle_radii[k]
                             : radius;
      const Vec2 u = a - c;
      const Vec2 v = b - c;
      const double sweep = std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
      const double n = std::ceil(std::abs(sweep) / max_turn);
      const double delta = sweep / n;
      const double a0 = std::atan2(u.y(), u.x());
      const double reach = rho / std::cos(0.5 * delta);
      for (double i = 0.0; i < n; i += 1.0) {
        const double angle = a0 + (i + 0.5) * delta;
        out.push_back(c + reach * Vec2(std::cos(angle), std::sin(angle)));
      }
    }
    out.push_back(b);
  }
  return out;
}

struct DiskShortestPaths::Impl {
  Impl(const Map& map, double radius) : graph(map, radius) {}
  Graph graph;
};

DiskShortestPaths::DiskShortestPaths(const Map& map, double radius)
    : impl_(std::make_unique<Impl>(map, radius)) {}
DiskShortestPaths::~DiskShortestPaths() = default;
DiskShortestPaths::DiskShortestPaths(DiskShortestPaths&&) noexcept = default;
DiskShortestPaths& DiskShortestPaths::operator=(DiskShortestPaths&&) noexcept = default;

ShortestPath DiskShortestPaths::shortest_path(const Vec2& start, const Vec2& goal) const {
  const Graph& g = impl_->graph;
  ShortestPath out;
  if (!start.allFinite() || !goal.allFinite() || !g.fs.point_free(start) || !g.fs.point_free(goal))
    return out;
  if (start == goal) {
    out.length = 0.0;
    out.waypoints = {start};
    return out;
  }
  Scratch scratch(g.map.obstacles.size());
  if (g.fs.segment_free(start, goal, scratch)) {  // nothing is shorter than the straight line
    out.length = (goal - start).norm();
    out.waypoints = {start, goal};
    out.arc_centres = {Vec2(kNaN, kNaN)};
    out.arc_obstacle_radii = {kNaN};
    return out;
  }
  QueryGraph q(g, start, goal);
  q.join(scratch);
  auto [length, prev] = astar(q);
  out.length = length;
  if (std::isfinite(length)) set_waypoints(q, g, prev, out);
  return out;
}

double DiskShortestPaths::radius() const {
  return impl_->graph.r;
}
const Map& DiskShortestPaths::map() const {
  return impl_->graph.map;
}
std::size_t DiskShortestPaths::corner_count() const {
  return impl_->graph.corners.size();
}
std::size_t DiskShortestPaths::node_count() const {
  return impl_->graph.nodes.size();
}
std::size_t DiskShortestPaths::edge_count() const {
  return impl_->graph.adj.size();
}

ShortestPath shortest_disk_path(const Map& map, double radius, const Vec2& start, const Vec2& goal) {
  return DiskShortestPaths(map, radius).shortest_path(start, goal);
}

}  // namespace cecbs
