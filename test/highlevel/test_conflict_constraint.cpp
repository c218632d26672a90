#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <vector>

#include "cecbs/collision/conflict.hpp"
#include "cecbs/core/random.hpp"

#include "conflict_constraint.hpp"

using namespace cecbs;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

Trajectory random_trajectory(Rng& rng, int points) {
  std::vector<Vec2> poly;
  for (int k = 0; k < points; ++k) poly.emplace_back(uniform(rng, 0, 60), uniform(rng, 0, 60));
  return Trajectory::from_polyline(poly, uniform(rng, 0.5, 3.0));
}

// Does agent i's timed motion enter the constraint's forbidden disk? (parked tail included)
bool violates(const Constraint& c, const Trajectory& traj) {
  for (std::size_t k = 0; k + 1 < traj.size(); ++k)
    if (constraint_overlap(c, traj[k].p, traj[k].t, traj[k + 1].p, traj[k + 1].t)) return true;
  return parked_violates(c, traj.back().p, traj.end_time());
}

}  // namespace

// The piece of a trajectory inside a window:
//
//   (0,0) t=0 ---- (10,0) t=10 ---- (10,10) t=20
//            [  window 5 .. 15  ]
//   piece:  (5,0) t=5, (10,0) t=10, (10,5) t=15
TEST_CASE("trajectory_piece: interior points plus interpolated ends", "[conflict_constraint]") {
  const Trajectory t = Trajectory::from_polyline({Vec2(0, 0), Vec2(10, 0), Vec2(10, 10)}, 1.0);
  const Trajectory piece = trajectory_piece(t, 5.0, 15.0);
  REQUIRE(piece.size() == 3);
  CHECK(piece[0].p == Vec2(5, 0));
  CHECK(piece[0].t == 5.0);
  CHECK(piece[1].p == Vec2(10, 0));
  CHECK(piece[2].p == Vec2(10, 5));
  CHECK(piece[2].t == 15.0);
  // Open to infinity: up to the last point.
  const Trajectory tail = trajectory_piece(t, 12.0, kInf);
  REQUIRE(tail.size() == 2);
  CHECK(tail.back().p == Vec2(10, 10));
  // Entirely after the arrival: the goal.
  const Trajectory parked = trajectory_piece(t, 30.0, 40.0);
  REQUIRE(parked.size() == 1);
  CHECK(parked[0].p == Vec2(10, 10));
  CHECK_THROWS_WITH(trajectory_piece(t, 3.0, 2.0), "trajectory_piece: bad window [3, 2]");
  CHECK_THROWS_WITH(trajectory_piece(Trajectory(), 0.0, 1.0), "trajectory_piece: empty trajectory");
}

TEST_CASE("trajectory_piece: the piece follows the trajectory over its window",
          "[conflict_constraint][property]") {
  Rng rng(3);
  for (int trial = 0; trial < 200; ++trial) {
    const Trajectory t = random_trajectory(rng, 2 + static_cast<int>(uniform_index(rng, 8)));
    const double a = uniform(rng, -5.0, t.end_time() + 5.0);
    const double b = a + uniform(rng, 0.0, t.end_time());
    const Trajectory piece = trajectory_piece(t, a, b);
    REQUIRE_FALSE(piece.check().has_value());
    for (int s = 0; s <= 20; ++s) {
      const double u = a + (b - a) * s / 20.0;
      INFO("trial " << trial << " t=" << u);
      CHECK((piece.position_at(u) - t.position_at(u)).norm() < 1e-9);
    }
  }
}

// The other agent j (radius 3, speed 1) runs left along the x axis and parks:
//
//   goal (20,0) <=================== (50,0) start
//        t=30        t=16   t=8       t=0
//                    [34]...[42]   <- its piece for the window [8, 16]
TEST_CASE("constraint_for: window, radius, open end when the other parks", "[conflict_constraint]") {
  const Trajectory j = Trajectory::from_polyline({Vec2(50, 0), Vec2(20, 0)}, 1.0);
  // Conflict well before j's arrival, margin 2: a closed window.
  Constraint c = constraint_for(0, 2.0, 1, 3.0, j, 10.0, 14.0, 2.0, AtGoal::Park);
  CHECK(c.agent == 0);
  CHECK(c.other == 1);
  CHECK(c.radius == 5.0);
  CHECK(c.t_from == 8.0);
  CHECK(c.t_to == 16.0);
  CHECK(c.path.front().p.isApprox(Vec2(42, 0)));
  CHECK(c.path.back().p.isApprox(Vec2(34, 0)));
  // The margin never reaches before t = 0.
  CHECK(constraint_for(0, 2.0, 1, 3.0, j, 1.0, 4.0, 2.0, AtGoal::Park).t_from == 0.0);
  // The widened window reaches j's arrival (t = 30): j stands at its goal for ever.
  c = constraint_for(0, 2.0, 1, 3.0, j, 27.0, 29.0, 2.0, AtGoal::Park);
  CHECK(std::isinf(c.t_to));
  CHECK(c.path.back().p == Vec2(20, 0));
  // With vanish the window ends when j leaves.
  c = constraint_for(0, 2.0, 1, 3.0, j, 27.0, 29.0, 2.0, AtGoal::Vanish);
  CHECK(c.t_to == 30.0);
  CHECK(c.path.back().p == Vec2(20, 0));
  CHECK_THROWS_WITH(constraint_for(0, 2.0, 1, 3.0, j, 5.0, 4.0, 0.0, AtGoal::Park),
                    "constraint_for: bad conflict interval [5, 4]");
  CHECK_THROWS_WITH(constraint_for(0, 2.0, 1, 3.0, j, 4.0, 5.0, -1.0, AtGoal::Park),
                    "constraint_for: unsafe margin must be >= 0 (got -1)");
}

TEST_CASE("constraint_for: both constraints of a conflict forbid the conflicting motions",
          "[conflict_constraint][property]") {
  Rng rng(17);
  int conflicts = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const Trajectory a = random_trajectory(rng, 4);
    const Trajectory b = random_trajectory(rng, 4);
    const double ra = uniform(rng, 0.5, 4.0);
    const double rb = uniform(rng, 0.5, 4.0);
    const AtGoal mode = trial % 2 ? AtGoal::Park : AtGoal::Vanish;
    const auto c = first_conflict(a, ra, b, rb, mode);
    if (!c) continue;
    ++conflicts;
    const double margin = uniform(rng, 0.0, 3.0);
    const Constraint on_a = constraint_for(0, ra, 1, rb, b, c->t_enter, c->t_exit, margin, mode);
    const Constraint on_b = constraint_for(1, rb, 0, ra, a, c->t_enter, c->t_exit, margin, mode);
    INFO("trial " << trial << " conflict [" << c->t_enter << ", " << c->t_exit << "]");
    // The plans that conflicted violate the new constraints, so neither child can keep them.
    CHECK(violates(on_a, a));
    CHECK(violates(on_b, b));
    CHECK(on_a.t_from <= c->t_enter);
    CHECK(on_a.t_to >= std::min(c->t_exit, mode == AtGoal::Vanish ? b.end_time() : kInf));
  }
  CHECK(conflicts > 100);
}

TEST_CASE("min_distance: exact closest approach, checked against dense sampling",
          "[conflict_constraint][property]") {
  Rng rng(23);
  for (int trial = 0; trial < 300; ++trial) {
    const Trajectory a = random_trajectory(rng, 2 + static_cast<int>(uniform_index(rng, 5)));
    const Trajectory b = random_trajectory(rng, 2 + static_cast<int>(uniform_index(rng, 5)));
    const double t0 = uniform(rng, 0.0, 40.0);
    const double t1 = t0 + uniform(rng, 0.0, 60.0);
    const double d = min_distance(a, b, t0, t1);
    double sampled = INFINITY;
    for (int k = 0; k <= 4000; ++k) {
      const double t = t0 + (t1 - t0) * k / 4000.0;
      sampled = std::min(sampled, (a.position_at(t) - b.position_at(t)).norm());
    }
    INFO("trial " << trial);
    CHECK(d <= sampled + 1e-9);
    CHECK(d >= sampled - 0.05);  // sampling can only miss the minimum by a little
  }
  const Trajectory a = Trajectory::from_polyline({Vec2(0, 0), Vec2(10, 0)}, 1.0);
  CHECK_THROWS_WITH(min_distance(a, a, 2.0, 1.0), "min_distance: bad window [2, 1]");
}

// Head-on in a corridor, both on the centre line y = 0, radii 5:
//
//   a0: (0,0) ---------->  (100,0)
//   a1: (100,0) <--------- (0,0)        they meet at x = 50, t = 50
//
// The relaxed constraint asks each to be (10 - 0) / 2 + slack away from its own
// old path over the window: side-stepping to y = -5.5 / +5.5 satisfies both.
TEST_CASE("relaxed_constraint_for: half the separation each, from the agent's own path",
          "[conflict_constraint]") {
  const Trajectory a0 = Trajectory::from_polyline({Vec2(0, 0), Vec2(100, 0)}, 1.0);
  const Trajectory a1 = Trajectory::from_polyline({Vec2(100, 0), Vec2(0, 0)}, 1.0);
  const auto c = first_conflict(a0, 5.0, a1, 5.0);
  REQUIRE(c);
  const Constraint on0 = relaxed_constraint_for(0, 5.0, a0, 1, 5.0, a1, c->t_enter, c->t_exit, 1.0);
  const Constraint on1 = relaxed_constraint_for(1, 5.0, a1, 0, 5.0, a0, c->t_enter, c->t_exit, 1.0);
  CHECK(on0.radius == Approx(5.0 + kRelaxSlack * 10.0));
  CHECK(on0.agent == 0);
  CHECK(on0.other == 1);
  CHECK(on0.t_from == Approx(c->t_enter - 1.0));
  CHECK(on0.t_to == Approx(c->t_exit + 1.0));
  // The old plans break them; plans that step aside by 6 keep them.
  CHECK(violates(on0, a0));
  CHECK(violates(on1, a1));
  const Trajectory s0 =
      Trajectory::from_polyline({Vec2(0, 0), Vec2(25, -6), Vec2(75, -6), Vec2(100, 0)}, 1.0);
  const Trajectory s1 = Trajectory::from_polyline({Vec2(100, 0), Vec2(75, 6), Vec2(25, 6), Vec2(0, 0)}, 1.0);
  CHECK_FALSE(violates(on0, s0));
  CHECK_FALSE(violates(on1, s1));
  CHECK_FALSE(first_conflict(s0, 5.0, s1, 5.0).has_value());
  // A window past the agent's own arrival stops there: its goal is never forbidden for ever.
  const Constraint late = relaxed_constraint_for(0, 5.0, a0, 1, 5.0, a1, 95.0, 120.0, 0.0);
  CHECK(late.t_to == 100.0);
  CHECK_THROWS_WITH(relaxed_constraint_for(0, 5.0, a0, 1, 5.0, a1, 3.0, 2.0, 0.0),
                    "relaxed_constraint_for: bad conflict interval [3, 2]");
}
