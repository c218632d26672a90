#include "fcl_settings.hpp"

#include <cmath>

namespace cecbs {

fcl::CollisionRequestd fcl_collision_request() {
  fcl::CollisionRequestd request;
  // Yes/no only: one contact ends the query, no contact details are needed.
  request.num_max_contacts = 1;
  request.enable_contact = false;
  // FCL's own solver (GST_INDEP): closed forms for sphere-box and
  // sphere-capsule; capsule-box runs its GJK, which declares contact when the
  // origin is within gjk_tolerance (absolute) of the Minkowski difference.
  // Measured against the exact answer (test_disk_box.cpp, maps of extent 4 to
  // 1600): with the default 1e-6 it reported "no collision" for capsules
  // penetrating a box by up to 1e-5 of the map's extent (the unsafe side); with
  // 1e-9 (and 1e-12) it errs only within 1e-9 of the extent of touching; below
  // that (1e-15) GJK breaks down again. Hence 1e-9. CollisionWorld answers
  // yes/no with the exact closed form and uses this only in its FCL variant.
  request.gjk_solver_type = fcl::GST_INDEP;
  request.gjk_tolerance = 1e-9;
  return request;
}

fcl::DistanceRequestd fcl_distance_request() {
  fcl::DistanceRequestd request;
  request.enable_nearest_points = false;
  request.enable_signed_distance = false;
  request.rel_err = 0.0;
  request.abs_err = 0.0;
  // Capsule-box distance is not closed form in FCL 0.7: it runs GJK, which
  // stops when the support points stop improving by `distance_tolerance`
  // (relative) or repeat within sqrt(distance_tolerance) (absolute), and each
  // early stop reports a distance LARGER than the truth, the unsafe side.
  // Measured here on the random capsule-box pairs of test_disk_box.cpp (maps of
  // extent 4, 540, 1600): libccd with the default 1e-6 is off by up to 1.2e-2,
  // 0.26 and 0.10; GST_INDEP with 1e-9 by up to 5e-6; GST_INDEP with 1e-14 by
  // < 1e-9 wherever the gap exceeds 1e-6 of the map's extent. Nearer contact
  // GJK overestimates by up to ~2e-9 of the extent whatever the tolerance
  // (1e-18 and 1e-24 did no better, 1e-30 far worse), which is why
  // CollisionWorld's default narrowphase is the exact closed form. 1e-14 costs
  // ~20% over 1e-9 (~1.6 us per pair), paid only by CollisionWorld's FCL variant.
  request.distance_tolerance = 1e-14;
  request.gjk_solver_type = fcl::GST_INDEP;
  return request;
}

fcl::ContinuousCollisionRequestd fcl_continuous_collision_request() {
  fcl::ContinuousCollisionRequestd request;
  // The defaults must not be used: CCDC_NAIVE tests num_max_iterations (10)
  // evenly spaced poses and misses a body that crosses a thin obstacle between
  // two of them; CCDC_RAY_SHOOTING is not implemented in FCL 0.7 (it prints a
  // warning and reports no collision). Conservative advancement never steps
  // past the first contact: each step is bounded by the current distance over
  // the motion bound.
  request.ccd_solver_type = fcl::CCDC_CONSERVATIVE_ADVANCEMENT;
  // Same solver as the distance queries (see above).
  request.gjk_solver_type = fcl::GST_INDEP;
  // cecbs bodies translate (straight segments at constant speed).
  request.ccd_motion_type = fcl::CCDM_TRANS;
  // For shape pairs FCL's conservative advancement stops with its own internal
  // time error of 1e-4 of the motion; the request's toc_err and iteration count
  // are used by the other solvers only. They are set to the same precision so
  // that a switch of solver keeps it.
  request.toc_err = 1e-4;
  request.num_max_iterations = 10000;
  return request;
}

fcl::ContinuousCollisionRequestd fcl_shaped_ccd_request() {
  fcl::ContinuousCollisionRequestd request;
  // Conservative advancement over InterpMotion (CCDM_LINEAR): position and
  // heading linear in time, the cecbs motion model, if each piece turns by
  // less than pi (kFclMaxTurnPerPiece) and the motion is built with an
  // explicit reference point (see fcl_shaped.cpp). CCDM_TRANS would ignore
  // the turn altogether.
  request.ccd_solver_type = fcl::CCDC_CONSERVATIVE_ADVANCEMENT;
  request.ccd_motion_type = fcl::CCDM_LINEAR;
  request.gjk_solver_type = fcl::GST_INDEP;
  // What FCL 0.7 does with this request (read in its source, measured in
  // test_fcl_settings.cpp and test_shaped_world.cpp), and why cecbs's own
  // advancement (shaped_motion.hpp) is the default:
  //  - shape-shape advancement stops at a hard-coded time step of 1e-4 of the
  //    motion (ShapeConservativeAdvancementTraversalNode::t_err) and reports
  //    contact there; toc_err and num_max_iterations are never read. Its
  //    clearance is therefore 1e-4 of the motion bound, not settable
  //    (measured: a 4 x 2 box turning past a wall 1e-5 away is "contact");
  //  - its GJK solver is default-constructed inside continuousCollide, so the
  //    tolerances pinned above for distance queries do not reach it, and the
  //    first check (already touching at the start?) runs with a default
  //    CollisionRequest, i.e. libccd whatever gjk_solver_type says;
  //  - InterpMotion(tf1, tf2) leaves its reference point uninitialized;
  //  - a turn of pi or more is taken the short way (test_fcl_settings.cpp
  //    shows a 3 pi / 2 turn reported clear where it sweeps a wall).
  // On 3000 random box motions per motion type and on grazing translations
  // and turns, the request as pinned here never reported clear where dense
  // sampling overlapped; but none of the tolerances behind that can be
  // pinned, so it stays the cross-check variant (Narrowphase::Fcl).
  request.toc_err = 1e-4;  // not read by shape-shape advancement (see above); FCL's own value, stated
  request.num_max_iterations = 10000;
  return request;
}

double fcl_box_thickness(double map_extent) {
  // Any positive thickness is exact in theory (closest points lie in z = 0),
  // but GJK's conditioning is not: its capsule-box error was about the same for
  // thicknesses from 1e-4 to 1e-1 of the map's extent and ~10x larger at the
  // full extent (test_disk_box.cpp distribution). 1/100 of the extent sits in
  // the good range at every map scale.
  if (!std::isfinite(map_extent) || map_extent <= 0.0) return 1.0;
  return 0.01 * map_extent;
}

fcl::Boxd fcl_box(const Rect& rect, double thickness) {
  return fcl::Boxd(rect.width(), rect.height(), thickness);
}

fcl::Transform3d fcl_box_pose(const Rect& rect) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  const Vec2 centre = 0.5 * (rect.min + rect.max);
  pose.translation() = fcl::Vector3d(centre.x(), centre.y(), 0.0);
  return pose;
}

namespace {

Vec2 bounding_centre(const Obstacle& obstacle) {
  const Rect box = obstacle.bounding_box();
  return 0.5 * (box.min + box.max);
}

}  // namespace

std::shared_ptr<fcl::CollisionGeometryd> fcl_obstacle(const Obstacle& obstacle, double thickness) {
  switch (obstacle.kind()) {
    case Obstacle::Kind::Box:
      return std::make_shared<fcl::Boxd>(fcl_box(obstacle.box(), thickness));
    case Obstacle::Kind::Circle:
      return std::make_shared<fcl::Cylinderd>(obstacle.radius(), thickness);
    case Obstacle::Kind::Polygon: {
      const Vec2 centre = bounding_centre(obstacle);
      std::vector<Vec2> local;
      for (const Vec2& v : obstacle.vertices()) local.push_back(v - centre);
      return fcl_prism(local, thickness);
    }
  }
  return nullptr;
}

fcl::Transform3d fcl_obstacle_pose(const Obstacle& obstacle) {
  if (obstacle.is_box()) return fcl_box_pose(obstacle.box());
  const Vec2 centre = obstacle.is_circle() ? obstacle.center() : bounding_centre(obstacle);
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.translation() = fcl::Vector3d(centre.x(), centre.y(), 0.0);
  return pose;
}

std::shared_ptr<fcl::Convexd> fcl_prism(const std::vector<Vec2>& vertices, double thickness) {
  const int n = static_cast<int>(vertices.size());
  auto points = std::make_shared<std::vector<fcl::Vector3d>>();
  for (const Vec2& v : vertices) points->emplace_back(v.x(), v.y(), -0.5 * thickness);
  for (const Vec2& v : vertices) points->emplace_back(v.x(), v.y(), 0.5 * thickness);
  // Faces as FCL encodes them: a vertex count, then the indices,
  // counter-clockwise seen from outside.
  auto faces = std::make_shared<std::vector<int>>();
  faces->push_back(n);
  for (int i = n - 1; i >= 0; --i) faces->push_back(i);  // bottom, normal -z
  faces->push_back(n);
  for (int i = 0; i < n; ++i) faces->push_back(n + i);  // top, normal +z
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    faces->insert(faces->end(), {4, i, j, n + j, n + i});
  }
  return std::make_shared<fcl::Convexd>(points, n + 2, faces);
}

fcl::Transform3d fcl_pose(const Vec2& p, double theta) {
  fcl::Transform3d pose = fcl::Transform3d::Identity();
  pose.linear() = fcl::AngleAxisd(theta, fcl::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = fcl::Vector3d(p.x(), p.y(), 0.0);
  return pose;
}

const fcl::CollisionGeometryd& FclSweptDisk::geometry() const {
  if (is_sphere) return sphere;
  return capsule;
}

fcl::CollisionGeometryd& FclSweptDisk::geometry() {
  if (is_sphere) return sphere;
  return capsule;
}

FclSweptDisk fcl_swept_disk(const Vec2& a, const Vec2& b, double r) {
  FclSweptDisk swept;
  const Vec2 d = b - a;
  const double length = d.norm();
  if (length == 0.0) {
    swept.is_sphere = true;
    swept.sphere = fcl::Sphered(r);
    swept.pose.translation() = fcl::Vector3d(a.x(), a.y(), 0.0);
    return swept;
  }
  swept.is_sphere = false;
  swept.capsule = fcl::Capsuled(r, length);
  const Vec2 mid = 0.5 * (a + b);
  swept.pose.translation() = fcl::Vector3d(mid.x(), mid.y(), 0.0);
  // Columns are the images of the local x, y, z axes: z -> (c, s, 0) along the
  // segment, x -> (-s, c, 0), y -> (0, 0, 1); x cross y = z, a proper rotation.
  const double c = d.x() / length;
  const double s = d.y() / length;
  fcl::Matrix3d rotation;
  rotation << -s, 0.0, c,  //
      c, 0.0, s,           //
      0.0, 1.0, 0.0;
  swept.pose.linear() = rotation;
  return swept;
}

}  // namespace cecbs
