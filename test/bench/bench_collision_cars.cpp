// What cars' checks cost: the shortest curve between two poses (OMPL's
// Dubins and Reeds-Shepp spaces), a car's body along each piece of it
// against the obstacles (CollisionWorld::arc_motion_clear), and two cars'
// schedules against each other (first_schedule_contact), on a 100 x 100 map
// with 50 point obstacles of radius 0.8 (CL-CBS's map_100by100_obst50) and
// CL-CBS's car (a box 2 wide, 2 ahead of and 1 behind the rear axle, turning
// radius 3) beside a disk of the car's covering radius.
//
//   build/bin/bench_collision_cars [pairs]
//
// Times are thread CPU time, the median of 5 repeats, per call.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "../support/bench_clock.hpp"
#include "../support/median.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/collision/shaped_motion.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/free_space/car_curve.hpp"

using namespace cecbs;

namespace {

Pose random_pose(Rng& rng) {
  const auto [x, y] = uniform_xy(rng, 5.0, 95.0, 5.0, 95.0);
  return {Vec2(x, y), uniform(rng, -std::numbers::pi, std::numbers::pi)};
}

template <class Work>
double median_us(int repeats, double calls, const Work& work) {
  std::vector<double> us;
  for (int r = 0; r < repeats; ++r) {
    const test::Stopwatch watch;
    work();
    us.push_back(1e3 * watch.cpu_ms() / calls);
  }
  return test::median(us);
}

}  // namespace

int main(int argc, char** argv) {
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 2000;
  Rng rng(1);
  Map map{Rect{Vec2(0, 0), Vec2(100, 100)}, {}};
  for (int k = 0; k < 50; ++k) {
    const auto [x, y] = uniform_xy(rng, 0.0, 100.0, 0.0, 100.0);
    map.obstacles.push_back(Obstacle::circle(Vec2(x, y), 0.8));
  }
  const CollisionWorld world(map);
  std::vector<std::pair<Pose, Pose>> poses;
  for (int k = 0; k < pairs; ++k) poses.emplace_back(random_pose(rng), random_pose(rng));
  const Body car = Body::polygon({Vec2(2, -1), Vec2(2, 1), Vec2(-1, 1), Vec2(-1, -1)});
  const Body disk = Body::disk(car.bounding_radius());

  std::printf("%-44s %12s\n", "call", "us per call");
  for (const bool reverse : {false, true}) {
    double sink = 0.0;
    const double us = median_us(5, pairs, [&] {
      for (const auto& [a, b] : poses) sink += shortest_car_curve(a, b, 3.0, reverse).length();
    });
    std::printf("%-44s %12.3f   (mean length %.2f)\n",
                reverse ? "shortest_car_curve, Reeds-Shepp" : "shortest_car_curve, Dubins", us,
                sink / (5.0 * pairs));
  }
  std::vector<Trajectory> schedules;
  std::size_t pieces = 0;
  for (const auto& [a, b] : poses) {
    schedules.push_back(car_trajectory(shortest_car_curve(a, b, 3.0, true), 1.0));
    pieces += schedules.back().size() - 1;
  }
  for (const Body* body : {&car, &disk}) {
    std::size_t clear = 0;
    const double us = median_us(5, static_cast<double>(pieces), [&] {
      for (const Trajectory& tr : schedules)
        for (std::size_t k = 0; k + 1 < tr.size(); ++k)
          clear += world.arc_motion_clear(*body, {tr[k].p, tr[k].theta}, {tr[k + 1].p, tr[k + 1].theta});
    });
    std::printf(
        "%-44s %12.3f   (%.0f %% of %zu pieces clear)\n",
        body == &car ? "arc_motion_clear, CL-CBS car, per piece" : "arc_motion_clear, disk, per piece", us,
        100.0 * static_cast<double>(clear) / (5.0 * static_cast<double>(pieces)), pieces);
  }
  for (const Body* body : {&car, &disk}) {
    std::size_t contacts = 0;
    const double us = median_us(5, pairs - 1.0, [&] {
      for (std::size_t k = 0; k + 1 < schedules.size(); ++k)
        contacts += first_schedule_contact(*body, schedules[k], *body, schedules[k + 1]).has_value();
    });
    std::printf("%-44s %12.3f   (%.0f %% in contact)\n",
                body == &car ? "first_schedule_contact, two cars" : "first_schedule_contact, two disks", us,
                100.0 * static_cast<double>(contacts) / (5.0 * (pairs - 1.0)));
  }
  return 0;
}
