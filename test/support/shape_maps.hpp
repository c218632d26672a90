#pragma once
// Test helpers for maps of circles and convex polygons: random maps, the exact
// free-space rule of find_scenario_problems (contact with the bounds allowed,
// strictly farther than r from every closed obstacle, judged by
// Obstacle::distance and Obstacle::segment_distance), and a brute-force search
// on a lattice whose every node and edge is checked exactly. A lattice path is
// a certain free path (so its length is at least the shortest path's); no
// lattice path proves nothing.

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <queue>
#include <vector>

#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/scenario.hpp"

namespace cecbs::test {

// A convex polygon of 3 to 7 vertices: the hull of points on a circle of radius
// `size` about c, at random angles (at least three distinct ones, so not flat).
inline Obstacle random_polygon(Rng& rng, const Vec2& c, double size) {
  for (;;) {
    std::vector<Vec2> points;
    const int n = 3 + static_cast<int>(uniform_index(rng, 5));
    for (int k = 0; k < n; ++k) {
      const double a = uniform(rng, 0.0, 2.0 * std::numbers::pi);
      points.push_back(c + size * Vec2(std::cos(a), std::sin(a)));
    }
    std::vector<Vec2> hull = convex_hull(points);
    if (hull.size() < 3) continue;
    // Thin slivers are legal but make every test slow to say anything.
    double area = 0.0;
    for (std::size_t k = 0; k < hull.size(); ++k) area += cross(hull[k], hull[(k + 1) % hull.size()]);
    if (area < 0.5 * size * size) continue;
    return Obstacle::polygon(std::move(hull));
  }
}

// `obstacles` circles and polygons (about half each) of size in [1, size_max]
// anywhere in the w x h bounds (they may overlap and leave the bounds).
inline Map random_shape_map(Rng& rng, double w, double h, int obstacles, double size_max) {
  Map m;
  m.bounds = {Vec2(0, 0), Vec2(w, h)};
  for (int k = 0; k < obstacles; ++k) {
    const auto [x, y] = uniform_xy(rng, 0.0, w, 0.0, h);
    const double size = uniform(rng, 1.0, size_max);
    if (uniform01(rng) < 0.5)
      m.obstacles.push_back(Obstacle::circle(Vec2(x, y), size));
    else
      m.obstacles.push_back(random_polygon(rng, Vec2(x, y), size));
  }
  return m;
}

inline bool exact_point_free(const Map& m, const Vec2& p, double r) {
  const Rect& b = m.bounds;
  if (p.x() - b.min.x() < r || b.max.x() - p.x() < r || p.y() - b.min.y() < r || b.max.y() - p.y() < r)
    return false;
  return std::none_of(m.obstacles.begin(), m.obstacles.end(),
                      [&](const Obstacle& o) { return o.distance(p) <= r; });
}

// The disk swept along [a, b] is free (the bounds are convex: the ends decide them).
inline bool exact_segment_free(const Map& m, const Vec2& a, const Vec2& b, double r) {
  if (!exact_point_free(m, a, r) || !exact_point_free(m, b, r)) return false;
  return std::none_of(m.obstacles.begin(), m.obstacles.end(),
                      [&](const Obstacle& o) { return o.segment_distance(a, b) <= r; });
}

// Obstacle::segment_distance behind a bounding-box test, which only skips
// obstacles farther than r.
inline bool exact_segment_free_fast(const Map& m, const std::vector<Rect>& boxes, const Vec2& a,
                                    const Vec2& b, double r) {
  const Vec2 lo = a.cwiseMin(b), hi = a.cwiseMax(b);
  for (std::size_t i = 0; i < boxes.size(); ++i) {
    const Rect& o = boxes[i];
    if (lo.x() > o.max.x() + r || hi.x() < o.min.x() - r || lo.y() > o.max.y() + r || hi.y() < o.min.y() - r)
      continue;
    if (m.obstacles[i].segment_distance(a, b) <= r) return false;
  }
  return true;
}

// The free nodes of the lattice of step h over the bounds, 8-connected by
// exactly free segments (built once); a query joins a and b to the free nodes
// of the 4 x 4 block around each by free segments.
class Lattice {
 public:
  Lattice(const Map& m, double r, double h)
      : m_(m),
        boxes_(bounding_boxes(m.obstacles)),
        r_(r),
        h_(h),
        nx_(static_cast<int>(std::floor(m.bounds.width() / h)) + 1),
        ny_(static_cast<int>(std::floor(m.bounds.height() / h)) + 1),
        free_(static_cast<std::size_t>(nx_ * ny_)),
        links_(static_cast<std::size_t>(nx_ * ny_), 0) {
    for (int v = 0; v < nx_ * ny_; ++v) free_[static_cast<std::size_t>(v)] = exact_point_free(m, at(v), r);
    for (int v = 0; v < nx_ * ny_; ++v) {
      if (!free_[static_cast<std::size_t>(v)]) continue;
      for (int k = 0; k < 8; ++k) {
        const int w = neighbour(v, k);
        if (w < 0 || !free_[static_cast<std::size_t>(w)]) continue;
        if (w < v) {  // decided from w already
          if (links_[static_cast<std::size_t>(w)] & (1u << (7 - k)))
            links_[static_cast<std::size_t>(v)] |= 1u << k;
          continue;
        }
        if (exact_segment_free_fast(m_, boxes_, at(v), at(w), r_))
          links_[static_cast<std::size_t>(v)] |= 1u << k;
      }
    }
  }

  // The length of the shortest lattice path from a to b (a certain free path),
  // +inf if the lattice finds none.
  double path_length(const Vec2& a, const Vec2& b) const {
    if (!exact_point_free(m_, a, r_) || !exact_point_free(m_, b, r_)) return INFINITY;
    if (exact_segment_free_fast(m_, boxes_, a, b, r_)) return (b - a).norm();
    const int n = nx_ * ny_;
    std::vector<double> to_b(static_cast<std::size_t>(n), INFINITY);
    for (int v : near_nodes(b)) to_b[static_cast<std::size_t>(v)] = (at(v) - b).norm();
    std::vector<double> dist(static_cast<std::size_t>(n), INFINITY);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
    for (int v : near_nodes(a)) {
      dist[static_cast<std::size_t>(v)] = (at(v) - a).norm();
      open.push({dist[static_cast<std::size_t>(v)], v});
    }
    double best = INFINITY;
    while (!open.empty()) {
      const auto [d, u] = open.top();
      open.pop();
      if (d > dist[static_cast<std::size_t>(u)] || d >= best) continue;
      best = std::min(best, d + to_b[static_cast<std::size_t>(u)]);
      for (int k = 0; k < 8; ++k) {
        if (!(links_[static_cast<std::size_t>(u)] & (1u << k))) continue;
        const int w = neighbour(u, k);
        const double dw = d + (at(w) - at(u)).norm();
        if (dw < dist[static_cast<std::size_t>(w)]) {
          dist[static_cast<std::size_t>(w)] = dw;
          open.push({dw, w});
        }
      }
    }
    return best;
  }

 private:
  Vec2 at(int v) const { return m_.bounds.min + h_ * Vec2(v % nx_, v / nx_); }
  // Neighbour k of v (k and 7 - k are opposite), -1 off the lattice.
  int neighbour(int v, int k) const {
    static constexpr int dx[8] = {-1, 0, 1, -1, 1, -1, 0, 1};
    static constexpr int dy[8] = {-1, -1, -1, 0, 0, 1, 1, 1};
    const int x = v % nx_ + dx[k], y = v / nx_ + dy[k];
    return x < 0 || y < 0 || x >= nx_ || y >= ny_ ? -1 : y * nx_ + x;
  }
  std::vector<int> near_nodes(const Vec2& p) const {
    std::vector<int> out;
    const int cx = static_cast<int>(std::floor((p.x() - m_.bounds.min.x()) / h_));
    const int cy = static_cast<int>(std::floor((p.y() - m_.bounds.min.y()) / h_));
    for (int iy = cy - 1; iy <= cy + 2; ++iy)
      for (int ix = cx - 1; ix <= cx + 2; ++ix)
        if (ix >= 0 && iy >= 0 && ix < nx_ && iy < ny_ && free_[static_cast<std::size_t>(iy * nx_ + ix)] &&
            exact_segment_free_fast(m_, boxes_, p, at(iy * nx_ + ix), r_))
          out.push_back(iy * nx_ + ix);
    return out;
  }

  const Map& m_;
  std::vector<Rect> boxes_;
  double r_, h_;
  int nx_, ny_;
  std::vector<char> free_;
  std::vector<unsigned> links_;  // bit k: the segment to neighbour k is free
};

inline Vec2 random_free_point(Rng& rng, const Map& m, double r) {
  for (;;) {
    const auto [x, y] =
        uniform_xy(rng, m.bounds.min.x(), m.bounds.max.x(), m.bounds.min.y(), m.bounds.max.y());
    if (exact_point_free(m, Vec2(x, y), r)) return Vec2(x, y);
  }
}

// The trials of the grid-versus-lattice tests: `trials` 60 x 40 maps of
// `obstacles` circles and polygons of size up to 6 (random_shape_map), each
// with a radius drawn in [0.5, 2], handed to visit(trial, map, r) in turn (the
// map may be changed).
template <class Visit>
void for_small_shape_maps(Rng& rng, int trials, int obstacles, Visit&& visit) {
  for (int trial = 0; trial < trials; ++trial) {
    Map m = random_shape_map(rng, 60.0, 40.0, obstacles, 6.0);
    const double r = uniform(rng, 0.5, 2.0);
    visit(trial, m, r);
  }
}

// Sample k of the square cell of side `cell` with lower corner `corner`: the
// lower corner (k = 0), the upper one (k = 1), else a uniform point of the cell.
inline Vec2 cell_sample(Rng& rng, const Vec2& corner, double cell, int k) {
  return corner + cell * Vec2(k < 2 ? k : uniform01(rng), k < 2 ? k : uniform01(rng));
}

// The queries of the grid-versus-lattice tests: `pairs` pairs of points free
// for radius r on m (random_free_point), each handed to visit(a, b) in turn.
template <class Visit>
void for_random_free_pairs(Rng& rng, const Map& m, double r, int pairs, Visit&& visit) {
  for (int q = 0; q < pairs; ++q) {
    const Vec2 a = random_free_point(rng, m, r), b = random_free_point(rng, m, r);
    visit(a, b);
  }
}

}  // namespace cecbs::test
