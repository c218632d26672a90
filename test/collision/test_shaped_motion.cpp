#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "cecbs/collision/relative_motion.hpp"
#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

constexpr double kPi = std::numbers::pi;

// A disk, a box or a random convex polygon around (0, 0), of size ~`size`.
Body random_body(Rng& rng, double size) {
  const double pick = uniform01(rng);
  if (pick < 0.2) return Body::disk(uniform(rng, 0.2, 1.0) * size);
  if (pick < 0.6) return Body::box(uniform(rng, 0.5, 2.0) * size, uniform(rng, 0.1, 1.0) * size);
  for (;;) {
    std::vector<Vec2> v;
    const int n = 3 + static_cast<int>(uniform_index(rng, 8));
    for (int k = 0; k < n; ++k) {
      const double a = 2 * kPi * (k + uniform(rng, 0.0, 0.8)) / n;
      const double r = uniform(rng, 0.3, 1.0) * size;
      v.emplace_back(r * std::cos(a), r * std::sin(a));
    }
    const std::vector<Vec2> hull = convex_hull(v);
    try {
      return Body::polygon(hull);
    } catch (const std::invalid_argument&) {
      // (0, 0) on an edge or collinear vertices: draw again
    }
  }
}

// The exact distance (disks as disks, not as their outlines).
double distance_at(const Body& bi, const Pose& qi, const Body& bj, const Pose& qj) {
  const auto shape = [](const Body& b, const Pose& q) {
    return b.is_disk() ? std::vector<Vec2>{q.p} : b.outline(q.p, q.theta);
  };
  const double grow = (bi.is_disk() ? bi.radius() : 0.0) + (bj.is_disk() ? bj.radius() : 0.0);
  return std::max(0.0, convex_distance(shape(bi, qi), shape(bj, qj)) - grow);
}

}  // namespace

TEST_CASE("first_contact of two disks is the closed form of first_conflict", "[shaped_motion]") {
  // a: (0,0) -> (10,0), b: (10,0) -> (0,0), radii 1 + 1, over [2, 4]:
  // they meet when |10 - 10 u - 10 u| = 2, u = 0.4, t = 2.8.
  const auto t =
      first_contact(Body::disk(1), {{0, 0}}, {{10, 0}}, Body::disk(1), {{10, 0}}, {{0, 0}}, 2.0, 4.0);
  REQUIRE(t);
  CHECK(*t == Approx(2.8));
  // Touching is no contact for disks.
  CHECK_FALSE(
      first_contact(Body::disk(1), {{0, 0}}, {{10, 0}}, Body::disk(1), {{0, 2}}, {{10, 2}}, 0.0, 1.0));
  CHECK_THROWS_WITH(
      first_contact(Body::disk(1), {{0, 0}}, {{1, 0}}, Body::disk(1), {{5, 5}}, {{5, 5}}, 1.0, 0.0),
      "first_contact: need finite t0 <= t1 (got 1, 0)");
  CHECK_THROWS_WITH(
      first_contact(Body::box(2, 1), {{0, 0}, NAN}, {{1, 0}}, Body::disk(1), {{5, 5}}, {{5, 5}}, 0, 1),
      "first_contact: pose i0 = (0, 0, nan) is not finite");
}

TEST_CASE("two boxes turning in place touch only at their corners", "[shaped_motion]") {
  // Two 4 x 2 boxes 4.2 apart along x. Standing still at theta 0 they are
  // 0.2 apart; the left one turning by pi/2 about its centre swings its
  // corner out to sqrt(5) = 2.236 > 2.2, so they touch during the turn.
  //   +----+    +----+
  //   | a  |    |  b |      a turns, b stays
  //   +----+    +----+
  const Body box = Body::box(4, 2);
  const Pose a0{{0, 0}, 0.0};
  const Pose b0{{4.2, 0}, 0.0};
  CHECK_FALSE(first_contact(box, a0, a0, box, b0, b0, 0.0, 1.0));
  const auto t = first_contact(box, a0, {{0, 0}, kPi / 2}, box, b0, b0, 0.0, 1.0);
  REQUIRE(t);
  const double s = *t;
  // The corner (2, -1), at angle -atan(1/2) and radius sqrt 5, turns towards
  // the x axis; its x = sqrt 5 cos(th - atan(1/2)) first reaches 2.2 at:
  const double th_hit = std::atan(0.5) - std::acos(2.2 / std::sqrt(5.0));
  CHECK(s * kPi / 2 == Approx(th_hit).margin(1e-5));
  // Just before the contact the boxes are apart.
  CHECK(distance_at(box, {{0, 0}, (s - 1e-4) * kPi / 2}, box, b0) > 0.0);
}

TEST_CASE("first_contact never misses a contact that dense sampling sees", "[shaped_motion]") {
  Rng rng(2026);
  int contacts = 0;
  int clear = 0;
  for (int round = 0; round < 400; ++round) {
    const Body bi = random_body(rng, uniform(rng, 0.5, 5.0));
    const Body bj = random_body(rng, uniform(rng, 0.5, 5.0));
    const auto pose = [&] {
      return Pose{{uniform(rng, -10, 10), uniform(rng, -10, 10)}, uniform(rng, -4, 4)};
    };
    const Pose i0 = pose();
    const Pose i1 = uniform01(rng) < 0.3 ? Pose{i0.p, uniform(rng, -7, 7)} : pose();
    const Pose j0 = pose();
    const Pose j1 = uniform01(rng) < 0.3 ? j0 : pose();
    const double t0 = uniform(rng, 0, 5);
    const double t1 = t0 + uniform(rng, 0.1, 5);
    const auto t = first_contact(bi, i0, i1, bj, j0, j1, t0, t1);
    const double eps = kShapedClearance * (bi.bounding_radius() + bj.bounding_radius());
    const double end = t ? (*t - t0) / (t1 - t0) : 1.0;
    // Before the reported contact (up to the end if none) every sample keeps
    // eps; the reported contact is one (distance <= 2 eps).
    const int n = 4000;
    for (int k = 0; k <= n; ++k) {
      const double s = end * k / n;
      if (t && s >= end) break;
      const double d = distance_at(bi, interpolate(i0, i1, s), bj, interpolate(j0, j1, s));
      INFO("round " << round << " s=" << s);
      REQUIRE(d >= eps * (1 - 1e-9));
    }
    if (t)
      REQUIRE(distance_at(bi, interpolate(i0, i1, end), bj, interpolate(j0, j1, end)) <= 2 * eps + 1e-12);
    (t ? contacts : clear) += 1;
  }
  // Both kinds of answer were exercised.
  CHECK(contacts > 50);
  CHECK(clear > 50);
}
