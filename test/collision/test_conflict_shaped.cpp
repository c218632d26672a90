#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <tuple>
#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/collision/conflict_detector.hpp"
#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/convex_polygon.hpp"
#include "cecbs/core/random.hpp"

using namespace cecbs;

namespace {

constexpr double kPi = std::numbers::pi;

Body random_body(Rng& rng) {
  const double pick = uniform01(rng);
  if (pick < 0.3) return Body::disk(uniform(rng, 0.5, 3.0));
  if (pick < 0.8) return Body::box(uniform(rng, 1.0, 6.0), uniform(rng, 0.5, 3.0));
  return Body::polygon({{uniform(rng, 1, 4), 0}, {-1, uniform(rng, 0.5, 2)}, {-1, -uniform(rng, 0.5, 2)}});
}

// A walk of 2-8 points in a 30 x 30 square, heading along each move
// (unwrapped), with waits, turns in place over time and a late start.
std::shared_ptr<const Trajectory> random_walk(Rng& rng) {
  double t = uniform(rng, 0.0, 10.0);
  Vec2 p(uniform(rng, 0, 30), uniform(rng, 0, 30));
  double theta = uniform(rng, -kPi, kPi);
  std::vector<TimedPoint> pts{{p, t, theta}};
  const int n = 2 + static_cast<int>(uniform_index(rng, 7));
  for (int k = 1; k < n; ++k) {
    const double kind = uniform01(rng);
    if (kind < 0.15) {
      t += uniform(rng, 0.5, 5.0);  // wait
    } else if (kind < 0.3) {
      t += uniform(rng, 0.5, 3.0);  // turn in place
      theta += uniform(rng, -3.0, 3.0);
    } else {
      const Vec2 q = (p + Vec2(uniform(rng, -10, 10), uniform(rng, -10, 10))).cwiseMax(0.0).cwiseMin(30.0);
      const Vec2 d = q - p;
      if (d.norm() > 0) {
        const double dir = std::atan2(d.y(), d.x());
        // Turn the short way, unwrapped (strictly less than pi).
        theta += std::clamp(std::remainder(dir - theta, 2 * kPi), -kPi + 1e-6, kPi - 1e-6);
      }
      t += d.norm() / uniform(rng, 0.5, 2.0);
      p = q;
    }
    pts.push_back({p, t, theta});
  }
  return std::make_shared<const Trajectory>(std::move(pts));
}

double distance_at(const Body& bi, const Trajectory& a, const Body& bj, const Trajectory& b, double t) {
  const auto shape = [&](const Body& body, const Trajectory& tr) {
    return body.is_disk() ? std::vector<Vec2>{tr.position_at(t)}
                          : body.outline(tr.position_at(t), tr.heading_at(t));
  };
  const double grow = (bi.is_disk() ? bi.radius() : 0.0) + (bj.is_disk() ? bj.radius() : 0.0);
  return std::max(0.0, convex_distance(shape(bi, a), shape(bj, b)) - grow);
}

}  // namespace

TEST_CASE("first_conflict with two disk bodies is the radius overload", "[conflict_shaped]") {
  Rng rng(4);
  for (int round = 0; round < 200; ++round) {
    const auto a = random_walk(rng);
    const auto b = random_walk(rng);
    const double ra = uniform(rng, 0.5, 3);
    const double rb = uniform(rng, 0.5, 3);
    const auto c1 = first_conflict(*a, Body::disk(ra), *b, Body::disk(rb));
    const auto c2 = first_conflict(*a, ra, *b, rb);
    REQUIRE(c1.has_value() == c2.has_value());
    if (c1) CHECK(c1->t_enter == c2->t_enter);
  }
}

TEST_CASE("two boxes crossing at right angles conflict where their corners meet", "[conflict_shaped]") {
  // a runs east along y = 0, b north along x = 10; both 4 x 2, speed 1.
  // Their bounding circles (r = sqrt 5) meet before the boxes do.
  //           b ^
  //             |
  //   a ===>    +
  const Body box = Body::box(4, 2);
  const Trajectory a({{{0, 0}, 0.0, 0.0}, {{20, 0}, 20.0, 0.0}});
  const Trajectory b({{{10, -10}, 0.0, kPi / 2}, {{10, 10}, 20.0, kPi / 2}});
  const auto c = first_conflict(a, box, b, box);
  REQUIRE(c);
  // a's front edge x = t + 2 meets b's left edge x = 9 while b's front edge
  // y = t - 10 + 2 reaches a's bottom y = -1: both at t = 7.
  CHECK(c->t_enter == Approx(7.0).margin(1e-5));
  CHECK(c->t_exit >= c->t_enter);
  CHECK(c->pos_i.x() == Approx(7.0).margin(1e-5));
  // b three seconds later: its front y = t - 11 reaches a's bottom y = -1 at
  // t = 10, when a spans x [8, 12] and b x [9, 11]: a hit.
  const Trajectory late({{{10, -13}, 0.0, kPi / 2}, {{10, 7}, 20.0, kPi / 2}});
  CHECK(first_conflict(a, box, late, box).has_value());
  const Trajectory later({{{10, -20}, 0.0, kPi / 2}, {{10, 0}, 20.0, kPi / 2}});
  // b's front reaches y = -1 at t = 17: a spans [15, 19], b's x [9, 11]: clear.
  CHECK_FALSE(first_conflict(a, box, later, box).has_value());
}

TEST_CASE("shaped first_conflict agrees with dense sampling", "[conflict_shaped]") {
  Rng rng(77);
  int conflicts = 0;
  for (int round = 0; round < 300; ++round) {
    const Body bi = random_body(rng);
    const Body bj = random_body(rng);
    const auto a = random_walk(rng);
    const auto b = random_walk(rng);
    const auto c = first_conflict(*a, bi, *b, bj);
    const double eps = kShapedClearance * (bi.bounding_radius() + bj.bounding_radius());
    const double t_end = c ? c->t_enter : std::max(a->end_time(), b->end_time()) + 1.0;
    const int n = 3000;
    INFO("round " << round);
    for (int k = 0; k < n; ++k) {
      const double t = t_end * k / n;
      if (c && t >= c->t_enter) break;
      REQUIRE(distance_at(bi, *a, bj, *b, t) >= eps * (1 - 1e-9));
    }
    if (c) {
      ++conflicts;
      REQUIRE(distance_at(bi, *a, bj, *b, c->t_enter) <= 2 * eps + 1e-9);
      REQUIRE(c->t_exit >= c->t_enter);
      // Conservative end: the bounding circles still overlap just before it.
      if (std::isfinite(c->t_exit) && c->t_exit > c->t_enter) {
        const double t = 0.5 * (c->t_enter + c->t_exit);
        REQUIRE((a->position_at(t) - b->position_at(t)).norm() <=
                (bi.bounding_radius() + bj.bounding_radius()) * (1 + 2 * kShapedClearance) + 1e-9);
      }
    }
  }
  CHECK(conflicts > 30);
}

TEST_CASE("ConflictDetector with bodies equals first_conflict on every pair", "[conflict_shaped]") {
  Rng rng(12);
  for (int round = 0; round < 20; ++round) {
    const int n = 12;
    std::vector<Body> bodies;
    std::vector<std::shared_ptr<const Trajectory>> trajs;
    for (int k = 0; k < n; ++k) {
      bodies.push_back(random_body(rng));
      trajs.push_back(random_walk(rng));
    }
    for (AtGoal at_goal : {AtGoal::Park, AtGoal::Vanish}) {
      std::vector<Conflict> expected;
      for (int i = 0; i < n; ++i)
        for (int j = i + 1; j < n; ++j)
          if (auto c = first_conflict(*trajs[i], bodies[i], *trajs[j], bodies[j], at_goal)) {
            c->agent_i = i;
            c->agent_j = j;
            expected.push_back(*c);
          }
      std::sort(expected.begin(), expected.end(), [](const Conflict& x, const Conflict& y) {
        return std::tie(x.t_enter, x.agent_i, x.agent_j) < std::tie(y.t_enter, y.agent_i, y.agent_j);
      });
      ConflictDetector batch(bodies, at_goal);
      batch.set_trajectories(trajs);
      ConflictDetector one_by_one(bodies, at_goal);
      for (int k = 0; k < n; ++k) one_by_one.set_trajectory(k, trajs[static_cast<std::size_t>(k)]);
      for (const ConflictDetector* det : {&batch, &one_by_one}) {
        const std::vector<Conflict> got = det->all_conflicts();
        REQUIRE(got.size() == expected.size());
        for (std::size_t m = 0; m < got.size(); ++m) {
          REQUIRE(got[m].agent_i == expected[m].agent_i);
          REQUIRE(got[m].agent_j == expected[m].agent_j);
          REQUIRE(got[m].t_enter == expected[m].t_enter);
          REQUIRE(got[m].t_exit == expected[m].t_exit);
        }
      }
    }
  }
}
