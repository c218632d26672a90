#pragma once
// The guide of an agent: the exact shortest path of a disk that covers its body
// among the obstacles (free_space/disk_shortest_path.hpp, the search the lower bound
// uses), other agents ignored. RRT* (lowlevel/src/rrt_star.hpp) puts it into its tree before
// sampling, so a search without constraints returns a path no longer than the
// guide, and samples around it; it still samples the whole free space, so other
// homotopy classes stay reachable when constraints block the guide.
//
// The disk is the body's bounding circle (any heading fits in it) inflated by
// the validator's margin, plus a sliver (kGuideSlack of the map's longer side,
// at least 4x the shortest path's own tolerance) so that the path, which the
// search lets come that close to an obstacle, stays clear in the validator's
// exact checks. Its arcs become tangent polylines (tangent_polyline) turning at
// most kGuideTurn per vertex: they lie outside the inflated obstacles, so every
// edge of the guide is valid against obstacles and the tree keeps it whole
// when there are no constraints. Boxes, circles and convex polygons are all
// searched exactly.

#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <tuple>
#include <vector>

#include "cecbs/core/geometry.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"

namespace cecbs {

constexpr double kGuideSlack = 4e-9;
constexpr double kGuideTurn = 0.2;  // [rad]: arcs are at most 0.33% longer as polylines

struct Guide {
  std::vector<Vec2> points;   // start ... goal
  std::vector<double> along;  // along[k]: length of the polyline up to points[k]
  double length() const { return along.empty() ? 0.0 : along.back(); }
  // The point at arc length s in [0, length()].
  Vec2 at(double s) const;
};

// The guides of one map, by radius, start and goal, computed once each (the
// corner graph of a radius is built on first use). Thread-safe: the planner's
// calls on two threads share it.
class GuideCache {
 public:
  explicit GuideCache(const Map& map) : map_(map) {}

  // The guide of a disk of `radius` (the body's covering radius plus margin;
  // the sliver is added here) from start to goal, or null when no such path
  // exists (the goal may still be reachable for a body that turns).
  std::shared_ptr<const Guide> guide(double radius, const Vec2& start, const Vec2& goal);

 private:
  using Key = std::tuple<double, double, double, double, double>;
  Map map_;
  std::mutex mutex_;
  std::map<double, std::shared_ptr<const DiskShortestPaths>> graphs_;
  std::map<Key, std::shared_ptr<const Guide>> guides_;
};

}  // namespace cecbs
