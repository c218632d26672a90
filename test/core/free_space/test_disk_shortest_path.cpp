#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "cecbs/core/random.hpp"
#include "cecbs/formats/movingai.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"

#include "../../support/shape_maps.hpp"

using namespace cecbs;

// The exact answer is checked against two independent polygon versions of the
// problem: each inflated obstacle (a box, circle or convex polygon grown by r)
// is replaced by an inscribed polygon (vertices on its corner arcs: more free
// space, so a shorter or equal shortest path) and by a circumscribed one (edges
// tangent to the arcs: less free space, and its shortest path is a valid path
// of the disk). The exact length must lie between the two. Polygon shortest
// paths come from a plain visibility graph over the polygon vertices.
//
//        inscribed   rounded    circumscribed
//          ____       ____        ______
//         /    |     /    )      /      |
//        |     |    (     )     |       |
//         ~~~~        ~~~~        ~~~~~~

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using Polygon = std::vector<Vec2>;  // convex, counter-clockwise

Vec2 unit(double phi) {
  return {std::cos(phi), std::sin(phi)};
}

// One corner arc of an inflated obstacle: centre, radius, first direction and sweep.
struct Arc {
  Vec2 c;
  double rho, phi0, span;
};

// The arcs of the obstacle grown by r, counter-clockwise: a box's four quarters,
// a circle's four quarters of radius R + r, a polygon's arc at each vertex
// from the outward normal of the edge in to that of the edge out.
std::vector<Arc> inflated_arcs(const Obstacle& o, double r) {
  const double h = std::numbers::pi / 2.0;
  std::vector<Arc> arcs;
  if (o.is_box()) {
    const Rect& rc = o.box();
    const Vec2 corners[4] = {rc.max, {rc.min.x(), rc.max.y()}, rc.min, {rc.max.x(), rc.min.y()}};
    for (int q = 0; q < 4; ++q) arcs.push_back({corners[q], r, q * h, h});
  } else if (o.is_circle()) {
    for (int q = 0; q < 4; ++q) arcs.push_back({o.center(), o.radius() + r, q * h, h});
  } else {
    const std::vector<Vec2>& v = o.vertices();
    for (std::size_t i = 0; i < v.size(); ++i) {
      const Vec2 e_in = v[i] - v[(i + v.size() - 1) % v.size()], e_out = v[(i + 1) % v.size()] - v[i];
      const double a_in = std::atan2(-e_in.x(), e_in.y()), a_out = std::atan2(-e_out.x(), e_out.y());
      double span = a_out - a_in;
      while (span < 0.0) span += 2.0 * std::numbers::pi;
      arcs.push_back({v[i], r, a_in, span});
    }
  }
  return arcs;
}

Polygon rounded_polygon(const Obstacle& o, double r, int k, bool outer) {
  Polygon out;
  for (const Arc& a : inflated_arcs(o, r)) {
    const double step = a.span / k;
    if (!outer) {
      for (int i = 0; i <= k; ++i) out.push_back(a.c + a.rho * unit(a.phi0 + i * step));
      continue;
    }
    // Consecutive tangent lines meet at radius rho / cos(step / 2).
    out.push_back(a.c + a.rho * unit(a.phi0));
    for (int i = 0; i < k; ++i)
      out.push_back(a.c + a.rho / std::cos(step / 2) * unit(a.phi0 + (i + 0.5) * step));
    out.push_back(a.c + a.rho * unit(a.phi0 + a.span));
  }
  return out;
}

// Outward normal of edge i (counter-clockwise polygon), and the signed distance.
double edge_side(const Polygon& p, std::size_t i, const Vec2& x) {
  const Vec2 e = p[(i + 1) % p.size()] - p[i];
  const double len = e.norm();
  if (len <= 0.0) return -kInf;  // a repeated vertex adds no constraint
  return Vec2(e.y(), -e.x()).dot(x - p[i]) / len;
}

// Does segment [a, b] pass through the open interior (deeper than eps)? Cyrus-Beck clipping.
bool crosses_interior(const Vec2& a, const Vec2& b, const Polygon& p, double eps) {
  double t0 = 0.0, t1 = 1.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double fa = edge_side(p, i, a) + eps, fb = edge_side(p, i, b) + eps;
    if (fa == -kInf) continue;
    if (fa >= 0.0 && fb >= 0.0) return false;
    if (fa < 0.0 && fb < 0.0) continue;
    const double t = fa / (fa - fb);
    if (fa >= 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
    if (t0 >= t1) return false;
  }
  return true;
}

bool inside(const Vec2& x, const Polygon& p, double eps) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (edge_side(p, i, x) + eps >= 0.0) return false;
  return true;
}

double polygon_shortest(const Map& map, double r, const Vec2& s, const Vec2& g, int k, bool outer) {
  const double eps = 1e-9;
  std::vector<Polygon> polys;
  for (const Obstacle& o : map.obstacles) polys.push_back(rounded_polygon(o, r, k, outer));
  const Rect& b = map.bounds;
  auto in_bounds = [&](const Vec2& x) {
    return x.x() >= b.min.x() + r - eps && x.x() <= b.max.x() - r + eps && x.y() >= b.min.y() + r - eps &&
           x.y() <= b.max.y() - r + eps;
  };
  std::vector<Vec2> nodes{s, g};
  for (const Polygon& p : polys)
    for (const Vec2& v : p)
      if (in_bounds(v) &&
          std::none_of(polys.begin(), polys.end(), [&](const Polygon& q) { return inside(v, q, eps); }))
        nodes.push_back(v);
  auto visible = [&](const Vec2& x, const Vec2& y) {
    return std::none_of(polys.begin(), polys.end(),
                        [&](const Polygon& q) { return crosses_interior(x, y, q, eps); });
  };
  // Dense Dijkstra.
  std::vector<double> dist(nodes.size(), kInf);
  std::vector<char> done(nodes.size(), 0);
  dist[0] = 0.0;
  for (;;) {
    std::size_t u = nodes.size();
    for (std::size_t i = 0; i < nodes.size(); ++i)
      if (!done[i] && dist[i] < kInf && (u == nodes.size() || dist[i] < dist[u])) u = i;
    if (u == nodes.size() || u == 1) break;
    done[u] = 1;
    for (std::size_t v = 0; v < nodes.size(); ++v)
      if (!done[v] && dist[u] + (nodes[v] - nodes[u]).norm() < dist[v] && visible(nodes[u], nodes[v]))
        dist[v] = dist[u] + (nodes[v] - nodes[u]).norm();
  }
  return dist[1];
}

bool exactly_free(const Map& map, double r, const Vec2& p, double tol) {
  const Rect& b = map.bounds;
  if (p.x() < b.min.x() + r - tol || p.x() > b.max.x() - r + tol || p.y() < b.min.y() + r - tol ||
      p.y() > b.max.y() - r + tol)
    return false;
  return std::all_of(map.obstacles.begin(), map.obstacles.end(),
                     [&](const Obstacle& o) { return o.distance(p) >= r - tol; });
}

Map random_map(Rng& rng, int n) {
  Map map;
  map.bounds = {Vec2(0, 0), Vec2(100, 60)};
  for (int i = 0; i < n; ++i) {
    const Vec2 lo(uniform(rng, -5, 95), uniform(rng, -5, 55));
    map.obstacles.push_back({lo, lo + Vec2(uniform(rng, 2, 25), uniform(rng, 2, 25))});
  }
  return map;
}

// A point whose disk is clear by 1e-6, with x in the part [x0, x1] (fractions) of the bounds.
Vec2 random_free_point(Rng& rng, const Map& map, double r, double x0 = 0.0, double x1 = 1.0) {
  const Rect& b = map.bounds;
  for (;;) {
    const Vec2 p(b.min.x() + b.width() * uniform(rng, x0, x1), uniform(rng, b.min.y(), b.max.y()));
    if (exactly_free(map, r, p, -1e-6)) return p;
  }
}

void check_between_polygons(const Map& map, double r, const Vec2& s, const Vec2& g) {
  const ShortestPath exact = shortest_disk_path(map, r, s, g);
  const double lower = polygon_shortest(map, r, s, g, 6, false);
  const double upper = polygon_shortest(map, r, s, g, 6, true);
  INFO("s " << s.transpose() << " g " << g.transpose() << " r " << r);
  CHECK(exact.length >= lower - 1e-6);
  CHECK(exact.length <= upper + 1e-6);
  if (std::isfinite(upper)) CHECK(std::isfinite(exact.length));
  if (!std::isfinite(lower)) CHECK_FALSE(std::isfinite(exact.length));
}

// check_between_polygons from a start in the left part `edge` (a fraction) of
// the map to a goal in the right one; whether the path bends.
bool check_across(Rng& rng, const Map& map, double r, double edge) {
  const Vec2 s = random_free_point(rng, map, r, 0.0, edge),
             g = random_free_point(rng, map, r, 1.0 - edge, 1.0);
  check_between_polygons(map, r, s, g);
  return shortest_disk_path(map, r, s, g).length > (g - s).norm() * 1.01;
}

// Four polygons and two boxes about the middle of a 40 x 30 map, overlapping.
Map cluster_map(Rng& rng) {
  Map map;
  map.bounds = {Vec2(0, 0), Vec2(40, 30)};
  for (int k = 0; k < 6; ++k) {
    const Vec2 c(uniform(rng, 14.0, 26.0), uniform(rng, 9.0, 21.0));
    if (k % 3 == 2)
      map.obstacles.push_back(Rect{c, c + Vec2(uniform(rng, 1.0, 5.0), uniform(rng, 1.0, 5.0))});
    else
      map.obstacles.push_back(test::random_polygon(rng, c, uniform(rng, 2.0, 5.0)));
  }
  return map;
}

}  // namespace

TEST_CASE("the exact length lies between the inscribed and the circumscribed polygon answers", "[shortest]") {
  Rng rng(11);
  for (int trial = 0; trial < 40; ++trial) {
    // Starts on the left, goals on the right, so that most paths bend.
    const Map map = random_map(rng, 6);
    const double r = uniform(rng, 0.5, 4.0);
    check_between_polygons(map, r, random_free_point(rng, map, r, 0.0, 0.3),
                           random_free_point(rng, map, r, 0.7, 1.0));
  }
}

TEST_CASE("among boxes, circles and convex polygons: between the polygon answers too",
          "[shortest][shapes][property]") {
  // The inscribed and circumscribed outlines sample every corner arc (a
  // polygon vertex's arc between its two edge normals, a circle's quarters)
  // at 8 points; the exact length must lie between their shortest paths.
  Rng rng(29);
  int bent = 0;
  for (int trial = 0; trial < 30; ++trial) {
    Map map = test::random_shape_map(rng, 60.0, 40.0, 8, 6.0);
    for (int k = 0; k < 2; ++k) {
      const Vec2 lo(uniform(rng, 0.0, 55.0), uniform(rng, 0.0, 35.0));
      map.obstacles.push_back(Rect{lo, lo + Vec2(uniform(rng, 1.0, 8.0), uniform(rng, 1.0, 8.0))});
    }
    const double r = uniform(rng, 0.5, 2.0);
    INFO("trial " << trial);
    bent += check_across(rng, map, r, 0.3) ? 1 : 0;
  }
  CHECK(bent > 10);
}

TEST_CASE("overlapping polygons cut each other's corner arcs: between the polygon answers",
          "[shortest][shapes][property]") {
  // A cluster of polygons and boxes about the middle of the map: most corner
  // arcs run partly inside a neighbour grown by r, and the path must wrap the
  // cluster's outline, never an arc through a neighbour.
  Rng rng(43);
  int bent = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Map map = cluster_map(rng);
    INFO("trial " << trial);
    bent += check_across(rng, map, uniform(rng, 0.3, 1.5), 0.2) ? 1 : 0;
  }
  CHECK(bent > 20);
}

TEST_CASE("an obstacle over a polygon's vertex cuts its arc: the path goes round both",
          "[shortest][shapes]") {
  // The apex arc (radius 2 about (0, 5)) between the tangents from S and to G
  // runs through the small obstacle grown by 2 just above it (the gap, 3.5, is
  // narrower than the disk), while both tangent segments stay clear of it: only
  // the arc test can send the path over the small one.
  //
  //                  _  small triangle or box, lowest at y = 8.5 or 8.6
  //                  ^  apex (0, 5)
  //                 / .
  //   S (-20, -5)  /   .  G (20, -5)
  //               /_____.  base (-10, -30) (10, -30)
  const double r = 2.0;
  const Obstacle caps[] = {Obstacle::polygon({Vec2(0, 8.5), Vec2(0.3, 9), Vec2(-0.3, 9)}),
                           Obstacle(Rect{Vec2(-0.2, 8.6), Vec2(0.2, 9)})};
  const double d = std::sqrt(20.0 * 20.0 + 10.0 * 10.0);
  const double apex_only =
      2.0 * std::sqrt(d * d - r * r) + 2.0 * r * (std::acos(-10.0 / d) - std::acos(r / d));
  for (const Obstacle& cap : caps) {
    Map m;
    m.bounds = {Vec2(-50, -50), Vec2(50, 50)};
    m.obstacles = {Obstacle::polygon({Vec2(-10, -30), Vec2(10, -30), Vec2(0, 5)}), cap};
    INFO(cap.describe());
    check_between_polygons(m, r, Vec2(-20, -5), Vec2(20, -5));
    CHECK(shortest_disk_path(m, r, Vec2(-20, -5), Vec2(20, -5)).length > apex_only + 0.1);
  }
}

TEST_CASE("disk shortest path: round one triangle it is two tangents and arcs, as computed by hand",
          "[disk_path][shapes]") {
  // Triangle (-10, -30), (10, -30), (0, 5), radius 2, bounds [-50, 50]^2.
  //
  //                 ^ apex (0, 5)
  //   S (-20, 0)  /   \  G (20, 0)        over the apex: S and G at distance D of it,
  //              /     \                  tangents sqrt(D^2 - r^2), arc 2 (b - acos(r / D)),
  //             /_______\                 b = acos(-5 / D), the angle of S from straight up
  //   S' (-20, -31)      G' (20, -31)     under the base: arcs round both base corners and
  //                                        the flat side y = -32 between them
  const double r = 2.0;
  Map m;
  m.bounds = {Vec2(-50, -50), Vec2(50, 50)};
  m.obstacles.push_back(Obstacle::polygon({Vec2(-10, -30), Vec2(10, -30), Vec2(0, 5)}));
  const DiskShortestPaths paths(m, r);
  {
    const double d = std::sqrt(20.0 * 20.0 + 5.0 * 5.0);
    const double expected =
        2.0 * std::sqrt(d * d - r * r) + 2.0 * r * (std::acos(-5.0 / d) - std::acos(r / d));
    const ShortestPath p = paths.shortest_path(Vec2(-20, 0), Vec2(20, 0));
    CHECK(p.length == Approx(expected).epsilon(1e-12));
    REQUIRE(p.waypoints.size() == 4);
    CHECK(p.arc_centres[1] == Vec2(0, 5));
    CHECK(p.arc_obstacle_radii[1] == 0.0);
  }
  {
    // From S' the base corner (-10, -30) is at distance d, its edge normal points
    // straight down; the arc runs from the tangent point to that normal.
    const double d = std::sqrt(10.0 * 10.0 + 1.0);
    const double expected =
        2.0 * std::sqrt(d * d - r * r) + 2.0 * r * (std::acos(1.0 / d) - std::acos(r / d)) + 20.0;
    const ShortestPath p = paths.shortest_path(Vec2(-20, -31), Vec2(20, -31));
    CHECK(p.length == Approx(expected).epsilon(1e-12));
    REQUIRE(p.waypoints.size() == 6);
    CHECK(p.waypoints[2].y() == Approx(-32.0).epsilon(1e-12));
    CHECK(p.waypoints[3].y() == Approx(-32.0).epsilon(1e-12));
  }
}

TEST_CASE("grid maps with flush rectangles: between the polygon answers too", "[shortest]") {
  // Cells meet edge to edge and corner to corner, so many corner arcs are
  // covered by the neighbours (the exactly dropped corners):
  //   . . . @ . . . .
  //   . @ . @ . @ @ .
  //   . @ . . . @ . .
  //   . @ @ @ . @ . @
  //   . . . @ . . . .
  //   @ @ . @ @ @ . .
  //   . . . . . @ . .
  const GridMap grid = parse_movingai_map(
      "type octile\nheight 7\nwidth "
      "8\nmap\n...@....\n.@.@.@@.\n.@...@..\n.@@@.@.@\n...@....\n@@.@@@..\n.....@..\n",
      "maze.map");
  const Scenario sc = grid_to_scenario(grid, {});
  const double r = std::sqrt(2.0) / 4.0;
  const int cells[][4] = {{0, 0, 7, 6}, {2, 2, 6, 2}, {0, 6, 7, 0}, {4, 3, 6, 6}, {2, 0, 0, 4}};
  for (const auto& c : cells)
    check_between_polygons(sc.map, r, cell_centre(grid, 1.0, c[0], c[1]), cell_centre(grid, 1.0, c[2], c[3]));
}

TEST_CASE("paths are symmetric, do not shrink with the radius, and reuse the graph", "[shortest]") {
  Rng rng(5);
  for (int trial = 0; trial < 60; ++trial) {
    const Map map = random_map(rng, 8);
    const double r = uniform(rng, 0.5, 3.0);
    const Vec2 s = random_free_point(rng, map, 1.5 * r), g = random_free_point(rng, map, 1.5 * r);
    const DiskShortestPaths paths(map, r);
    const ShortestPath there = paths.shortest_path(s, g);
    const ShortestPath back = paths.shortest_path(g, s);
    INFO("trial " << trial);
    if (!std::isfinite(there.length)) {
      CHECK_FALSE(std::isfinite(back.length));
      continue;
    }
    CHECK(back.length == Approx(there.length).epsilon(1e-12).margin(1e-9));
    CHECK(there.length >= (g - s).norm() - 1e-12);
    // A larger disk never has a shorter way (its free space is a subset).
    const double wider = shortest_disk_path(map, 1.5 * r, s, g).length;
    CHECK(wider >= there.length - 1e-9);
    // The same answer as a graph built for this query alone.
    CHECK(shortest_disk_path(map, r, s, g).length == there.length);
    // Waypoints: start first, goal last, each one free; joined by chords no
    // longer than the arcs they cut.
    REQUIRE(there.waypoints.size() >= 2);
    CHECK(there.waypoints.front() == s);
    CHECK(there.waypoints.back() == g);
    double chords = 0.0;
    for (std::size_t i = 0; i < there.waypoints.size(); ++i) {
      CHECK(exactly_free(map, r, there.waypoints[i], 1e-6));
      if (i > 0) chords += (there.waypoints[i] - there.waypoints[i - 1]).norm();
    }
    CHECK(chords <= there.length + 1e-9);
  }
}

TEST_CASE("trivial queries: same point, blocked ends, open map", "[shortest]") {
  // +----------------+   100 x 50, one obstacle [40, 60] x [10, 40]
  // |     +----+     |
  // |  s  |    |  g  |
  // |     +----+     |
  // +----------------+
  Map map;
  map.bounds = {Vec2(0, 0), Vec2(100, 50)};
  map.obstacles.push_back({Vec2(40, 10), Vec2(60, 40)});
  const DiskShortestPaths paths(map, 2.0);
  CHECK(paths.shortest_path(Vec2(10, 25), Vec2(10, 25)).length == 0.0);
  CHECK(paths.shortest_path(Vec2(10, 5), Vec2(90, 5)).length == Approx(80.0));
  CHECK_FALSE(std::isfinite(paths.shortest_path(Vec2(50, 25), Vec2(90, 5)).length));  // start in the obstacle
  CHECK_FALSE(
      std::isfinite(paths.shortest_path(Vec2(10, 5), Vec2(99, 5)).length));  // goal body leaves the bounds
  CHECK(paths.shortest_path(Vec2(10, 5), Vec2(99, 5)).waypoints.empty());
  CHECK(paths.radius() == 2.0);
  CHECK(paths.corner_count() == 4);
  CHECK(paths.node_count() > 0);
  CHECK(paths.edge_count() > 0);
}

TEST_CASE("den520d: a thousand-rectangle map answers in one graph", "[shortest]") {
  const GridMap grid = load_movingai_map(std::string(CECBS_SHARED_DIR) + "/movingai/den520d.map");
  const Scenario sc = grid_to_scenario(grid, {});
  const double r = std::sqrt(2.0) / 4.0;
  const DiskShortestPaths paths(sc.map, r);
  CHECK(paths.corner_count() < 4 * sc.map.obstacles.size());
  Rng rng(2);
  int found = 0;
  for (int i = 0; i < 20; ++i) {
    const Vec2 s = random_free_point(rng, sc.map, r), g = random_free_point(rng, sc.map, r);
    const ShortestPath p = paths.shortest_path(s, g);
    if (!std::isfinite(p.length)) continue;
    ++found;
    CHECK(p.length >= (g - s).norm() - 1e-9);
    for (const Vec2& w : p.waypoints) CHECK(exactly_free(sc.map, r, w, 1e-6));
  }
  CHECK(found > 0);
}

TEST_CASE("bad maps and radii are refused with the value named", "[shortest][errors]") {
  Map map;
  map.bounds = {Vec2(0, 0), Vec2(10, 10)};
  CHECK_THROWS_WITH(DiskShortestPaths(map, 0.0), "DiskShortestPaths: radius must be finite and > 0 (got 0)");
  CHECK_THROWS_WITH(DiskShortestPaths(map, std::nan("")),
                    "DiskShortestPaths: radius must be finite and > 0 (got .nan)");
  map.obstacles.push_back({Vec2(5, 5), Vec2(4, 6)});
  CHECK_THROWS_WITH(DiskShortestPaths(map, 1.0),
                    "DiskShortestPaths: obstacle 0 must be finite with min <= max");
  map.obstacles.clear();
  map.bounds.max = Vec2(0, 10);
  CHECK_THROWS_WITH(DiskShortestPaths(map, 1.0),
                    "DiskShortestPaths: the bounds must be finite with min < max");
}

TEST_CASE("disk shortest path: a box of zero width is wrapped round its ends", "[disk_path]") {
  // A wall of zero width x = 50, y in [20, 60], r = 5, from S = (30, 40) to
  // G = (70, 40): up the tangent to the circle about C = (50, 60), round its
  // top, down the mirror image (the corner circles of the wall's two top
  // corners are this one circle, whose quarters must be joined).
  //
  //          .-C-.        C = (50, 60)
  //         /  |  \       radius 5
  //   S    /   |   \   G  S = (30, 40), G = (70, 40)
  //            |          the wall
  //   ---------+--------  y = 20
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(100, 100)};
  m.obstacles = {Rect{Vec2(50, 20), Vec2(50, 60)}};
  const double d = std::sqrt(800.0);
  // Direction from C to S is 225 deg; the tangent point is turned from it
  // towards the top by acos(r / d); the two tangent points are symmetric about
  // the vertical, so the arc sweeps 2 (225 deg - acos(r / d) - 90 deg).
  const double half_sweep = 1.25 * std::numbers::pi - std::acos(5.0 / d) - std::numbers::pi / 2.0;
  const double expected = 2.0 * std::sqrt(d * d - 25.0) + 2.0 * 5.0 * half_sweep;
  const ShortestPath p = shortest_disk_path(m, 5.0, Vec2(30, 40), Vec2(70, 40));
  CHECK(p.length == Approx(expected).epsilon(1e-12));
  // A point obstacle: all four quarters of one circle.
  m.obstacles = {Rect{Vec2(50, 40), Vec2(50, 40)}};
  const double q = std::sqrt(400.0 - 25.0);
  const double around = std::numbers::pi - 2.0 * std::acos(5.0 / 20.0);
  CHECK(shortest_disk_path(m, 5.0, Vec2(30, 40), Vec2(70, 40)).length ==
        Approx(2.0 * q + 2.0 * 5.0 * (around / 2.0)).epsilon(1e-12));
}

TEST_CASE("disk shortest path: round one circle obstacle it is two tangents and an arc",
          "[disk_path][shapes][property]") {
  // A circle of radius R about C inflates to radius rho = R + r. With S and G
  // at distances s and g from C and the angle delta between them at C, the
  // path takes the tangents sqrt(s^2 - rho^2) and sqrt(g^2 - rho^2) and the
  // arc between the tangent points, delta - acos(rho / s) - acos(rho / g):
  //
  //        T_S ____ T_G     the tangent points T_S, T_G
  //       /  (  C  )  \    on the circle of radius rho
  //      S    \___/    G   the start S and the goal G
  Rng rng(71);
  int wrapped = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Map m;
    m.bounds = {Vec2(0, 0), Vec2(100, 100)};
    const Vec2 c(uniform(rng, 40, 60), uniform(rng, 40, 60));
    const double big_r = uniform(rng, 2, 15), r = uniform(rng, 0.5, 5), rho = big_r + r;
    m.obstacles = {Obstacle::circle(c, big_r)};
    auto around = [&](double dist) {
      const double a = uniform(rng, 0, 2 * std::numbers::pi);
      return Vec2(c + dist * Vec2(std::cos(a), std::sin(a)));
    };
    const Vec2 s = around(uniform(rng, rho * 1.01, 35)), g = around(uniform(rng, rho * 1.01, 35));
    if (point_segment_distance(c, s, g) >= rho) continue;  // the straight line is free
    ++wrapped;
    const double ds = (s - c).norm(), dg = (g - c).norm();
    const double delta = std::acos(std::clamp((s - c).dot(g - c) / (ds * dg), -1.0, 1.0));
    const double expected = std::sqrt(ds * ds - rho * rho) + std::sqrt(dg * dg - rho * rho) +
                            rho * (delta - std::acos(rho / ds) - std::acos(rho / dg));
    const ShortestPath p = shortest_disk_path(m, r, s, g);
    INFO("trial " << trial << " C " << c.transpose() << " R " << big_r << " r " << r);
    CHECK(p.length == Approx(expected).epsilon(1e-9));
    REQUIRE(p.arc_obstacle_radii.size() == p.arc_centres.size());
    // One arc leg, about C with radius R + r; the polyline keeps outside it.
    int arcs = 0;
    for (std::size_t k = 0; k < p.arc_centres.size(); ++k)
      if (p.arc_centres[k].allFinite()) {
        ++arcs;
        CHECK((p.arc_centres[k] - c).norm() == Approx(0.0).margin(1e-12));
        CHECK(p.arc_obstacle_radii[k] + r == Approx(rho).epsilon(1e-15));
      }
    CHECK(arcs == 1);
    const std::vector<Vec2> poly = tangent_polyline(p, r, 0.2);
    for (std::size_t k = 0; k + 1 < poly.size(); ++k)
      CHECK(m.obstacles[0].segment_distance(poly[k], poly[k + 1]) >= r * (1.0 - 1e-9));
  }
  CHECK(wrapped > 50);
}

TEST_CASE(
    "disk shortest path: among circles, boxes and polygons it is bracketed by an exactly checked lattice "
    "path",
    "[disk_path][shapes][property]") {
  // The lattice path (step h, every node and edge checked exactly) is a valid
  // path, so the shortest path is never longer. Its tangent polyline is a valid
  // path too (checked exactly here) at most 0.34% longer than it, so it is
  // never shorter than the true infimum by more than that either.
  Rng rng(73);
  int compared = 0, detoured = 0;
  test::for_small_shape_maps(rng, 15, 14, [&](int trial, Map& m, double r) {
    // Every other polygon becomes its bounding box, so that all three shapes meet.
    int polygons = 0;
    for (Obstacle& o : m.obstacles)
      if (o.is_polygon() && polygons++ % 2 == 0) o = Obstacle(o.bounding_box());
    const test::Lattice lattice(m, r, 0.2);
    const DiskShortestPaths paths(m, r);
    test::for_random_free_pairs(rng, m, r, 6, [&](const Vec2& a, const Vec2& b) {
      const double lat = lattice.path_length(a, b);
      if (!std::isfinite(lat)) return;
      ++compared;
      const ShortestPath p = paths.shortest_path(a, b);
      if (p.length > (b - a).norm() * 1.02) ++detoured;
      INFO("trial " << trial << " a (" << a.transpose() << ") b (" << b.transpose() << ") lattice " << lat);
      CHECK(p.length <= lat);
      const std::vector<Vec2> poly = tangent_polyline(p, r, 0.2);
      double poly_length = 0.0;
      for (std::size_t k = 0; k + 1 < poly.size(); ++k) {
        poly_length += (poly[k + 1] - poly[k]).norm();
        for (const Obstacle& o : m.obstacles)
          CHECK(o.segment_distance(poly[k], poly[k + 1]) >= r * (1.0 - 1e-9));
      }
      CHECK(poly_length <= p.length * 1.0034);
      CHECK(poly_length >= p.length * (1.0 - 1e-12));
    });
  });
  CHECK(compared > 50);
  CHECK(detoured > 10);
}
