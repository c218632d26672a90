// Benchmark of the guided low level on MovingAI maps (cell 1): random reachable
// start/goal pairs on free cell centres, each planned alone (no constraints,
// default LowLevelSettings, eta_max 5000, one seed per pair), for the radii
// sqrt(2)/4 (the CCBS radius) and 0.25. Reports per map and radius: the share
// found, the median and worst trajectory length / exact shortest path of the
// disk (shortest_disk_path), the median wall and CPU time per plan, and how many
// plans needed a budget growth (LowLevelStats::budget_growths > 0).
//
// A pair is drawn from the free cells through one Rng per map and kept when the
// exact shortest path for the larger radius is finite (then it is for the smaller
// radius too); the same pairs serve both radii. The pairs and the plans' seeds
// derive from the map's file name only.
//
// Usage: bench_lowlevel_guide [pairs=200] [map.map ...]
// Maps default to every .map in $CECBS_SHARED_DIR/movingai (or the compile-time
// CECBS_SHARED_DIR), in name order.

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "../support/bench_clock.hpp"
#include "../support/median.hpp"
#include "cecbs/collision/collision_world.hpp"
#include "cecbs/core/random.hpp"
#include "cecbs/formats/movingai.hpp"
#include "cecbs/free_space/disk_shortest_path.hpp"
#include "cecbs/lowlevel/low_level_planner.hpp"

using namespace cecbs;
using test::median;

namespace {

double max_of(const std::vector<double>& v) {
  return v.empty() ? std::nan("") : *std::max_element(v.begin(), v.end());
}

// FNV-1a of the map's file name, so a map's pairs and seeds do not depend on
// which other maps are listed.
std::uint64_t name_seed(const std::string& name) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : name) h = (h ^ c) * 1099511628211ull;
  return h;
}

std::vector<std::string> default_maps() {
  const char* env = std::getenv("CECBS_SHARED_DIR");
  const std::filesystem::path dir = std::filesystem::path(env ? env : CECBS_SHARED_DIR) / "movingai";
  std::vector<std::string> maps;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".map") maps.push_back(e.path().string());
  std::sort(maps.begin(), maps.end());
  return maps;
}

// `pairs` random pairs of distinct free cell centres whose shortest path for a
// disk of `radius` is finite; gives up after 100 x pairs draws.
std::vector<std::pair<Vec2, Vec2>> reachable_pairs(const GridMap& grid, const DiskShortestPaths& paths,
                                                   int pairs, Rng& rng) {
  std::vector<Vec2> free;
  for (int y = 0; y < grid.height; ++y)
    for (int x = 0; x < grid.width; ++x)
      if (!terrain_blocked(grid.terrain(x, y), false)) free.push_back(cell_centre(grid, 1.0, x, y));
  std::vector<std::pair<Vec2, Vec2>> out;
  for (int draw = 0; draw < 100 * pairs && static_cast<int>(out.size()) < pairs && free.size() > 1; ++draw) {
    const Vec2 s = free[uniform_index(rng, free.size())];
    const Vec2 g = free[uniform_index(rng, free.size())];
    if (s == g) continue;
    if (std::isfinite(paths.shortest_path(s, g).length)) out.emplace_back(s, g);
  }
  return out;
}

struct Row {
  int found = 0, tried = 0, grown = 0;
  std::vector<double> ratios, wall_ms, cpu_ms;
};

Row run_radius(const Map& map, const CollisionWorld& world, const std::vector<std::pair<Vec2, Vec2>>& pairs,
               double radius, std::uint64_t map_seed) {
  const DiskShortestPaths exact(map, radius);
  const LowLevelPlanner planner(world, LowLevelSettings{}, SmoothingSettings{});
  Row row;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    Agent agent;
    agent.name = "p" + std::to_string(k);
    agent.start = pairs[k].first;
    agent.goal = pairs[k].second;
    agent.body = Body::disk(radius);
    const double shortest = exact.shortest_path(agent.start, agent.goal).length;
    Rng rng(derive_seed(map_seed, k + 1));
    const test::Stopwatch watch;
    const LowLevelResult res = planner.plan(agent, {}, rng, TerminationCondition());
    row.cpu_ms.push_back(watch.cpu_ms());
    row.wall_ms.push_back(watch.wall_ms());
    ++row.tried;
    if (res.stats.budget_growths > 0) ++row.grown;
    if (res.status != Status::Solved) {
      std::printf("  not found: radius %.4f (%g, %g) -> (%g, %g), %s\n", radius, agent.start.x(),
                  agent.start.y(), agent.goal.x(), agent.goal.y(),
                  std::string(to_string(res.status)).c_str());
      continue;
    }
    ++row.found;
    row.ratios.push_back(res.length / shortest);
  }
  return row;
}

}  // namespace

int main(int argc, char** argv) {
  const int pairs = argc > 1 ? std::atoi(argv[1]) : 200;
  std::vector<std::string> maps(argv + std::min(argc, 2), argv + argc);
  if (maps.empty()) maps = default_maps();
  const double radii[] = {std::sqrt(2.0) / 4.0, 0.25};
  std::printf("%d pairs per map, default LowLevelSettings (eta_max %zu), cell 1, no constraints\n", pairs,
              LowLevelSettings{}.eta_max);
  std::printf("%-28s %7s %6s %7s %9s %9s %9s %9s %6s\n", "map", "radius", "pairs", "found%", "med ratio",
              "max ratio", "med wall", "med cpu", "grown");
  bool all_found = true;
  for (std::size_t m = 0; m < maps.size(); ++m) {
    const GridMap grid = load_movingai_map(maps[m]);
    GridImportSettings import;
    import.radius = radii[0];
    const Map map = grid_to_scenario(grid, import).map;
    const CollisionWorld world(map);
    const std::string name = std::filesystem::path(maps[m]).stem().string();
    const std::uint64_t map_seed = name_seed(name);
    Rng pair_rng(map_seed);
    const auto chosen = reachable_pairs(grid, DiskShortestPaths(map, radii[0]), pairs, pair_rng);
    for (double radius : radii) {
      const Row row = run_radius(map, world, chosen, radius, map_seed);
      all_found = all_found && row.found == row.tried;
      std::printf("%-28s %7.4f %6d %7.1f %9.5f %9.5f %9.2f %9.2f %6d\n", name.c_str(), radius, row.tried,
                  row.tried ? 100.0 * row.found / row.tried : 0.0, median(row.ratios), max_of(row.ratios),
                  median(row.wall_ms), median(row.cpu_ms), row.grown);
      std::fflush(stdout);
    }
  }
  return all_found ? 0 : 1;
}
