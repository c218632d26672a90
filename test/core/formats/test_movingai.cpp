#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <queue>
#include <set>
#include <string>
#include <vector>

#include "cecbs/core/errors.hpp"
#include "cecbs/formats/movingai.hpp"
#include "cecbs/formats/scenario_io.hpp"

using namespace cecbs;

namespace {

const char* const kShippedMaps[] = {"empty-16-16",
                                    "empty-32-32",
                                    "random-32-32-10",
                                    "random-32-32-20",
                                    "room-32-32-4",
                                    "maze-32-32-2",
                                    "warehouse-10-20-10-2-1",
                                    "den312d",
                                    "den520d",
                                    "random-64-64-10",
                                    "ht_chantry"};

std::string shared_path(const std::string& name) {
  return std::string(CECBS_SHARED_DIR) + "/movingai/" + name;
}

std::string map_text(int w, int h, const std::string& rows) {
  return "type octile\nheight " + std::to_string(h) + "\nwidth " + std::to_string(w) + "\nmap\n" + rows;
}

// The message of the InputError that parsing `text` throws ("" if none).
std::string map_error(const std::string& text) {
  try {
    parse_movingai_map(text, "bad.map");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string scen_error(const std::string& text) {
  try {
    parse_movingai_scen(text, "bad.scen");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// 4-connected flood fill over free cells: an independent reachability for the
// random import (cell centres of 4-neighbours are joined by a free segment for
// any radius below half a cell).
std::vector<int> components(const GridMap& g) {
  std::vector<int> label(static_cast<std::size_t>(g.width * g.height), -1);
  int next = 0;
  for (int s = 0; s < g.width * g.height; ++s) {
    if (label[s] >= 0 || terrain_blocked(g.terrain(s % g.width, s / g.width), false)) continue;
    std::queue<int> q;
    q.push(s);
    label[s] = next;
    while (!q.empty()) {
      const int c = q.front();
      q.pop();
      const int x = c % g.width, y = c / g.width;
      const int nx[] = {x + 1, x - 1, x, x}, ny[] = {y, y, y + 1, y - 1};
      for (int k = 0; k < 4; ++k) {
        if (nx[k] < 0 || ny[k] < 0 || nx[k] >= g.width || ny[k] >= g.height) continue;
        const int n = ny[k] * g.width + nx[k];
        if (label[n] >= 0 || terrain_blocked(g.terrain(nx[k], ny[k]), false)) continue;
        label[n] = next;
        q.push(n);
      }
    }
    ++next;
  }
  return label;
}

// Cell of a centre in the file frame (inverse of cell_centre).
std::pair<int, int> cell_of(const GridMap& g, double cell, const Vec2& p) {
  return {static_cast<int>(std::floor(p.x() / cell)),
          g.height - 1 - static_cast<int>(std::floor(p.y() / cell))};
}

}  // namespace

TEST_CASE("every shipped map parses and its block cover is exact", "[movingai]") {
  for (const char* name : kShippedMaps) {
    INFO(name);
    const GridMap g = load_movingai_map(shared_path(std::string(name) + ".map"));
    REQUIRE(static_cast<int>(g.rows.size()) == g.height);
    const std::vector<CellBlock> blocks = cover_blocked_cells(g, false);
    // Cell by cell: every blocked cell in exactly one block, no free cell in any.
    std::vector<int> covered(static_cast<std::size_t>(g.width * g.height), 0);
    for (const CellBlock& b : blocks) {
      REQUIRE(0 <= b.x0);
      REQUIRE(b.x0 < b.x1);
      REQUIRE(b.x1 <= g.width);
      REQUIRE(0 <= b.y0);
      REQUIRE(b.y0 < b.y1);
      REQUIRE(b.y1 <= g.height);
      for (int y = b.y0; y < b.y1; ++y)
        for (int x = b.x0; x < b.x1; ++x) ++covered[static_cast<std::size_t>(y * g.width + x)];
    }
    int blocked = 0;
    for (int y = 0; y < g.height; ++y)
      for (int x = 0; x < g.width; ++x) {
        const bool is_blocked = terrain_blocked(g.terrain(x, y), false);
        blocked += is_blocked;
        REQUIRE(covered[static_cast<std::size_t>(y * g.width + x)] == (is_blocked ? 1 : 0));
      }
    if (blocked == 0) CHECK(blocks.empty());
  }
}

TEST_CASE("den520d is 256 x 257 and merges into fewer than 1000 rectangles", "[movingai]") {
  const GridMap g = load_movingai_map(shared_path("den520d.map"));
  CHECK(g.width == 256);
  CHECK(g.height == 257);
  const Scenario s = grid_to_scenario(g, {});
  CHECK(s.map.obstacles.size() < 1000);
  CHECK(s.map.bounds.max == Vec2(256, 257));
  // Ten random agents on it pass the scenario checks.
  const std::vector<int> label = components(g);
  auto cell_label = [&](const Vec2& p) {
    const auto [x, y] = cell_of(g, 1.0, p);
    return label[static_cast<std::size_t>(y * g.width + x)];
  };
  GridImportSettings settings;
  settings.agents = 10;
  Rng rng(3);
  const Scenario agents = import_movingai_random(g, settings, rng);
  CHECK(agents.agents.size() == 10);
  CHECK(find_scenario_problems(agents).empty());
  for (const Agent& a : agents.agents) CHECK(cell_label(a.start) == cell_label(a.goal));
}

TEST_CASE("cell (x, y) of the file is the square [x, x+1] x [H-1-y, H-y] times the cell", "[movingai]") {
  // 3 x 2 map, cell 2:      y (continuous)
  //   row 0:  @ . .         4 +--+--+--+
  //   row 1:  . . T           |@@|  |  |
  //                         2 +--+--+--+
  //                           |  |  |TT|
  //                         0 +--+--+--+  x
  //                           0  2  4  6
  const GridMap g = parse_movingai_map(map_text(3, 2, "@..\n..T\n"), "tiny.map");
  GridImportSettings s;
  s.cell = 2.0;
  const Scenario sc = grid_to_scenario(g, s);
  CHECK(sc.map.bounds.min == Vec2(0, 0));
  CHECK(sc.map.bounds.max == Vec2(6, 4));
  REQUIRE(sc.map.obstacles.size() == 2);
  CHECK(sc.map.obstacles[0].box().min == Vec2(0, 2));
  CHECK(sc.map.obstacles[0].box().max == Vec2(2, 4));
  CHECK(sc.map.obstacles[1].box().min == Vec2(4, 0));
  CHECK(sc.map.obstacles[1].box().max == Vec2(6, 2));
  CHECK(cell_centre(g, 2.0, 1, 0) == Vec2(3, 3));
  CHECK(cell_centre(g, 2.0, 0, 1) == Vec2(1, 1));
  CHECK(s.agent_radius() == Approx(std::sqrt(2.0) / 2.0));
}

TEST_CASE("identical runs in consecutive rows merge into one block", "[movingai]") {
  //   row 0:  @ @ .        -> one block x 0..2, y 0..3
  //   row 1:  @ @ .           (the runs are identical)
  //   row 2:  @ @ @        -> and a block for the longer run of row 2
  const GridMap g = parse_movingai_map(map_text(3, 3, "@@.\n@@.\n@@@\n"), "m.map");
  const std::vector<CellBlock> b = cover_blocked_cells(g, false);
  REQUIRE(b.size() == 2);
  CHECK((b[0].x0 == 0 && b[0].x1 == 2 && b[0].y0 == 0 && b[0].y1 == 2));
  CHECK((b[1].x0 == 0 && b[1].x1 == 3 && b[1].y0 == 2 && b[1].y1 == 3));
}

TEST_CASE("swamp and water are blocked unless they are declared passable", "[movingai]") {
  const GridMap g = parse_movingai_map(map_text(4, 1, "S.WG\n"), "sw.map");
  CHECK(cover_blocked_cells(g, false).size() == 2);
  CHECK(cover_blocked_cells(g, true).empty());
  CHECK_THROWS_WITH(terrain_blocked('x', false),
                    "unknown terrain character 'x' (MovingAI maps use . G @ O T S W)");
}

TEST_CASE("a .scen file gives its first N entries as agents at the cell centres", "[movingai]") {
  const GridMap g = load_movingai_map(shared_path("random-32-32-10.map"));
  const ScenFile scen = load_movingai_scen(shared_path("random-32-32-10-random-1.scen"));
  REQUIRE(scen.entries.size() > 10);
  CHECK(scen.entries[0].start_x == 11);
  CHECK(scen.entries[0].start_y == 6);
  CHECK(scen.entries[0].goal_x == 7);
  CHECK(scen.entries[0].goal_y == 18);
  CHECK(scen.entries[0].optimal_length == Approx(13.65685425));
  GridImportSettings s;
  s.agents = 10;
  const Scenario sc = import_movingai_scen(g, scen, s);
  REQUIRE(sc.agents.size() == 10);
  CHECK(find_scenario_problems(sc).empty());
  for (std::size_t i = 0; i < sc.agents.size(); ++i) {
    const ScenEntry& e = scen.entries[i];
    CHECK(sc.agents[i].name == std::string(1, 'a').append(std::to_string(i)));
    CHECK(sc.agents[i].start == cell_centre(g, 1.0, e.start_x, e.start_y));
    CHECK(sc.agents[i].goal == cell_centre(g, 1.0, e.goal_x, e.goal_y));
    CHECK(sc.agents[i].radius() == Approx(std::sqrt(2.0) / 4.0));
    // The picked cells are free in the file and lie outside every obstacle.
    CHECK_FALSE(terrain_blocked(g.terrain(e.start_x, e.start_y), false));
    for (const Rect& o : bounding_boxes(sc.map.obstacles)) CHECK_FALSE(o.contains(sc.agents[i].start));
  }
}

TEST_CASE("random agents sit on distinct free cells, pass the checks and the reachability test",
          "[movingai]") {
  const GridMap g = load_movingai_map(shared_path("room-32-32-4.map"));
  const std::vector<int> label = components(g);
  const auto same_component = [&](const Agent& a) {
    const auto [sx, sy] = cell_of(g, 2.0, a.start);
    const auto [gx, gy] = cell_of(g, 2.0, a.goal);
    return label[static_cast<std::size_t>(sy * g.width + sx)] ==
           label[static_cast<std::size_t>(gy * g.width + gx)];
  };
  GridImportSettings s;
  s.cell = 2.0;
  s.agents = 40;
  Rng rng(7);
  const Scenario sc = import_movingai_random(g, s, rng);
  REQUIRE(sc.agents.size() == 40);
  CHECK(find_scenario_problems(sc).empty());
  std::set<std::pair<int, int>> starts, goals;
  for (const Agent& a : sc.agents) {
    const auto cs = cell_of(g, 2.0, a.start);
    const auto cg = cell_of(g, 2.0, a.goal);
    CHECK(a.start == cell_centre(g, 2.0, cs.first, cs.second));
    CHECK_FALSE(terrain_blocked(g.terrain(cs.first, cs.second), false));
    CHECK_FALSE(terrain_blocked(g.terrain(cg.first, cg.second), false));
    CHECK(cs != cg);
    CHECK(same_component(a));
    starts.insert(cs);
    goals.insert(cg);
  }
  CHECK(starts.size() == 40);
  CHECK(goals.size() == 40);
  // Same seed, same agents; another seed, other agents.
  Rng again(7), other(8);
  CHECK(scenario_to_yaml(import_movingai_random(g, s, again)) == scenario_to_yaml(sc));
  CHECK(scenario_to_yaml(import_movingai_random(g, s, other)) != scenario_to_yaml(sc));
}

TEST_CASE("the free components are the 4-connected ones, as the reference labelling", "[movingai]") {
  // row 0:  . @ .     (0,0) and (1,1) touch only at a corner: two components,
  // row 1:  @ . .     and (2,0)-(2,1)-(1,1) is one.
  const GridMap tiny = parse_movingai_map(map_text(3, 2, ".@.\n@..\n"), "corner.map");
  CHECK(free_cell_components(tiny, false) == std::vector<int>{0, -1, 1, -1, 1, 1});
  for (const char* name : kShippedMaps) {
    INFO(name);
    const GridMap g = load_movingai_map(shared_path(std::string(name) + ".map"));
    CHECK(free_cell_components(g, false) == components(g));
  }
}

TEST_CASE("random import gives up with a clear error when no pair is reachable", "[movingai]") {
  // Two free cells, split by a blocked one: no goal is ever reachable.
  const GridMap split = parse_movingai_map(map_text(3, 1, ".@.\n"), "split.map");
  GridImportSettings s;
  s.agents = 1;
  s.max_attempts = 5;
  Rng rng(1);
  CHECK_THROWS_WITH(import_movingai_random(split, s, rng),
                    "import: agent a0: no reachable pair of free cells in 5 attempts; the map's free space "
                    "may be split into "
                    "small pieces");
  const GridMap g = parse_movingai_map(map_text(3, 1, "...\n"), "line.map");
  s.agents = 4;
  CHECK_THROWS_WITH(import_movingai_random(g, s, rng),
                    "import: 4 agents need at least 4 free cells, line.map has 3");
}

TEST_CASE("bad maps are errors naming file, line and what is wrong", "[movingai][errors]") {
  CHECK(map_error("type tile\nheight 1\nwidth 1\nmap\n.\n") ==
        "bad.map:1: type: unsupported map type 'tile' (expected 'octile')");
  CHECK(map_error("octile\nheight 1\nwidth 1\nmap\n.\n") ==
        "bad.map:1: type: expected 'type octile', got 'octile'");
  CHECK(map_error("type octile\nheight x\nwidth 1\nmap\n.\n") ==
        "bad.map:2: height: expected 'height <positive integer>', got 'height x'");
  CHECK(map_error("type octile\nheight 1\nwidth 0\nmap\n.\n") ==
        "bad.map:3: width: expected 'width <positive integer>', got 'width 0'");
  CHECK(map_error("type octile\nheight 1\nwidth 1\nmaps\n.\n") ==
        "bad.map:4: map: expected 'map', got 'maps'");
  CHECK(map_error("type octile\nheight 1\n") ==
        "bad.map:3: header: the header needs 4 lines (type, height, width, map)");
  CHECK(map_error(map_text(3, 2, "...\n..\n")) ==
        "bad.map:6: row y=1: the row has 2 characters, the header says width 3");
  CHECK(map_error(map_text(3, 3, "...\n...\n\n")) ==
        "bad.map:7: map: the map has 2 rows, the header says height 3");
  CHECK(map_error(map_text(3, 1, "...\n...\n")) == "bad.map:6: map: more rows than the header's height 1");
  CHECK(map_error(map_text(3, 2, "...\n.x.\n")) ==
        "bad.map:6:2: row y=1: unknown terrain character 'x' (MovingAI maps use . G @ O T S W)");
  // Width before height is accepted, and carriage returns are ignored.
  const GridMap g = parse_movingai_map("type octile\r\nwidth 2\r\nheight 1\r\nmap\r\n.@\r\n", "crlf.map");
  CHECK(g.width == 2);
  CHECK(g.height == 1);
  CHECK(g.rows[0] == ".@");
  try {
    load_movingai_map(shared_path("no-such.map"));
    FAIL("no error");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()).find("no-such.map") != std::string::npos);
  }
}

TEST_CASE("bad .scen files and entries are errors naming file and line", "[movingai][errors]") {
  CHECK(scen_error("versio 1\n") ==
        "bad.scen:1: version: expected 'version <number>' on the first line, got 'versio 1'");
  CHECK(scen_error("version 1\n0\tm.map\t3\t1\t0\t0\t2\n") ==
        "bad.scen:2: entry: expected 9 fields (bucket, map, width, height, start_x, start_y, goal_x, goal_y, "
        "optimal length), got 7");
  CHECK(scen_error("version 1\n0\tm.map\t3\t1\t0\t-1\t2\t0\t2\n") ==
        "bad.scen:2: start_y: expected a non-negative integer, got '-1'");
  CHECK(scen_error("version 1\n\n0\tm.map\t3\t1\t0\t0\t2\t0\tfar\n") ==
        "bad.scen:3: optimal_length: expected a finite number >= 0, got 'far'");
  // Entries that do not fit the map:   row 0:  . @ .
  const GridMap g = parse_movingai_map(map_text(3, 1, ".@.\n"), "m.map");
  auto import_error = [&](const std::string& entries, int agents) -> std::string {
    GridImportSettings s;
    s.agents = agents;
    try {
      import_movingai_scen(g, parse_movingai_scen("version 1\n" + entries, "bad.scen"), s);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  };
  CHECK(import_error("0\tm.map\t4\t1\t0\t0\t2\t0\t2\n", 1) ==
        "bad.scen:2: entry: the entry is for a 4 x 1 map, m.map is 3 x 1");
  // An entry names its map: another map is refused, even where its cells would fit.
  CHECK(
      import_error("0\tother.map\t3\t1\t0\t0\t2\t0\t2\n", 1) ==
      "bad.scen:2: entry: the entry is for the map 'other.map' (3 x 1), not 'm.map': give the .scen file of "
      "that map");
  CHECK(import_error("0\tmaps/m.map\t3\t1\t0\t0\t2\t0\t2\n", 1).empty());  // folders do not count
  CHECK(import_error("0\tm.map\t3\t1\t1\t0\t2\t0\t1\n", 1) ==
        "bad.scen:2: start: cell (1, 0) is blocked ('@')");
  CHECK(import_error("0\tm.map\t3\t1\t0\t0\t0\t3\t2\n", 1) ==
        "bad.scen:2: goal: cell (0, 3) is outside the 3 x 1 map");
  CHECK(import_error("0\tm.map\t3\t1\t0\t0\t2\t0\t2\n", 2) ==
        "bad.scen: agents: the scenario file has 1 entries, 2 agents were asked for");
  const std::string twice = "0\tm.map\t3\t1\t0\t0\t2\t0\t2\n0\tm.map\t3\t1\t0\t0\t2\t0\t2\n";
  CHECK(import_error(twice, 2).rfind("bad.scen:3: agents[1].start: body (r=", 0) == 0);
  CHECK(import_error(twice, 1).empty());
}

TEST_CASE("import settings reject nonsense with the value named", "[movingai][errors]") {
  GridImportSettings s;
  s.cell = 0.0;
  CHECK_THROWS_WITH(s.validate(), "import: cell must be finite and > 0 (got 0)");
  s = {};
  s.radius = 0.5;
  CHECK_THROWS_WITH(
      s.validate(),
      "import: radius must be below half the cell 0.5 (a body at a cell centre would touch the next "
      "cell) (got 0.5)");
  s = {};
  s.speed = -1.0;
  CHECK_THROWS_WITH(s.validate(), "import: speed must be finite and > 0 (got -1)");
}
