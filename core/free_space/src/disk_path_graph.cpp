// The tangent graph of disk_path_graph.hpp: kept corners, common tangents,
// rails of tangent points joined by arcs, compressed adjacency.

#include "disk_path_graph.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "cecbs/core/number_text.hpp"

namespace cecbs::disk_path {

namespace {

constexpr double kHalfPi = std::numbers::pi / 2.0;
constexpr double kAngleTol = 1e-12;  // a tangent point this close to a free piece is on it

}  // namespace

int wrap_dir(const Vec2& d, const Vec2& c, const Vec2& p) {
  return cross(d, c - p) > 0.0 ? 1 : -1;
}

namespace {

bool in_quarter(int q, const Vec2& u) {
  const double sx = q == 0 || q == 3 ? u.x() : -u.x();
  const double sy = q == 0 || q == 1 ? u.y() : -u.y();
  return sx >= -kAngleTol && sy >= -kAngleTol;
}

}  // namespace

bool in_arc(const Corner& k, const Vec2& u) {
  if (k.quadrant >= 0) return in_quarter(k.quadrant, u);
  // The arc is narrower than pi: between its end directions.
  return cross(k.first, u) >= -kAngleTol && cross(u, k.last) >= -kAngleTol;
}

double local_angle(const Corner& k, const Vec2& p) {
  const Vec2 d = p - k.c;
  double a = std::atan2(d.y(), d.x()) - k.phi0;
  while (a > std::numbers::pi) a -= 2.0 * std::numbers::pi;
  while (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

int find_piece(const Corner& k, double& a) {
  for (std::size_t i = 0; i < k.free.size(); ++i)
    if (a >= k.free[i].lo - kAngleTol && a <= k.free[i].hi + kAngleTol) {
      a = std::clamp(a, k.free[i].lo, k.free[i].hi);
      return static_cast<int>(i);
    }
  return -1;
}

std::vector<Touch> point_tangents(const Vec2& p, const Vec2& c, double r) {
  const Vec2 d = c - p;
  const double dist = d.norm();
  if (dist <= r) {
    if (dist <= 0.0) return {};
    const Vec2 on = c - r * d / dist;
    return {{on, 1}, {on, -1}};
  }
  const double alpha = std::asin(r / dist);
  const double len = std::sqrt(dist * dist - r * r);
  const Vec2 u = d / dist;
  std::vector<Touch> out;
  for (double s : {-1.0, 1.0}) {
    const double ca = std::cos(s * alpha), sa = std::sin(s * alpha);
    const Vec2 t = p + len * Vec2(ca * u.x() - sa * u.y(), sa * u.x() + ca * u.y());
    out.push_back({t, wrap_dir(t - p, c, t)});
  }
  return out;
}

namespace {

bool finite_rect(const Rect& rc) {
  return rc.min.allFinite() && rc.max.allFinite();
}

double checked_radius(const Map& m, double radius) {
  if (!std::isfinite(radius) || radius <= 0.0)
    throw std::invalid_argument("DiskShortestPaths: radius must be finite and > 0 (got " +
                                format_number(radius) + ")");
  const Rect& b = m.bounds;
  if (!finite_rect(b) || !(b.min.x() < b.max.x() && b.min.y() < b.max.y()))
    throw std::invalid_argument("DiskShortestPaths: the bounds must be finite with min < max");
  for (std::size_t i = 0; i < m.obstacles.size(); ++i) {
    if (!m.obstacles[i].is_box()) continue;  // a circle is checked when it is made
    const Rect& o = m.obstacles[i].box();
    if (!finite_rect(o) || o.min.x() > o.max.x() || o.min.y() > o.max.y())
      throw std::invalid_argument("DiskShortestPaths: obstacle " + std::to_string(i) +
                                  " must be finite with min <= max");
  }
  return radius;
}

}  // namespace

Graph::Graph(const Map& m, double radius) : map(m), r(checked_radius(map, radius)), fs(map, r) {
  EdgeList edges;
  build_corners();
  build_segments(edges);
  build_rails(edges);
  build_csr(edges);
}

void Graph::build_corners() {
  Scratch scratch(map.obstacles.size());
  for (std::size_t i = 0; i < map.obstacles.size(); ++i) {
    const Obstacle& o = map.obstacles[i];
    // A circle's quarters are joined to the next ones by junctions.
    for (int k = 0; k < corner_count(o); ++k) {
      const CornerArc arc = corner_arc_of(o, k, r);
      std::vector<Interval> free = fs.corner_arc(static_cast<int>(i), arc, scratch);
      if (free.empty()) continue;
      corners.push_back(
          {arc.c, arc.quadrant, std::move(free), arc.rho, arc.phi0, arc.span, arc.first, arc.last});
    }
  }
}

// The common tangents of every pair of kept corner circles (radii a and b at
// distance D: two outer ones, whose unit normal w has w . u = (a - b) / D, when
// D > |a - b|, and two inner ones, w . u = (a + b) / D, when D > a + b) whose
// ends both lie on free pieces and whose segment is free.
void Graph::build_segments(EdgeList& edges) {
  Scratch scratch(map.obstacles.size());
  const int nc = static_cast<int>(corners.size());
  for (int k = 0; k < nc; ++k)
    for (int j = k + 1; j < nc; ++j) {
      const Vec2 d = corners[j].c - corners[k].c;
      const double dist = d.norm();
      if (dist <= 0.0) {  // one circle: no tangent, but its quarters may meet
        add_junction(k, j, edges);
        add_junction(j, k, edges);
        continue;
      }
      const Vec2 u = d / dist;
      const Vec2 n(-u.y(), u.x());
      const double ra = corners[k].rho, rb = corners[j].rho;
      if (ra == rb) {
        add_bitangent(k, n, j, n, scratch, edges);
        add_bitangent(k, -n, j, -n, scratch, edges);
      } else if (dist > std::abs(ra - rb)) {
        const double co = (ra - rb) / dist, so = std::sqrt(1.0 - co * co);
        for (double s : {-1.0, 1.0}) {
          const Vec2 w = co * u + s * so * n;
          add_bitangent(k, w, j, w, scratch, edges);
        }
      }
      if (dist <= ra + rb) continue;
      const double ct = (ra + rb) / dist;  // u . w for the inner tangents
      const double st = std::sqrt(1.0 - ct * ct);
      for (double s : {-1.0, 1.0}) {
        const Vec2 w = ct * u + s * st * n;
        add_bitangent(k, w, j, -w, scratch, edges);
      }
    }
}

// The tangent from c_a + r ua to c_b + r ub, in both directions.
void Graph::add_bitangent(int ka, const Vec2& ua, int kb, const Vec2& ub, Scratch& scratch, EdgeList& edges) {
  const Corner& A = corners[static_cast<std::size_t>(ka)];
  const Corner& B = corners[static_cast<std::size_t>(kb)];
  if (!in_arc(A, ua) || !in_arc(B, ub)) return;
  const Vec2 pa = A.c + A.rho * ua, pb = B.c + B.rho * ub;
  double aa = local_angle(A, pa), ab = local_angle(B, pb);
  const int ia = find_piece(A, aa), ib = find_piece(B, ab);
  if (ia < 0 || ib < 0 || !fs.segment_free(pa, pb, scratch)) return;
  const Vec2 d = pb - pa;
  const int da = wrap_dir(d, A.c, pa), db = wrap_dir(d, B.c, pb);
  const double w = d.norm();
  const int base = static_cast<int>(nodes.size());
  nodes.push_back({pa, ka, da, aa, ia});   // leaves A
  nodes.push_back({pb, kb, db, ab, ib});   // reaches B
  nodes.push_back({pb, kb, -db, ab, ib});  // leaves B the other way
  nodes.push_back({pa, ka, -da, aa, ia});  // reaches A
  edges.push_back({base, {base + 1, w}});
  edges.push_back({base + 2, {base + 3, w}});
}

// Corners ka and kb share their centre (a box of zero width or height, boxes
// or polygons that share a corner point, the quarters of a circle obstacle):
// when kb's arc begins where ka's ends (counter-clockwise) and both are free
// there, a path may go on round the one circle from ka's arc to kb's, joined by
// edges of length 0 at the common point.
void Graph::add_junction(int ka, int kb, EdgeList& edges) {
  const Corner& A = corners[static_cast<std::size_t>(ka)];
  const Corner& B = corners[static_cast<std::size_t>(kb)];
  if (A.rho != B.rho) return;
  const bool quarters = A.quadrant >= 0 && B.quadrant >= 0;
  if (quarters ? B.quadrant != (A.quadrant + 1) % 4 : (A.last - B.first).norm() > kAngleTol) return;
  double aa = A.span, ab = 0.0;
  const int ia = find_piece(A, aa), ib = find_piece(B, ab);
  if (ia < 0 || ib < 0) return;
  const Vec2 p =
      quarters ? Vec2(B.c + B.rho * Vec2(std::cos(B.quadrant * kHalfPi), std::sin(B.quadrant * kHalfPi)))
               : Vec2(B.c + B.rho * B.first);
  const int base = static_cast<int>(nodes.size());
  nodes.push_back({p, ka, 1, aa, ia});   // reaches the end of A's arc counter-clockwise
  nodes.push_back({p, kb, 1, ab, ib});   // goes on along B's
  nodes.push_back({p, kb, -1, ab, ib});  // reaches the start of B's arc clockwise
  nodes.push_back({p, ka, -1, aa, ia});  // goes on along A's
  edges.push_back({base, {base + 1, 0.0}});
  edges.push_back({base + 2, {base + 3, 0.0}});
}

// Orders the nodes of each (corner, direction) by angle and joins consecutive
// ones on the same free piece by the arc between them, in the direction of travel.
void Graph::build_rails(EdgeList& edges) {
  const std::size_t rails = 2 * corners.size();
  auto rail_of = [](const Node& v) { return static_cast<std::size_t>(2 * v.corner + (v.dir > 0 ? 1 : 0)); };
  rail_start.assign(rails + 1, 0);
  for (const Node& v : nodes) ++rail_start[rail_of(v) + 1];
  for (std::size_t i = 0; i < rails; ++i) rail_start[i + 1] += rail_start[i];
  rail.resize(nodes.size());
  std::vector<int> fill(rail_start.begin(), rail_start.end() - 1);
  for (std::size_t v = 0; v < nodes.size(); ++v)
    rail[static_cast<std::size_t>(fill[rail_of(nodes[v])]++)] = static_cast<int>(v);
  for (std::size_t i = 0; i < rails; ++i) {
    const auto first = rail.begin() + rail_start[i], last = rail.begin() + rail_start[i + 1];
    // Fewer than two nodes: no arc. (The loop's it + 1 would also step past the end of
    // an empty rail, undefined behaviour.)
    if (last - first < 2) continue;
    std::sort(first, last, [&](int x, int y) {
      return nodes[static_cast<std::size_t>(x)].angle < nodes[static_cast<std::size_t>(y)].angle;
    });
    for (auto it = first; it + 1 < last; ++it) {
      const Node& lo = nodes[static_cast<std::size_t>(*it)];
      const Node& hi = nodes[static_cast<std::size_t>(*(it + 1))];
      if (lo.piece != hi.piece) continue;
      const double w = corners[static_cast<std::size_t>(lo.corner)].rho * (hi.angle - lo.angle);
      if (lo.dir > 0)
        edges.push_back({*it, {*(it + 1), w}});
      else
        edges.push_back({*(it + 1), {*it, w}});
    }
  }
}

void Graph::build_csr(const EdgeList& edges) {
  adj_start.assign(nodes.size() + 1, 0);
  for (const auto& [from, e] : edges) ++adj_start[static_cast<std::size_t>(from) + 1];
  for (std::size_t v = 0; v < nodes.size(); ++v) adj_start[v + 1] += adj_start[v];
  adj.resize(edges.size());
  std::vector<int> fill(adj_start.begin(), adj_start.end() - 1);
  for (const auto& [from, e] : edges)
    adj[static_cast<std::size_t>(fill[static_cast<std::size_t>(from)]++)] = e;
}

int Graph::rail_neighbour(int k, int dir, double a, bool forward) const {
  const std::size_t i = static_cast<std::size_t>(2 * k + (dir > 0 ? 1 : 0));
  const auto first = rail.begin() + rail_start[i], last = rail.begin() + rail_start[i + 1];
  auto angle_less = [&](int v, double x) { return nodes[static_cast<std::size_t>(v)].angle < x; };
  auto less_angle = [&](double x, int v) { return x < nodes[static_cast<std::size_t>(v)].angle; };
  // Counter-clockwise travel meets angles in increasing order.
  if (forward == (dir > 0)) {
    const auto it = std::lower_bound(first, last, a, angle_less);  // first with angle >= a
    return it == last ? -1 : *it;
  }
  const auto it = std::upper_bound(first, last, a, less_angle);  // last with angle <= a is it - 1
  return it == first ? -1 : *(it - 1);
}

}  // namespace cecbs::disk_path
