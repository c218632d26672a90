#include <catch2/catch.hpp>

#include <fcl/math/motion/interp_motion.h>
#include <fcl/narrowphase/continuous_collision.h>
#include <fcl/narrowphase/distance.h>

#include <cmath>

#include "cecbs/collision/collision_world.hpp"
#include "fcl_settings.hpp"  // private to collision/ (test include path)

using namespace cecbs;

TEST_CASE("the pinned requests are the documented ones", "[fcl_settings]") {
  CHECK(fcl_distance_request().gjk_solver_type == fcl::GST_INDEP);
  CHECK(fcl_distance_request().distance_tolerance == 1e-14);
  CHECK(fcl_collision_request().gjk_solver_type == fcl::GST_INDEP);
  CHECK(fcl_collision_request().gjk_tolerance == 1e-9);
  CHECK(fcl_continuous_collision_request().ccd_solver_type == fcl::CCDC_CONSERVATIVE_ADVANCEMENT);
  CHECK(fcl_continuous_collision_request().gjk_solver_type == fcl::GST_INDEP);
  CHECK(fcl_box_thickness(540.0) == Approx(5.4));
  CHECK(fcl_box_thickness(0.0) == 1.0);
  CHECK(fcl_box_thickness(std::nan("")) == 1.0);
}

// The swept disk's pose takes the capsule's local z axis onto the segment and
// is a proper rotation; its ends land on a and b.
TEST_CASE("fcl_swept_disk embeds the segment along the capsule axis", "[fcl_settings]") {
  const Vec2 a(3, 4);
  const Vec2 b(-5, 10);
  const FclSweptDisk swept = fcl_swept_disk(a, b, 2.0);
  REQUIRE_FALSE(swept.is_sphere);
  CHECK(swept.capsule.radius == 2.0);
  CHECK(swept.capsule.lz == Approx(10.0));
  const fcl::Matrix3d rotation = swept.pose.linear();
  CHECK((rotation.transpose() * rotation - fcl::Matrix3d::Identity()).norm() < 1e-15);
  CHECK(rotation.determinant() == Approx(1.0));
  const fcl::Vector3d end_b = swept.pose * fcl::Vector3d(0, 0, 5.0);
  const fcl::Vector3d end_a = swept.pose * fcl::Vector3d(0, 0, -5.0);
  CHECK((end_b - fcl::Vector3d(b.x(), b.y(), 0)).norm() < 1e-12);
  CHECK((end_a - fcl::Vector3d(a.x(), a.y(), 0)).norm() < 1e-12);
  const FclSweptDisk disk = fcl_swept_disk(a, a, 2.0);
  CHECK(disk.is_sphere);
  CHECK(&disk.geometry() == &disk.sphere);
}

// Why the continuous request is pinned: a disk (r = 0.2) crossing a thin wall
// (x in [-0.25, 0.25]) in one step of 20 units.
//          |#|
//   o - - -|#|- - - -> o
//  -10.05  |#|        10
// The first contact is at x = -0.45, t = 9.6 / 20.05. FCL's default request
// (CCDC_NAIVE, 10 samples) misses it; the pinned one finds it.
TEST_CASE("the pinned continuous request catches a fast body the default misses", "[fcl_settings]") {
  const fcl::Boxd wall(0.5, 10.0, 1.0);
  const fcl::Sphered disk(0.2);
  const fcl::Transform3d wall_pose = fcl::Transform3d::Identity();
  fcl::Transform3d from = fcl::Transform3d::Identity();
  fcl::Transform3d to = fcl::Transform3d::Identity();
  from.translation() = fcl::Vector3d(-10.05, 0, 0);
  to.translation() = fcl::Vector3d(10.0, 0, 0);

  fcl::ContinuousCollisionResultd pinned;
  fcl::continuousCollide(&disk, from, to, &wall, wall_pose, wall_pose, fcl_continuous_collision_request(),
                         pinned);
  REQUIRE(pinned.is_collide);
  CHECK(pinned.time_of_contact == Approx(9.6 / 20.05).margin(1e-3));

  fcl::ContinuousCollisionResultd naive;
  fcl::continuousCollide(&disk, from, to, &wall, wall_pose, wall_pose, fcl::ContinuousCollisionRequestd(),
                         naive);
  CHECK_FALSE(naive.is_collide);
}

TEST_CASE("the polygon prism meets z = 0 in the polygon and keeps 2D distances", "[fcl_settings]") {
  // A 4 x 2 box prism 1 from a unit box obstacle: FCL's distance is the 2D one.
  const std::shared_ptr<fcl::Convexd> prism = fcl_prism({{2, -1}, {2, 1}, {-2, 1}, {-2, -1}}, 0.5);
  const Rect r{{3, -0.5}, {4, 0.5}};
  const fcl::Boxd box = fcl_box(r, 0.5);
  fcl::DistanceResultd result;
  fcl::distance(prism.get(), fcl_pose(Vec2(0, 0), 0.0), &box, fcl_box_pose(r), fcl_distance_request(),
                result);
  CHECK(result.min_distance == Approx(1.0).margin(1e-9));
  CHECK(fcl_shaped_ccd_request().ccd_solver_type == fcl::CCDC_CONSERVATIVE_ADVANCEMENT);
  CHECK(fcl_shaped_ccd_request().ccd_motion_type == fcl::CCDM_LINEAR);
  CHECK(fcl_shaped_ccd_request().gjk_solver_type == fcl::GST_INDEP);
}

// Why turns reach FCL in pieces (kFclMaxTurnPerPiece): InterpMotion takes the
// relative rotation as an angle in [0, pi], so a turn of more than pi is the
// short way round, another motion. A triangle with a long tip (4 along body x)
// beside a wall at x = 3 turns clockwise from 1 rad to 1 - 4.283 rad, through
// heading 0 where the tip is in the wall; FCL turns it counter-clockwise by
// 2 rad instead, away from the wall, and reports no contact.
//      | wall
//   <--o-->|     tip sweeps through x = 4 at heading 0
TEST_CASE("FCL's linear motion takes a turn of more than pi the short way", "[fcl_settings]") {
  const std::vector<Vec2> triangle{{4, 0}, {-1, 1}, {-1, -1}};
  const std::shared_ptr<fcl::Convexd> prism = fcl_prism(triangle, 1.0);
  const Rect wall{{3, -10}, {10, 10}};
  const fcl::Boxd box = fcl_box(wall, 1.0);
  const fcl::Transform3d from = fcl_pose(Vec2(0, 0), 1.0);
  const fcl::Transform3d to = fcl_pose(Vec2(0, 0), 1.0 - 4.283);
  const fcl::InterpMotion<double> turn(from.linear(), from.translation(), to.linear(), to.translation(),
                                       fcl::Vector3d::Zero());
  const fcl::Transform3d wall_pose = fcl_box_pose(wall);
  const fcl::InterpMotion<double> still(wall_pose.linear(), wall_pose.translation(), wall_pose.linear(),
                                        wall_pose.translation(), fcl::Vector3d::Zero());
  fcl::ContinuousCollisionResultd result;
  fcl::continuousCollide(prism.get(), &turn, &box, &still, fcl_shaped_ccd_request(), result);
  CHECK_FALSE(result.is_collide);  // FCL: clear (it turned the other way)
  // cecbs's motion does sweep the wall, and both narrowphases say so.
  Map map;
  map.bounds = Rect{{-20, -20}, {20, 20}};
  map.obstacles = {wall};
  const Body body = Body::polygon(triangle);
  for (Narrowphase narrowphase : {Narrowphase::ClosedForm, Narrowphase::Fcl}) {
    const CollisionWorld world(map, {narrowphase, Broadphase::Auto});
    CHECK_FALSE(world.motion_clear(body, {{0, 0}, 1.0}, {{0, 0}, 1.0 - 4.283}));
    CHECK(world.motion_clear(body, {{0, 0}, 1.0}, {{0, 0}, 1.0 + 2.0}));
  }
}
