#include <catch2/catch.hpp>

#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>

#include "cecbs/collision/disk_box.hpp"
#include "cecbs/core/random.hpp"
#include "fcl_settings.hpp"  // private to collision/ (test include path)

using namespace cecbs;

namespace {

Rect rect(double x0, double y0, double x1, double y1) {
  return Rect{Vec2(x0, y0), Vec2(x1, y1)};
}

}  // namespace

//   y
//  12 |  a------------b        segment y = 12 over the box: d = 2
//  10 |   +--------+
//     |   |  box   |  a'---b'  segment right of the box at x in [13, 16]: d = 3
//   0 |   +--------+
//     +---0--------10---------> x
TEST_CASE("segment_rect_distance on axis-parallel segments", "[disk_box]") {
  const Rect box = rect(0, 0, 10, 10);
  CHECK(segment_rect_distance(Vec2(-3, 12), Vec2(14, 12), box) == 2.0);
  CHECK(segment_rect_distance(Vec2(13, 5), Vec2(16, 5), box) == 3.0);
  CHECK(segment_rect_distance(Vec2(10, 5), Vec2(16, 5), box) == 0.0);    // starts on the edge
  CHECK(segment_rect_distance(Vec2(-5, 10), Vec2(15, 10), box) == 0.0);  // runs along the top edge
  CHECK(segment_intersects_rect(Vec2(-5, 10), Vec2(15, 10), box));
  CHECK_FALSE(segment_intersects_rect(Vec2(-5, 10.5), Vec2(15, 10.5), box));
}

//   the segment crosses the box without an endpoint inside: distance 0
//        b
//   +---/---+
//   |  /    |
//   +-/-----+
//    a
TEST_CASE("a segment through the box is at distance 0", "[disk_box]") {
  const Rect box = rect(0, 0, 10, 4);
  CHECK(segment_intersects_rect(Vec2(1, -3), Vec2(6, 8), box));
  CHECK(segment_rect_distance_sq(Vec2(1, -3), Vec2(6, 8), box) == 0.0);
  CHECK(capsule_rect_distance(Vec2(1, -3), Vec2(6, 8), 0.5, box) == 0.0);
  CHECK(capsule_touches_rect(Vec2(1, -3), Vec2(6, 8), 0.5, box));
}

// The segment (5,20)-(21,8) has direction (4,-3); its closest point to the
// corner (10,10) is (13,14), at (3,4) from it: exactly 5.
//   (5,20)
//       .
//          *  (13,14): the closest point, 5 from the corner
//   +----+    .
//   |box |       .
//   +----+          (21,8)
//   corner (10,10) = the box's top right
TEST_CASE("a segment passing a corner: touching at exactly r, clear at r + 1e-7", "[disk_box]") {
  const Rect box = rect(0, 0, 10, 10);
  const Vec2 a(5, 20);
  const Vec2 b(21, 8);
  CHECK(segment_rect_distance(a, b, box) == 5.0);
  CHECK(capsule_touches_rect(a, b, 5.0, box));  // touching counts as collision
  CHECK(capsule_rect_distance(a, b, 5.0, box) == 0.0);
  CHECK_FALSE(capsule_touches_rect(a, b, 5.0 - 1e-7, box));
  CHECK(capsule_rect_distance(a, b, 5.0 - 1e-7, box) == Approx(1e-7).epsilon(1e-6));
}

//  a disk (degenerate segment) near a zero-width box (a wall x = 4, 0 <= y <= 6)
//      |
//      |   o  p = (6, 3), r = 2: touching
//      |
TEST_CASE("degenerate segments and zero-width rectangles", "[disk_box]") {
  const Rect wall = rect(4, 0, 4, 6);
  const Vec2 p(6, 3);
  CHECK(segment_rect_distance(p, p, wall) == 2.0);
  CHECK(capsule_touches_rect(p, p, 2.0, wall));
  CHECK_FALSE(capsule_touches_rect(p, p, 1.999, wall));
  CHECK(segment_rect_distance(Vec2(4, 3), Vec2(4, 3), wall) == 0.0);  // a point on the wall
  CHECK(segment_rect_distance(Vec2(6, 9), Vec2(6, 9), wall) == std::hypot(2.0, 3.0));
}

// Independent of FCL: the distance is a minimum over the segment's points, so it
// is at most the distance of every sampled point, and (the point-to-rectangle
// distance being 1-Lipschitz) at least the sampled minimum minus half the
// sample spacing.
TEST_CASE("segment_rect_distance brackets densely sampled point distances", "[disk_box]") {
  Rng rng(11);
  for (int n = 0; n < 2000; ++n) {
    const Vec2 lo(uniform(rng, 0, 50), uniform(rng, 0, 50));
    const Rect box{lo, lo + Vec2(uniform(rng, 0, 20), uniform(rng, 0, 20))};
    const Vec2 a(uniform(rng, -20, 90), uniform(rng, -20, 90));
    const Vec2 b = a + Vec2(uniform(rng, -30, 30), uniform(rng, -30, 30));
    const double d = segment_rect_distance(a, b, box);
    constexpr int kSamples = 400;
    double sampled = std::numeric_limits<double>::infinity();
    for (int k = 0; k <= kSamples; ++k) sampled = std::min(sampled, box.distance(a + (b - a) * k / kSamples));
    REQUIRE(d <= sampled + 1e-12);
    REQUIRE(d >= sampled - 0.5 * (b - a).norm() / kSamples - 1e-12);
  }
}

namespace {

// One random capsule-box case at the scale of a map of extent `extent`.
struct Case {
  Rect box;
  Vec2 a;
  Vec2 b;
  double r;
};

// A point of the box's boundary and an outward unit direction there (the edge
// normal, or for a corner any direction of its normal cone).
void boundary_point(Rng& rng, const Rect& box, Vec2& q, Vec2& n) {
  const int side = static_cast<int>(uniform_index(rng, 8));
  const double u = uniform01(rng);
  if (side < 4) {
    const int axis = side / 2;
    const bool upper = side % 2 == 1;
    q = box.min + u * (box.max - box.min);
    q[axis] = upper ? box.max[axis] : box.min[axis];
    n = Vec2::Zero();
    n[axis] = upper ? 1.0 : -1.0;
    return;
  }
  const bool right = (side & 1) != 0;
  const bool top = (side & 2) != 0;
  q = Vec2(right ? box.max.x() : box.min.x(), top ? box.max.y() : box.min.y());
  const double angle = 0.5 * std::numbers::pi * u;
  n = Vec2((right ? 1.0 : -1.0) * std::cos(angle), (top ? 1.0 : -1.0) * std::sin(angle));
}

Case random_case(Rng& rng, double extent) {
  Case c;
  const Vec2 lo(uniform(rng, 0, extent), uniform(rng, 0, extent));
  Vec2 size(uniform(rng, 0, 0.2 * extent), uniform(rng, 0, 0.2 * extent));
  if (uniform_index(rng, 20) == 0) size[uniform_index(rng, 2)] = 0.0;  // zero-width walls
  c.box = Rect{lo, lo + size};
  c.r = uniform(rng, 1e-3, 0.05) * extent;
  const double len = uniform(rng, 0.0, 0.25) * extent;
  const double angle = uniform(rng, 0.0, 2.0 * std::numbers::pi);
  const Vec2 dir(std::cos(angle), std::sin(angle));
  switch (uniform_index(rng, 5)) {
    case 0:  // anywhere
      c.a = Vec2(uniform(rng, -0.2, 1.2), uniform(rng, -0.2, 1.2)) * extent;
      c.b = c.a + len * dir;
      break;
    case 1:  // a disk: degenerate segment
      c.a = Vec2(uniform(rng, -0.2, 1.2), uniform(rng, -0.2, 1.2)) * extent;
      c.b = c.a;
      break;
    case 2: {  // through the box: a line through one of its points
      const Vec2 inside = c.box.min + Vec2(uniform01(rng), uniform01(rng)).cwiseProduct(size);
      c.a = inside - uniform01(rng) * len * dir;
      c.b = inside + uniform01(rng) * len * dir;
      break;
    }
    default: {  // near-touching: closest point at r + eps from the boundary
      static constexpr double kEps[] = {0.0, 1e-12, -1e-12, 1e-9, -1e-9, 1e-7, -1e-7, 1e-5, -1e-5, 1e-3};
      Vec2 q;
      Vec2 n;
      boundary_point(rng, c.box, q, n);
      const Vec2 p = q + (c.r + kEps[uniform_index(rng, std::size(kEps))] * extent) * n;
      const Vec2 t(-n.y(), n.x());
      c.a = p - uniform01(rng) * len * t;
      c.b = p + uniform01(rng) * len * t;
      if (uniform_index(rng, 2) == 0) c.b = p + len * n;  // or leaving it, endpoint nearest
    }
  }
  return c;
}

// FCL's exact sphere-box distance (closed form in FCL 0.7, GST_INDEP) of the
// disk of radius r centred at a + t (b - a), minimised over t in [0, 1] by golden
// section. The capsule is the union of those disks, and t -> max(0, dist(c(t),
// box) - r) is convex, so the minimum is the capsule-box distance; unlike FCL's
// capsule-box GJK it stays exact up to rounding near contact.
double fcl_sphere_sweep_distance(const Case& c, const fcl::Boxd& box, const fcl::Transform3d& box_pose) {
  const fcl::DistanceRequestd request = fcl_distance_request();
  const fcl::Sphered sphere(c.r);
  auto at = [&](double t) {
    const Vec2 p = c.a + t * (c.b - c.a);
    fcl::Transform3d pose = fcl::Transform3d::Identity();
    pose.translation() = fcl::Vector3d(p.x(), p.y(), 0.0);
    fcl::DistanceResultd result;
    fcl::distance(&sphere, pose, &box, box_pose, request, result);
    return std::max(0.0, result.min_distance);  // < 0 when overlapping
  };
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double lo = 0.0;
  double hi = 1.0;
  double x1 = hi - g * (hi - lo);
  double x2 = lo + g * (hi - lo);
  double f1 = at(x1);
  double f2 = at(x2);
  double best = std::min({at(0.0), at(1.0), f1, f2});
  for (int k = 0; k < 80; ++k) {
    if (f1 <= f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - g * (hi - lo);
      f1 = at(x1);
      best = std::min(best, f1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + g * (hi - lo);
      f2 = at(x2);
      best = std::min(best, f2);
    }
  }
  return best;
}

}  // namespace

// The property that licenses the closed form (issue 2): 120,000 random cases
// (random, degenerate, through the box, near-touching at r + eps with |eps| from
// 0 to 1e-3 of the map's extent, zero-width boxes; map extents 4, 540, 1600),
// each compared with FCL, distance and boolean answer:
//  - distance vs FCL's exact sphere-box swept along the segment: to 1e-9, all cases;
//  - distance vs FCL's capsule-box GJK (fcl_distance_request): to 1e-9 wherever
//    the gap exceeds 1e-6 of the extent. Nearer contact FCL's GJK is itself only
//    accurate to ~2e-9 of the extent and always errs high (never below the truth),
//    so there the check is one-sided: the closed form never exceeds FCL's answer
//    by more than 1e-9 (it is never the less safe of the two);
//  - boolean vs FCL's capsule-box collide (fcl_collision_request): equal except
//    within 1e-8 of the extent of touching, where FCL's GJK (tolerance 1e-9) may
//    answer either way;
//  - boolean vs the sphere sweep (touching iff its minimum is 0): equal except
//    within 1e-12 of the extent of touching (rounding of the constructed cases).
TEST_CASE("closed form agrees with FCL on 120,000 random capsule-box cases", "[disk_box][fcl]") {
  Rng rng(20240607);
  const fcl::DistanceRequestd dist_request = fcl_distance_request();
  const fcl::CollisionRequestd coll_request = fcl_collision_request();
  constexpr double kExtents[] = {4.0, 540.0, 1600.0};
  constexpr int kCases = 120000;
  int near_contact = 0;
  for (int n = 0; n < kCases; ++n) {
    const double extent = kExtents[n % std::size(kExtents)];
    const Case c = random_case(rng, extent);
    const fcl::Boxd box = fcl_box(c.box, fcl_box_thickness(extent));
    const fcl::Transform3d box_pose = fcl_box_pose(c.box);
    const FclSweptDisk swept = fcl_swept_disk(c.a, c.b, c.r);
    const double closed = capsule_rect_distance(c.a, c.b, c.r, c.box);
    const bool closed_touch = capsule_touches_rect(c.a, c.b, c.r, c.box);
    const double gap = segment_rect_distance(c.a, c.b, c.box) - c.r;  // signed
    INFO("case " << n << " box [" << c.box.min.transpose() << "] [" << c.box.max.transpose() << "] a ["
                 << c.a.transpose() << "] b [" << c.b.transpose() << "] r " << c.r << " gap " << gap);

    const double sweep = fcl_sphere_sweep_distance(c, box, box_pose);
    REQUIRE(std::abs(sweep - closed) <= 1e-9);
    if (std::abs(gap) > 1e-12 * extent) REQUIRE((sweep == 0.0) == closed_touch);

    fcl::DistanceResultd dist_result;
    fcl::distance(&swept.geometry(), swept.pose, &box, box_pose, dist_request, dist_result);
    const double gjk = std::max(0.0, dist_result.min_distance);  // < 0 when overlapping
    REQUIRE(closed - gjk <= 1e-9);
    if (std::abs(gap) > 1e-6 * extent) {
      REQUIRE(std::abs(gjk - closed) <= 1e-9);
    } else {
      ++near_contact;
    }

    fcl::CollisionResultd coll_result;
    fcl::collide(&swept.geometry(), swept.pose, &box, box_pose, coll_request, coll_result);
    if (coll_result.isCollision() != closed_touch) {
      REQUIRE(std::abs(gap) <= 1e-8 * extent);
    }
  }
  // The generator must really exercise contact (2 of its 5 kinds are near-touching).
  CHECK(near_contact > kCases / 10);
}
