// Benchmark of the low level among obstacles of each shape: the same
// single-agent queries (no constraints) on one set of 100 random squares
// (540 x 540, sides in [10, 30]) and on the same obstacles as circles of the
// same area (radius side / sqrt(pi), same centre) and as regular hexagons of
// the same area. Bodies: a disk of radius 5 and a 10 x 5 box with a tangent
// heading. A map is used only when the agent's start and goal are clear in
// all three. Reports per (obstacles, body) the plans solved, the median wall
// and CPU time of LowLevelPlanner::plan, and the ratio of the medians to the
// squares' for the same body.
//
// Usage: bench_lowlevel_obstacle_shapes [maps=10] [seeds=3] [eta_max=5000]

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "../support/bench_clock.hpp"
#include "../support/low_level_bench_args.hpp"
#include "../support/median.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/core/scenario_check.hpp"
#include "cecbs/free_space/scenario_generator.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"

using namespace cecbs;
using test::median;

namespace {

enum class Shape { Square, Circle, Hexagon };

// The square's obstacle as `shape`, same centre and area.
Obstacle as_shape(const Rect& square, Shape shape) {
  const Vec2 c = 0.5 * (square.min + square.max);
  const double area = square.area();
  if (shape == Shape::Circle) return Obstacle::circle(c, std::sqrt(area / std::numbers::pi));
  if (shape == Shape::Hexagon) {
    // A regular hexagon of circumradius R has area 3 sqrt(3) / 2 R^2.
    const double r = std::sqrt(2.0 * area / (3.0 * std::sqrt(3.0)));
    std::vector<Vec2> v;
    for (int k = 0; k < 6; ++k)
      v.push_back(c + r * Vec2(std::cos(std::numbers::pi * k / 3), std::sin(std::numbers::pi * k / 3)));
    return Obstacle::polygon(v);
  }
  return square;
}

struct Cell {
  std::vector<double> wall_ms, cpu_ms;
  int solved = 0;
  int runs = 0;
};

}  // namespace

int main(int argc, char** argv) {
  const auto [maps, seeds, settings] = test::low_level_bench_args(argc, argv, 10, 3, 5000);
  const char* shape_names[] = {"squares", "circles", "hexagons"};
  const char* body_names[] = {"disk r=5", "box 10x5"};
  const Body bodies[] = {Body::disk(5.0), Body::box(10.0, 5.0)};
  Cell cells[3][2];
  int used = 0;
  for (int m = 0; used < maps && m < 20 * maps; ++m) {
    GeneratorSettings gen;
    gen.obstacles = 100;
    gen.obstacle_min = 10;
    gen.obstacle_max = 30;
    gen.agents = 1;
    gen.radius_min = gen.radius_max = 6.0;  // the box's covering radius is 5.6
    Rng map_rng(static_cast<std::uint64_t>(2000 + m));
    Scenario base = generate_scenario(gen, map_rng, [](const Map&, const Agent&) { return true; });
    // Squares: each generated box's side pair averaged, about the same centre.
    for (Obstacle& o : base.map.obstacles) {
      const Rect b = o.box();
      const double side = 0.5 * (b.width() + b.height());
      const Vec2 c = 0.5 * (b.min + b.max);
      o = Rect{c - Vec2(side / 2, side / 2), c + Vec2(side / 2, side / 2)};
    }
    Scenario variants[3] = {base, base, base};
    bool clear = true;
    for (int s = 0; s < 3; ++s) {
      for (std::size_t k = 0; k < base.map.obstacles.size(); ++k)
        variants[s].map.obstacles[k] = as_shape(base.map.obstacles[k].box(), static_cast<Shape>(s));
      clear = clear && find_scenario_problems(variants[s]).empty();
    }
    if (!clear) continue;
    ++used;
    for (int s = 0; s < 3; ++s) {
      const CollisionWorld world(variants[s].map);
      const LowLevelPlanner planner(world, settings, SmoothingSettings{});
      for (int b = 0; b < 2; ++b) {
        for (int seed = 1; seed <= seeds; ++seed) {
          Agent agent = variants[s].agents.front();
          agent.body = bodies[b];
          Rng rng(static_cast<std::uint64_t>(seed));
          const test::Stopwatch watch;
          const LowLevelResult res = planner.plan(agent, {}, rng, TerminationCondition());
          Cell& cell = cells[s][b];
          cell.cpu_ms.push_back(watch.cpu_ms());
          cell.wall_ms.push_back(watch.wall_ms());
          ++cell.runs;
          if (res.status == Status::Solved) ++cell.solved;
        }
      }
    }
  }
  std::printf("%d maps x %d seeds, 100 obstacles, eta_max %zu\n", used, seeds, settings.eta_max);
  std::printf("%-10s %-10s %8s %11s %11s %14s\n", "obstacles", "body", "solved", "median ms", "median cpu",
              "cpu / squares");
  for (int b = 0; b < 2; ++b)
    for (int s = 0; s < 3; ++s) {
      const Cell& c = cells[s][b];
      std::printf("%-10s %-10s %3d/%-4d %11.2f %11.2f %14.2f\n", shape_names[s], body_names[b], c.solved,
                  c.runs, median(c.wall_ms), median(c.cpu_ms), median(c.cpu_ms) / median(cells[0][b].cpu_ms));
    }
  return 0;
}
