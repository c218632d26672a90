#include "cecbs/collision/collision_world.hpp"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cecbs/collision/disk_obstacle.hpp"
#include "fcl_settings.hpp"
#include "fcl_shaped.hpp"
#include "rect_grid.hpp"
#include "shaped_world.hpp"

namespace cecbs {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();
// The capsule that proves a shaped motion clear is its bounding radius grown
// by this share: far above the rounding of the capsule checks and the shaped
// clearance (kShapedClearance), so a motion it accepts is clear by a margin.
constexpr double kBoundingCapsuleSlack = 1e-4;

bool finite(const Vec2& p) {
  return std::isfinite(p.x()) && std::isfinite(p.y());
}

std::string show(const Vec2& p) {
  std::ostringstream out;
  out << "(" << p.x() << ", " << p.y() << ")";
  return out.str();
}

void validate_rect(const Rect& rect, const std::string& name) {
  if (!finite(rect.min) || !finite(rect.max)) {
    throw std::invalid_argument("CollisionWorld: " + name + " has a non-finite coordinate: min " +
                                show(rect.min) + ", max " + show(rect.max));
  }
  if (rect.min.x() > rect.max.x() || rect.min.y() > rect.max.y()) {
    throw std::invalid_argument("CollisionWorld: " + name + " has min " + show(rect.min) + " > max " +
                                show(rect.max));
  }
}

void require_finite(const char* query, const Vec2& a, const Vec2& b) {
  if (!finite(a))
    throw std::invalid_argument(std::string("CollisionWorld::") + query + ": a = " + show(a) +
                                " is not finite");
  if (!finite(b))
    throw std::invalid_argument(std::string("CollisionWorld::") + query + ": b = " + show(b) +
                                " is not finite");
}

// A shared_ptr that does not own: FCL's CollisionObject wants one, and the
// per-query geometries live on the caller's stack (no allocation, no refcount).
std::shared_ptr<fcl::CollisionGeometryd> borrow(fcl::CollisionGeometryd& geometry) {
  return std::shared_ptr<fcl::CollisionGeometryd>(std::shared_ptr<void>(), &geometry);
}

void* index_to_user_data(int i) {
  return reinterpret_cast<void*>(static_cast<std::uintptr_t>(i));
}
int user_data_to_index(const fcl::CollisionObjectd* object) {
  return static_cast<int>(reinterpret_cast<std::uintptr_t>(object->getUserData()));
}

// A query object for FCL's broadphase that is nothing but a given AABB: the
// closed-form narrowphase needs no FCL shape, and setting the box directly
// skips FCL's per-object set-up (computeLocalAABB, computeAABB), ~20 of ~130 ns
// per query on the 20-obstacle map (bench_collision_world). FCL's traversal
// reads only the AABB and the node type of the query (`tag`: any non-octree
// shape, never modified, so one serves all threads).
class AabbQuery : public fcl::CollisionObjectd {
 public:
  AabbQuery(fcl::CollisionGeometryd& tag, const fcl::AABBd& box) : fcl::CollisionObjectd(nullptr) {
    cgeom = borrow(tag);
    cgeom_const = cgeom;
    aabb = box;
  }
};

}  // namespace

struct CollisionWorld::Impl {
  Map map;
  CollisionWorldOptions options;
  Broadphase broadphase = Broadphase::FclTree;
  double thickness = 1.0;
  fcl::CollisionRequestd collision_request = fcl_collision_request();
  fcl::DistanceRequestd distance_request = fcl_distance_request();
  std::vector<Rect> bounding;  // each obstacle's bounding box (a box's is itself)
  std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects;  // each obstacle's FCL shape (fcl_obstacle)
  fcl::DynamicAABBTreeCollisionManagerd manager;  // built whatever the broadphase: clearance uses it
  RectGrid grid;                                  // built for Broadphase::Grid only

  Impl(const Map& m, CollisionWorldOptions o);

  // One query: a disk of radius r swept along [a, b].
  struct Query {
    const Impl* world;
    Vec2 a;
    Vec2 b;
    double r;
    Vec2 lo;                        // the capsule's bounding box: the
    Vec2 hi;                        // segment's, grown by r
    FclSweptDisk* swept = nullptr;  // the FCL narrowphase only
    bool stop_at_first = true;
    int hit = -1;             // lowest index found touching, -1 if none
    double best = kInfinity;  // least distance found
  };
  // The lowest index of an obstacle the capsule touches (with stop_at_first,
  // any such index), or -1; and the capsule's distance to the obstacles.
  Query make_query(const Vec2& a, const Vec2& b, double r, bool stop_at_first) const;
  int hit(const Vec2& a, const Vec2& b, double r, bool stop_at_first) const;
  double nearest(const Vec2& a, const Vec2& b, double r) const;
  // Every obstacle whose bounding box meets the box [lo, hi] (closed), ascending.
  std::vector<int> candidates(const Vec2& lo, const Vec2& hi) const;
  bool clear_of_bounds(const Vec2& p, double r) const;

  bool candidate_touches(const Query& q, int i) const;
  bool touches(const Query& q, int i) const;
  double distance(const Query& q, int i) const;
  void find_hits(Query& q) const;
  double min_distance(Query& q) const;
  fcl::AABBd query_aabb(const Query& q) const;
  // Behind a pointer so that const queries can hand FCL the non-const geometry
  // it asks for (FCL does not modify it; see AabbQuery).
  std::unique_ptr<fcl::Boxd> query_tag = std::make_unique<fcl::Boxd>(1.0, 1.0, 1.0);

  static bool collide_callback(fcl::CollisionObjectd* leaf, fcl::CollisionObjectd* query, void* data);
  static bool distance_callback(fcl::CollisionObjectd* leaf, fcl::CollisionObjectd* query, void* data,
                                double& dist);
};

CollisionWorld::Impl::Impl(const Map& m, CollisionWorldOptions o) : map(m), options(o) {
  validate_rect(map.bounds, "bounds");
  // Circles and polygons are valid by construction (Obstacle checks them).
  for (std::size_t i = 0; i < map.obstacles.size(); ++i) {
    if (map.obstacles[i].is_box()) validate_rect(map.obstacles[i].box(), "obstacle " + std::to_string(i));
  }
  const int n = static_cast<int>(map.obstacles.size());
  broadphase = options.broadphase;
  if (broadphase == Broadphase::Auto) {
    broadphase = n <= kBruteForceMaxObstacles ? Broadphase::BruteForce : Broadphase::FclTree;
  }
  thickness = fcl_box_thickness(std::max(map.bounds.width(), map.bounds.height()));
  bounding = bounding_boxes(map.obstacles);
  std::vector<fcl::CollisionObjectd*> raw;
  for (int i = 0; i < n; ++i) {
    const Obstacle& o = map.obstacles[i];
    objects.push_back(
        std::make_unique<fcl::CollisionObjectd>(fcl_obstacle(o, thickness), fcl_obstacle_pose(o)));
    objects.back()->setUserData(index_to_user_data(i));
    raw.push_back(objects.back().get());
  }
  manager.registerObjects(raw);
  manager.setup();
  if (broadphase == Broadphase::Grid) grid = RectGrid(bounding);
}

CollisionWorld::Impl::Query CollisionWorld::Impl::make_query(const Vec2& a, const Vec2& b, double r,
                                                             bool stop_at_first) const {
  return Query{.world = this,
               .a = a,
               .b = b,
               .r = r,
               .lo = a.cwiseMin(b).array() - r,
               .hi = a.cwiseMax(b).array() + r,
               .stop_at_first = stop_at_first};
}

int CollisionWorld::Impl::hit(const Vec2& a, const Vec2& b, double r, bool stop_at_first) const {
  Query q = make_query(a, b, r, stop_at_first);
  if (options.narrowphase == Narrowphase::ClosedForm) {
    find_hits(q);
    return q.hit;
  }
  FclSweptDisk swept = fcl_swept_disk(a, b, r);  // only here: it is large, and slow to set up
  q.swept = &swept;
  find_hits(q);
  return q.hit;
}

double CollisionWorld::Impl::nearest(const Vec2& a, const Vec2& b, double r) const {
  Query q = make_query(a, b, r, false);
  if (options.narrowphase == Narrowphase::ClosedForm) return min_distance(q);
  FclSweptDisk swept = fcl_swept_disk(a, b, r);
  q.swept = &swept;
  return min_distance(q);
}

// The disk of radius r at p lies in the bounds iff its centre lies in the
// bounds shrunk by r. Written with >= / <= so that NaN is outside.
bool CollisionWorld::Impl::clear_of_bounds(const Vec2& p, double r) const {
  return p.x() - r >= map.bounds.min.x() && p.x() + r <= map.bounds.max.x() &&
         p.y() - r >= map.bounds.min.y() && p.y() + r <= map.bounds.max.y();
}

// The same bounding-box reject as capsule_touches_rect's, inline, before the
// narrowphase: most candidates of a loop or a grid cell are far from the
// capsule. An obstacle lies in its bounding box, so the reject is sound for
// every shape.
bool CollisionWorld::Impl::candidate_touches(const Query& q, int i) const {
  const Rect& o = bounding[i];
  if (o.min.x() > q.hi.x() || o.max.x() < q.lo.x() || o.min.y() > q.hi.y() || o.max.y() < q.lo.y())
    return false;
  return touches(q, i);
}

bool CollisionWorld::Impl::touches(const Query& q, int i) const {
  if (options.narrowphase == Narrowphase::ClosedForm)
    return capsule_touches_obstacle(q.a, q.b, q.r, map.obstacles[i]);
  fcl::CollisionResultd result;
  fcl::collide(&q.swept->geometry(), q.swept->pose, objects[i]->collisionGeometry().get(),
               objects[i]->getTransform(), collision_request, result);
  return result.isCollision();
}

double CollisionWorld::Impl::distance(const Query& q, int i) const {
  if (options.narrowphase == Narrowphase::ClosedForm)
    return capsule_obstacle_distance(q.a, q.b, q.r, map.obstacles[i]);
  fcl::DistanceResultd result;
  fcl::distance(&q.swept->geometry(), q.swept->pose, objects[i]->collisionGeometry().get(),
                objects[i]->getTransform(), distance_request, result);
  return std::max(0.0, result.min_distance);  // FCL reports a negative value when overlapping
}

// The capsule's bounding box (the segment's, grown by r), as an FCL box. It is
// padded by 1e-12 of the coordinates' magnitude because FCL stores AABBs as
// centre +- half side, which can round inward by an ulp; an obstacle at distance
// exactly r must still reach the narrowphase, which alone decides.
fcl::AABBd CollisionWorld::Impl::query_aabb(const Query& q) const {
  const double pad = 1e-12 * (1.0 + q.lo.cwiseAbs().maxCoeff() + q.hi.cwiseAbs().maxCoeff());
  return fcl::AABBd(fcl::Vector3d(q.lo.x() - pad, q.lo.y() - pad, -thickness),
                    fcl::Vector3d(q.hi.x() + pad, q.hi.y() + pad, thickness));
}

std::vector<int> CollisionWorld::Impl::candidates(const Vec2& lo, const Vec2& hi) const {
  std::vector<int> out;
  const auto meets = [&](int i) {
    const Rect& o = bounding[static_cast<std::size_t>(i)];
    return o.min.x() <= hi.x() && o.max.x() >= lo.x() && o.min.y() <= hi.y() && o.max.y() >= lo.y();
  };
  if (broadphase == Broadphase::BruteForce) {
    for (int i = 0; i < static_cast<int>(map.obstacles.size()); ++i)
      if (meets(i)) out.push_back(i);
    return out;
  }
  if (broadphase == Broadphase::Grid) {
    grid.visit(lo, hi, [&](int i) {
      if (meets(i)) out.push_back(i);
      return false;
    });
  } else if (!objects.empty()) {
    // The tree reports every leaf whose AABB overlaps the query box (padded
    // as query_aabb pads); the exact box test above decides.
    Query q = make_query(lo, hi, 0.0, false);
    AabbQuery query(*query_tag, query_aabb(q));
    manager.collide(&query, &out, [](fcl::CollisionObjectd* leaf, fcl::CollisionObjectd*, void* found) {
      static_cast<std::vector<int>*>(found)->push_back(user_data_to_index(leaf));
      return false;  // all of them
    });
    std::erase_if(out, [&](int i) { return !meets(i); });
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool CollisionWorld::Impl::collide_callback(fcl::CollisionObjectd* leaf, fcl::CollisionObjectd*, void* data) {
  Query& q = *static_cast<Query*>(data);
  const int i = user_data_to_index(leaf);
  if ((q.hit < 0 || i < q.hit) && q.world->touches(q, i)) q.hit = i;
  return q.stop_at_first && q.hit >= 0;  // true ends FCL's traversal
}

bool CollisionWorld::Impl::distance_callback(fcl::CollisionObjectd* leaf, fcl::CollisionObjectd*, void* data,
                                             double& dist) {
  Query& q = *static_cast<Query*>(data);
  q.best = std::min(q.best, q.world->distance(q, user_data_to_index(leaf)));
  dist = std::min(dist, q.best);  // FCL prunes with it
  return q.best <= 0.0;           // touching: nothing can be nearer
}

void CollisionWorld::Impl::find_hits(Query& q) const {
  if (broadphase == Broadphase::BruteForce) {
    const int n = static_cast<int>(map.obstacles.size());
    for (int i = 0; i < n; ++i) {
      if (candidate_touches(q, i)) {
        q.hit = i;
        return;  // ascending order: the first hit is the lowest index
      }
    }
    return;
  }
  if (broadphase == Broadphase::Grid) {
    grid.visit(q.lo, q.hi, [&](int i) {
      if ((q.hit < 0 || i < q.hit) && candidate_touches(q, i)) q.hit = i;
      return q.stop_at_first && q.hit >= 0;
    });
    return;
  }
  if (objects.empty()) return;
  if (options.narrowphase == Narrowphase::Fcl) {
    fcl::CollisionObjectd query(borrow(q.swept->geometry()), q.swept->pose);
    manager.collide(&query, &q, collide_callback);
    return;
  }
  AabbQuery query(*query_tag, query_aabb(q));
  manager.collide(&query, &q, collide_callback);
}

double CollisionWorld::Impl::min_distance(Query& q) const {
  if (broadphase == Broadphase::BruteForce) {
    for (int i = 0; i < static_cast<int>(objects.size()) && q.best > 0.0; ++i) {
      // The gap between the capsule's bounding box and the obstacle's is a
      // lower bound of their distance: skip obstacles that cannot beat the best.
      const Rect& o = bounding[i];
      const double dx = std::max({0.0, o.min.x() - q.hi.x(), q.lo.x() - o.max.x()});
      const double dy = std::max({0.0, o.min.y() - q.hi.y(), q.lo.y() - o.max.y()});
      if (dx * dx + dy * dy >= q.best * q.best) continue;
      q.best = std::min(q.best, distance(q, i));
    }
    return q.best;
  }
  if (objects.empty()) return q.best;
  // FCL's traversal skips a subtree whose AABB is at least the best distance so
  // far from the query object's AABB. The capsule lies inside that AABB (for the
  // FCL variant FCL's own bounding cube of the capsule), so the AABB distance
  // is a lower bound of the capsule's and nothing nearer is skipped.
  if (options.narrowphase == Narrowphase::Fcl) {
    fcl::CollisionObjectd query(borrow(q.swept->geometry()), q.swept->pose);
    manager.distance(&query, &q, distance_callback);
    return q.best;
  }
  AabbQuery query(*query_tag, query_aabb(q));
  manager.distance(&query, &q, distance_callback);
  return q.best;
}

CollisionWorld::CollisionWorld(const Map& map, CollisionWorldOptions options)
    : impl_(std::make_unique<Impl>(map, options)) {}
CollisionWorld::~CollisionWorld() = default;
CollisionWorld::CollisionWorld(CollisionWorld&&) noexcept = default;
CollisionWorld& CollisionWorld::operator=(CollisionWorld&&) noexcept = default;

const Map& CollisionWorld::map() const {
  return impl_->map;
}
const CollisionWorldOptions& CollisionWorld::options() const {
  return impl_->options;
}
Broadphase CollisionWorld::broadphase() const {
  return impl_->broadphase;
}

bool CollisionWorld::inside_bounds(const Body& body, const Vec2& p) const {
  return impl_->clear_of_bounds(p, body.radius());
}

bool CollisionWorld::point_clear(const Body& body, const Vec2& p) const {
  return segment_clear(body, p, p);
}

// The bounds are convex and the capsule is the convex hull of its two end
// disks, so the end disks inside the bounds put the whole capsule inside.
bool CollisionWorld::segment_clear(const Body& body, const Vec2& a, const Vec2& b) const {
  const double r = body.radius();
  if (!impl_->clear_of_bounds(a, r) || !impl_->clear_of_bounds(b, r)) return false;
  return impl_->hit(a, b, r, true) < 0;
}

double CollisionWorld::clearance(const Body& body, const Vec2& a, const Vec2& b) const {
  require_finite("clearance", a, b);
  return impl_->nearest(a, b, body.radius());
}

bool CollisionWorld::pose_clear(const Body& body, const Pose& q) const {
  if (body.is_disk()) return point_clear(body, q.p);
  Vec2 lo;
  Vec2 hi;
  detail::swept_box(body, q, q, lo, hi);
  if (!lo.allFinite() || !hi.allFinite()) return false;
  return detail::polygon_pose_clear(impl_->map, impl_->candidates(lo, hi), body, q);
}

bool CollisionWorld::motion_clear(const Body& body, const Pose& a, const Pose& b) const {
  if (body.is_disk()) return segment_clear(body, a.p, b.p);
  Vec2 lo;
  Vec2 hi;
  detail::swept_box(body, a, b, lo, hi);
  if (!lo.allFinite() || !hi.allFinite()) return false;
  // At every pose of the motion the body lies in its bounding disk about p,
  // so a capsule a little wider than that disk, clear of the bounds and of
  // every obstacle, proves the motion clear (with room to spare: the outline
  // checks below would say so too) without sweeping the outline. Most motions
  // away from walls end here.
  const double r_out = body.bounding_radius() * (1.0 + kBoundingCapsuleSlack);
  if (std::isfinite(a.theta) && std::isfinite(b.theta) && impl_->clear_of_bounds(a.p, r_out) &&
      impl_->clear_of_bounds(b.p, r_out) && impl_->hit(a.p, b.p, r_out, true) < 0)
    return true;
  if (impl_->options.narrowphase == Narrowphase::Fcl)
    return detail::fcl_polygon_motion_clear(impl_->map, impl_->candidates(lo, hi), body, a, b,
                                            impl_->thickness);
  return detail::polygon_motion_clear(impl_->map, impl_->candidates(lo, hi), body, a, b);
}

bool CollisionWorld::arc_motion_clear(const Body& body, const Pose& a, const Pose& b) const {
  if (a.theta == b.theta) return motion_clear(body, a, b);
  Vec2 lo;
  Vec2 hi;
  detail::arc_swept_box(body, a, b, lo, hi);
  if (!lo.allFinite() || !hi.allFinite()) return false;
  return detail::arc_motion_clear(impl_->map, impl_->candidates(lo, hi), body, a, b);
}

std::optional<int> CollisionWorld::first_obstacle_hit(const Body& body, const Vec2& a, const Vec2& b) const {
  require_finite("first_obstacle_hit", a, b);
  // Not stopping at the first hit: the tree visits leaves in no index order.
  const int i = impl_->hit(a, b, body.radius(), false);
  if (i < 0) return std::nullopt;
  return i;
}

}  // namespace cecbs
