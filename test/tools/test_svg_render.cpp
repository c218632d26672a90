#include <tinyxml2.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/tools/svg_render.hpp"
#include "label_placer.hpp"
#include "picture_marks.hpp"

using namespace cecbs;
using namespace cecbs::tools;

// The setting (world units, y up), bounds [0,100] x [0,60], radius 4, speed 1:
//
//  60 +--------------------------------------------------+
//     |  a0 S ==================================> G       |  y = 50
//     |                                                  |
//     |            [obs 0]            [obs 1]            |  y in [25, 35]
//     |                                                  |
//     |  a1 S ==============v===================> G       |  y = 10 (dips to 5 at x = 50)
//   0 +--------------------------------------------------+
//     0                                                 100
//
// The swap plan instead sends a0 from (10,30) to (90,30) and a1 back along the
// same line: they meet head on, centres 8 apart at t = 36, a0 at (46,30), a1 at (54,30).
namespace {

Scenario two_lanes(const std::string& name0 = "a0", const std::string& name1 = "a1") {
  Scenario sc;
  sc.map.bounds = {{0, 0}, {100, 60}};
  sc.map.obstacles = {{{30, 25}, {40, 35}}, {{60, 25}, {70, 35}}};
  sc.agents.push_back({name0, {10, 50}, {90, 50}, Body::disk(4), 1.0});
  sc.agents.push_back({name1, {10, 10}, {90, 10}, Body::disk(4), 1.0});
  return sc;
}

Solution lanes_plan(const Scenario& sc) {
  Solution sol;
  sol.status = Status::Solved;
  sol.agents.push_back({sc.agents[0].name, Trajectory::from_polyline({{10, 50}, {90, 50}}, 1.0), {}, {}});
  sol.agents.push_back({sc.agents[1].name,
                        Trajectory::from_polyline({{10, 10}, {50, 5}, {90, 10}}, 1.0),
                        {},
                        {{10, 10}, {90, 10}}});
  sol.update_costs();
  return sol;
}

Scenario swap_scenario() {
  Scenario sc = two_lanes();
  sc.map.obstacles.clear();
  sc.agents[0].start = {10, 30};
  sc.agents[0].goal = {90, 30};
  sc.agents[1].start = {90, 30};
  sc.agents[1].goal = {10, 30};
  return sc;
}

Solution swap_plan() {
  Solution sol;
  sol.status = Status::Solved;
  sol.agents.push_back({"a0", Trajectory::from_polyline({{10, 30}, {90, 30}}, 1.0), {}, {}});
  sol.agents.push_back({"a1", Trajectory::from_polyline({{90, 30}, {10, 30}}, 1.0), {}, {}});
  sol.update_costs();
  return sol;
}

void collect(const tinyxml2::XMLElement* e, const char* tag, const char* cls,
             std::vector<const tinyxml2::XMLElement*>& out) {
  for (; e; e = e->NextSiblingElement()) {
    const char* c = e->Attribute("class");
    if (std::string(e->Name()) == tag && (!cls || (c && std::string(c) == cls))) out.push_back(e);
    collect(e->FirstChildElement(), tag, cls, out);
  }
}

// Parses the picture (failing the test if it is not well-formed XML) and
// gives the elements with a tag and, if cls is set, that class.
struct Parsed {
  tinyxml2::XMLDocument doc;
  explicit Parsed(const std::string& xml) {
    INFO(xml.substr(0, 2000));
    REQUIRE(doc.Parse(xml.c_str(), xml.size()) == tinyxml2::XML_SUCCESS);
  }
  std::vector<const tinyxml2::XMLElement*> all(const char* tag, const char* cls = nullptr) const {
    std::vector<const tinyxml2::XMLElement*> out;
    collect(doc.RootElement(), tag, cls, out);
    return out;
  }
  std::string text_of(const char* cls) const {
    const auto found = all("text", cls);
    return found.empty() || !found.front()->GetText() ? std::string() : found.front()->GetText();
  }
};

std::set<std::string> agents_of(const std::vector<const tinyxml2::XMLElement*>& elements) {
  std::set<std::string> names;
  for (const auto* e : elements)
    if (const char* a = e->Attribute("data-agent")) names.insert(a);
  return names;
}

Vec2 centre(const tinyxml2::XMLElement* c) {
  return {c->DoubleAttribute("cx"), c->DoubleAttribute("cy")};
}

}  // namespace

TEST_CASE("svg of a scenario alone: bounds, obstacles, every agent's start and goal", "[svg]") {
  const Scenario sc = two_lanes();
  const std::string svg = render_svg(sc, nullptr, RenderOptions{});
  const Parsed p(svg);
  CHECK(std::string(p.doc.RootElement()->Name()) == "svg");
  CHECK(p.all("rect", "bounds").size() == 1);
  CHECK(p.all("rect", "obstacle").size() == sc.map.obstacles.size());
  // Each end: the body outlined, and a marker that is neither a body nor the other end's.
  CHECK(p.all("circle", "start-body").size() == sc.agents.size());
  CHECK(p.all("circle", "goal-body").size() == sc.agents.size());
  CHECK(p.all("rect", "start-marker").size() == sc.agents.size());
  CHECK(p.all("path", "goal-marker").size() == sc.agents.size());
  CHECK(agents_of(p.all("rect", "start-marker")) == std::set<std::string>{"a0", "a1"});
  CHECK(agents_of(p.all("path", "goal-marker")) == std::set<std::string>{"a0", "a1"});
  std::set<std::string> labels;
  for (const auto* t : p.all("text", "label")) labels.insert(t->GetText());
  CHECK(labels == std::set<std::string>{"a0", "a1"});
  std::set<std::string> goal_labels;
  for (const auto* t : p.all("text", "goal-label")) goal_labels.insert(t->GetText());
  CHECK(goal_labels == labels);
  CHECK(p.all("polyline", "path").empty());
  for (const auto* t : p.all("text", "legend-text"))
    CHECK(std::string(t->GetText()) != "path (colour per agent)");
  CHECK(p.all("g", "conflict").empty());
  CHECK(p.text_of("status") == "scenario only (no solution)");
  CHECK(render_svg(sc, nullptr, RenderOptions{}) == svg);  // deterministic
}

TEST_CASE("svg draws circles and polygons as they are, at the picture's scale", "[svg]") {
  Scenario sc = two_lanes();
  sc.map.obstacles = {Obstacle(Vec2(10, 10), Vec2(20, 20)), Obstacle::circle(Vec2(50, 50), 8),
                      Obstacle::polygon({{70, 10}, {90, 10}, {80, 30}})};
  RenderOptions opt;
  const Parsed p(render_svg(sc, nullptr, opt));
  REQUIRE(p.all("rect", "obstacle").size() == 1);
  const auto circles = p.all("circle", "obstacle");
  REQUIRE(circles.size() == 1);
  const auto polygons = p.all("polygon", "obstacle");
  REQUIRE(polygons.size() == 1);
  // The circle's radius in pixels is its radius times the scale of the box's width.
  const auto* box = p.all("rect", "obstacle").front();
  const double scale = box->DoubleAttribute("width") / 10.0;
  CHECK(circles.front()->DoubleAttribute("r") == Approx(8 * scale).margin(0.01));
  // Three vertices, the apex above the base (y up: smaller pixel y).
  std::istringstream points(polygons.front()->Attribute("points"));
  std::vector<Vec2> v;
  for (std::string xy; points >> xy;) v.emplace_back(std::stod(xy), std::stod(xy.substr(xy.find(',') + 1)));
  REQUIRE(v.size() == 3);
  CHECK(v[2].y() < v[0].y());
  CHECK(v[1].x() - v[0].x() == Approx(20 * scale).margin(0.02));
}

TEST_CASE("svg geometry: one scale, y axis up, bodies drawn at their radius", "[svg]") {
  const Scenario sc = two_lanes();
  RenderOptions opt;
  opt.scale_px = 500;
  const PixelFrame f = pixel_frame(sc, opt);
  CHECK(f.scale == Approx(5.0));  // the longer side (100) spans 500 px
  const Parsed p(render_svg(sc, nullptr, opt));
  const auto starts = p.all("circle", "start-body");
  REQUIRE(starts.size() == 2);
  // a0 starts above a1 in the world, so higher on the page: smaller y in pixels.
  CHECK(centre(starts[0]).y() < centre(starts[1]).y());
  for (std::size_t k = 0; k < 2; ++k) {
    CHECK((centre(starts[k]) - f.to_px(sc.agents[k].start)).norm() < 0.01);
    CHECK(starts[k]->DoubleAttribute("r") == Approx(4.0 * 5.0).margin(0.01));
  }
  // Obstacle 0 spans x in [30,40], y in [25,35]: its top edge (y = 35) is at the top in pixels.
  const auto obstacles = p.all("rect", "obstacle");
  REQUIRE(obstacles.size() == 2);
  CHECK(obstacles[0]->DoubleAttribute("y") == Approx(f.to_px({30, 35}).y()).margin(0.01));
  CHECK(obstacles[0]->DoubleAttribute("width") == Approx(50.0).margin(0.01));
  // Every mark is inside the picture.
  for (const auto* c : p.all("circle"))
    CHECK((c->DoubleAttribute("cx") >= 0 && c->DoubleAttribute("cx") <= f.width &&
           c->DoubleAttribute("cy") >= 0 && c->DoubleAttribute("cy") <= f.height));
}

TEST_CASE("svg of a valid plan: a path per agent, status and costs, no conflict", "[svg]") {
  const Scenario sc = two_lanes();
  const Solution sol = lanes_plan(sc);
  const Parsed p(render_svg(sc, &sol, RenderOptions{}));
  const auto paths = p.all("polyline", "path");
  REQUIRE(paths.size() == 2);
  CHECK(agents_of(paths) == std::set<std::string>{"a0", "a1"});
  CHECK(std::string(paths[0]->Attribute("stroke")) != paths[1]->Attribute("stroke"));
  // The path is the schedule: one pixel point per timed point.
  std::istringstream pts(paths[1]->Attribute("points"));
  std::string token;
  std::size_t count = 0;
  while (pts >> token) ++count;
  CHECK(count == sol.agents[1].trajectory.size());
  CHECK(p.all("g", "conflict").empty());
  CHECK(p.all("polyline", "raw-path").empty());  // not asked for
  const std::string status = p.text_of("status");
  CHECK(status.find("status: solved") != std::string::npos);
  CHECK(status.find("sum of costs " + format_fixed(sol.sum_of_costs.value(), 2)) != std::string::npos);
  CHECK(status.find("plan valid") != std::string::npos);
}

TEST_CASE("svg marks the first conflict of an overlapping plan", "[svg]") {
  const Scenario sc = swap_scenario();
  const Solution sol = swap_plan();
  RenderOptions opt;
  const PixelFrame f = pixel_frame(sc, opt);
  const Parsed p(render_svg(sc, &sol, opt));
  REQUIRE(p.all("g", "conflict").size() == 1);
  const auto bodies = p.all("circle", "conflict-body");
  REQUIRE(bodies.size() == 2);
  // Head on at speed 1 each: centres 8 (= 4 + 4) apart at t = 36.
  CHECK((centre(bodies[0]) - f.to_px({46, 30})).norm() < 0.01);
  CHECK((centre(bodies[1]) - f.to_px({54, 30})).norm() < 0.01);
  CHECK(p.text_of("conflict-label") == "conflict a0 \xc3\x97 a1 at t=36.00");
  CHECK(p.text_of("status").find("plan INVALID") != std::string::npos);
  // The legend explains the red mark only when there is one.
  std::string legend;
  for (const auto* t : p.all("text", "legend-text")) legend += std::string(t->GetText()) + ";";
  CHECK(legend.find("first conflict") != std::string::npos);
  const Parsed valid(render_svg(two_lanes(), nullptr, opt));
  for (const auto* t : valid.all("text", "legend-text")) CHECK(std::string(t->GetText()) != "first conflict");
}

TEST_CASE("svg escapes XML special characters in names", "[svg]") {
  const std::string nasty = "<b&\"q'>", other = "]]>&amp;";
  const Scenario sc = two_lanes(nasty, other);
  const Solution sol = lanes_plan(sc);
  RenderOptions opt;
  opt.title = "title & <more>";
  const std::string svg = render_svg(sc, &sol, opt);
  CHECK(svg.find(nasty) == std::string::npos);
  const Parsed p(svg);
  std::set<std::string> labels;
  for (const auto* t : p.all("text", "label")) labels.insert(t->GetText());
  CHECK(labels == std::set<std::string>{nasty, other});
  CHECK(agents_of(p.all("polyline", "path")) == std::set<std::string>{nasty, other});
  CHECK(p.text_of("title").rfind("title & <more>", 0) == 0);
  CHECK(xml_escape("a<b>&\"c'\x01") == "a&lt;b&gt;&amp;&quot;c&apos;?");
}

TEST_CASE("svg draws raw paths and trees only when asked and given", "[svg]") {
  const Scenario sc = two_lanes();
  const Solution sol = lanes_plan(sc);
  const TreeEdges trees = {{{{10, 50}, {20, 52}}, {{20, 52}, {30, 49}}, {{20, 52}, {25, 58}}}, {}};
  RenderOptions opt;
  CHECK(Parsed(render_svg(sc, &sol, opt, &trees)).all("path", "tree").empty());
  opt.show_raw = true;
  opt.show_tree = true;
  const Parsed p(render_svg(sc, &sol, opt, &trees));
  // Only a1 has a raw path, only a0 a tree.
  CHECK(agents_of(p.all("polyline", "raw-path")) == std::set<std::string>{"a1"});
  const auto tree = p.all("path", "tree");
  REQUIRE(tree.size() == 1);
  CHECK(std::string(tree[0]->Attribute("data-agent")) == "a0");
  CHECK(std::string(tree[0]->Attribute("stroke")) == agent_colour(0));  // its agent's colour, faint
  CHECK(tree[0]->DoubleAttribute("stroke-opacity") < 0.5);
  const std::string d = tree[0]->Attribute("d");
  CHECK(std::count(d.begin(), d.end(), 'M') == 3);  // one move-line pair per edge
  CHECK(std::count(d.begin(), d.end(), 'L') == 3);
  CHECK(Parsed(render_svg(sc, &sol, opt, nullptr)).all("path", "tree").empty());
}

TEST_CASE("svg rejects bad options, empty bounds and non-finite plans with clear messages", "[svg]") {
  const Scenario sc = two_lanes();
  RenderOptions opt;
  opt.scale_px = 0;
  CHECK_THROWS_WITH(render_svg(sc, nullptr, opt),
                    "RenderOptions: scale_px must be in [16, 20000] pixels (got 0.000)");
  opt.scale_px = std::nan("");
  CHECK_THROWS_WITH(render_svg(sc, nullptr, opt),
                    "RenderOptions: scale_px must be in [16, 20000] pixels (got nan)");
  Scenario flat = sc;
  flat.map.bounds = {{5, 5}, {5, 5}};
  CHECK_THROWS_WITH(render_svg(flat, nullptr, RenderOptions{}),
                    "render: map bounds are empty or not finite (width 0.000, height 0.000)");
  Solution sol = lanes_plan(sc);
  sol.agents[0].trajectory = Trajectory({{{10, 50}, 0}, {{INFINITY, 50}, 1}});
  CHECK_THROWS_WITH(render_svg(sc, &sol, RenderOptions{}),
                    "render: agent 'a0': schedule has a non-finite point");
}

TEST_CASE("write_svg writes the picture through a rename and names a path it cannot write", "[svg]") {
  const Scenario sc = two_lanes();
  const Solution sol = lanes_plan(sc);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "cecbs_test_svg_render";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "plan.svg").string();
  write_svg(path, sc, &sol, RenderOptions{});
  std::ifstream in(path);
  const std::string written((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  CHECK(written == render_svg(sc, &sol, RenderOptions{}));
  CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
  const std::string bad = (dir / "no_such_dir" / "plan.svg").string();
  CHECK_THROWS_WITH(
      write_svg(bad, sc, &sol, RenderOptions{}),
      "cannot write '" + bad + "': its folder '" + (dir / "no_such_dir").string() + "' does not exist");
  CHECK(std::distance(std::filesystem::directory_iterator(dir), std::filesystem::directory_iterator()) == 1);
  std::filesystem::remove_all(dir);
}

namespace {

// The points="x,y x,y ..." of a <polygon>, in pixels.
std::vector<Vec2> polygon_points(const tinyxml2::XMLElement* e) {
  std::vector<Vec2> out;
  std::istringstream in(e->Attribute("points"));
  double x = 0.0, y = 0.0;
  char comma = 0;
  while (in >> x >> comma >> y) out.emplace_back(x, y);
  return out;
}

// two_lanes with a1 a box (10 x 4) that turns from heading 0 to pi/2 along
// its plan: out along y = 10, then up at x = 50.
Scenario box_lanes() {
  Scenario sc = two_lanes();
  sc.agents[1].body = Body::box(10.0, 4.0);
  sc.agents[1].goal = {50, 20};
  return sc;
}

Solution box_plan(const Scenario& sc) {
  Solution sol = lanes_plan(sc);
  std::vector<TimedPoint> pts{
      {{10, 10}, 0.0, 0.0}, {{40, 10}, 30.0, 0.0}, {{50, 20}, 44.142, 1.5707963267948966}};
  sol.agents[1].trajectory = Trajectory(pts);
  sol.agents[1].raw_path.clear();
  sol.agents[1].has_heading = true;
  sol.update_costs();
  return sol;
}

}  // namespace

TEST_CASE("svg draws a shaped body as its outline at the plan's poses", "[svg][shapes]") {
  const Scenario sc = box_lanes();
  RenderOptions opt;
  opt.scale_px = 500;
  const PixelFrame f = pixel_frame(sc, opt);
  // The scenario alone: the box at heading 0 (Tangent, no plan yet).
  {
    const Parsed p(render_svg(sc, nullptr, opt));
    CHECK(p.all("circle", "start-body").size() == 1);  // the disk a0
    const auto starts = p.all("polygon", "start-body");
    REQUIRE(starts.size() == 1);
    CHECK(agents_of(starts) == std::set<std::string>{"a1"});
    const std::vector<Vec2> corners = polygon_points(starts[0]);
    REQUIRE(corners.size() == 4);
    const std::vector<Vec2> world = sc.agents[1].body.outline(sc.agents[1].start, 0.0);
    for (std::size_t k = 0; k < 4; ++k) CHECK((corners[k] - f.to_px(world[k])).norm() < 0.01);
  }
  // With the plan: the goal drawn upright (the plan's last heading), and the
  // poses along the path.
  const Solution sol = box_plan(sc);
  const Parsed p(render_svg(sc, &sol, opt));
  const auto goals = p.all("polygon", "goal-body");
  REQUIRE(goals.size() == 1);
  const std::vector<Vec2> corners = polygon_points(goals[0]);
  const std::vector<Vec2> world = sc.agents[1].body.outline(sc.agents[1].goal, 1.5707963267948966);
  REQUIRE(corners.size() == 4);
  for (std::size_t k = 0; k < 4; ++k) CHECK((corners[k] - f.to_px(world[k])).norm() < 0.01);
  const auto poses = p.all("polygon", "pose");
  CHECK(poses.size() == static_cast<std::size_t>(kDrawnPoses));
  CHECK(agents_of(poses) == std::set<std::string>{"a1"});
  CHECK(p.all("g", "conflict").empty());
}

TEST_CASE("svg draws the bodies at evenly spaced instants only when asked, numbered", "[svg][time]") {
  const Scenario sc = two_lanes();
  const Solution sol = lanes_plan(sc);
  CHECK(Parsed(render_svg(sc, &sol, RenderOptions{})).all("circle", "instant").empty());  // not by default
  RenderOptions opt;
  opt.instants = 5;
  const Parsed p(render_svg(sc, &sol, opt));
  const auto instants = p.all("circle", "instant");
  REQUIRE(instants.size() == 2 * 5);
  const PixelFrame f = pixel_frame(sc, opt);
  const double end = std::max(sol.agents[0].trajectory.end_time(), sol.agents[1].trajectory.end_time());
  std::set<std::string> times;
  for (const auto* e : instants) {
    const double t = e->DoubleAttribute("data-t");
    times.insert(e->Attribute("data-t"));
    const int k = sol.find_agent(e->Attribute("data-agent"));
    REQUIRE(k >= 0);
    // Parked at the goal once arrived, else on the schedule; outlined, not a filled body.
    CHECK((centre(e) - f.to_px(sol.agents[static_cast<std::size_t>(k)].trajectory.position_at(t))).norm() <
          0.01);
    CHECK(e->DoubleAttribute("fill-opacity") < 0.2);
  }
  REQUIRE(times.size() == 5);
  // Each body carries its instant's number; the legend gives the times.
  const auto numbers = p.all("text", "instant-label");
  REQUIRE(numbers.size() == instants.size());
  for (const auto* e : numbers) {
    const int i = std::stoi(e->GetText());
    CHECK(e->DoubleAttribute("data-t") == Approx(end * i / 6.0).margin(1e-3));
  }
  std::string legend;
  for (const auto* t : p.all("text", "legend-text")) legend += std::string(t->GetText()) + ";";
  CHECK(legend.find("bodies at 1: t = " + format_time(end / 6.0) + ", 2: t = ") != std::string::npos);
  opt.instants = 0;
  CHECK(Parsed(render_svg(sc, &sol, opt)).all("circle", "instant").empty());
  opt.instants = 51;
  CHECK_THROWS_WITH(render_svg(sc, &sol, opt), "RenderOptions: instants must be in [0, 50] (got 51)");
}

TEST_CASE("svg turns a polygon body to its heading at every instant", "[svg][time][shapes]") {
  const Scenario sc = box_lanes();
  const Solution sol = box_plan(sc);
  RenderOptions opt;
  opt.instants = 3;
  const PixelFrame f = pixel_frame(sc, opt);
  const Parsed p(render_svg(sc, &sol, opt));
  const auto boxes = p.all("polygon", "instant");
  REQUIRE(boxes.size() == 3);
  const Trajectory& tr = sol.agents[1].trajectory;
  std::set<long> headings_mrad;
  for (const auto* e : boxes) {
    const double t = e->DoubleAttribute("data-t");
    const std::vector<Vec2> corners = polygon_points(e);
    const std::vector<Vec2> world = sc.agents[1].body.outline(tr.position_at(t), tr.heading_at(t));
    REQUIRE(corners.size() == world.size());
    for (std::size_t k = 0; k < world.size(); ++k) CHECK((corners[k] - f.to_px(world[k])).norm() < 0.01);
    headings_mrad.insert(std::lround(1000 * tr.heading_at(t)));
  }
  CHECK(headings_mrad.size() >= 2);               // it turns between the instants
  CHECK(p.all("circle", "instant").size() == 3);  // the disk a0 too
}

TEST_CASE("svg tells 25 agents apart: distinct colours, and dashes past the palette", "[svg]") {
  Scenario sc;
  sc.map.bounds = {{0, 0}, {260, 30}};
  Solution sol;
  sol.status = Status::Solved;
  for (int k = 0; k < 25; ++k) {
    const double x = 5.0 + 10.0 * k;
    sc.agents.push_back({"r" + std::to_string(k), {x, 5}, {x, 25}, Body::disk(2), 1.0});
    sol.agents.push_back({sc.agents.back().name, Trajectory::from_polyline({{x, 5}, {x, 25}}, 1.0), {}, {}});
  }
  sol.update_costs();
  const Parsed p(render_svg(sc, &sol, RenderOptions{}));
  const auto paths = p.all("polyline", "path");
  REQUIRE(paths.size() == 25);
  std::set<std::string> strokes;
  for (const auto* e : paths) strokes.insert(e->Attribute("stroke"));
  CHECK(strokes.size() == 25);
  std::set<std::string> starts, markers;
  for (const auto* e : p.all("circle", "start-body")) starts.insert(e->Attribute("stroke"));
  for (const auto* e : p.all("rect", "start-marker")) markers.insert(e->Attribute("fill"));
  CHECK(starts == strokes);  // start (and goal) in the agent's own colour
  CHECK(markers == strokes);
  CHECK(paths[23]->Attribute("stroke-dasharray") == nullptr);
  REQUIRE(paths[24]->Attribute("stroke-dasharray") != nullptr);
  CHECK(agent_dash(kPaletteSize) != agent_dash(2 * kPaletteSize));
}

TEST_CASE("svg without a title or a status line: --title '' draws no title at all", "[svg]") {
  const Scenario sc = two_lanes();
  const Solution sol = lanes_plan(sc);
  RenderOptions opt;
  const Parsed with(render_svg(sc, &sol, opt));
  CHECK(with.all("title").size() == 1);
  CHECK(with.all("text", "title").size() == 1);
  opt.title = "";
  opt.show_status = false;
  const Parsed bare(render_svg(sc, &sol, opt));
  CHECK(bare.all("title").empty());
  CHECK(bare.all("text", "title").empty());
  CHECK(bare.all("text", "status").empty());
  // The map moves up into the freed band.
  CHECK(pixel_frame(sc, opt).height < pixel_frame(sc, RenderOptions{}).height);
  CHECK(bare.all("rect", "bounds").front()->DoubleAttribute("y") < 20.0);
}

TEST_CASE("svg of an invalid plan marks every violation, obstacle contacts included", "[svg]") {
  // a0 cuts through obstacle 0 (x in [30,40], y in [25,35]) on its way:
  //   (10,50) -> (35,30) -> (90,50)
  const Scenario sc = two_lanes();
  Solution sol = lanes_plan(sc);
  sol.agents[0].trajectory = Trajectory::from_polyline({{10, 50}, {35, 30}, {90, 50}}, 1.0);
  sol.update_costs();
  const ValidationReport report = validate_plan(sc, sol);
  REQUIRE_FALSE(report.valid());
  const Parsed p(render_svg(sc, &sol, RenderOptions{}));
  const auto rings = p.all("circle", "violation");
  CHECK(rings.size() == report.violations.size());  // each of these has an agent and a place
  std::size_t contacts = 0;
  for (const auto* r : rings) {
    CHECK(std::string(r->Attribute("data-agent")) == "a0");
    if (std::string(r->Attribute("data-kind")) == "obstacle_contact") ++contacts;
    REQUIRE(r->FirstChildElement("title") != nullptr);  // the validator's message on hover
  }
  CHECK(contacts >= 1);
  const auto outlined = p.all("rect", "violation-obstacle");
  REQUIRE(outlined.size() == 1);
  CHECK(std::string(outlined[0]->Attribute("data-obstacle")) == "0");
  std::string legend;
  for (const auto* t : p.all("text", "legend-text")) legend += std::string(t->GetText()) + ";";
  CHECK(legend.find("violation (" + std::to_string(rings.size()) + ")") != std::string::npos);
  const Solution valid = lanes_plan(sc);
  CHECK(Parsed(render_svg(sc, &valid, RenderOptions{})).all("circle", "violation").empty());
}

TEST_CASE("svg has a scale bar of a round length in world units", "[svg]") {
  CHECK(nice_length(37.0) == 20.0);
  CHECK(nice_length(100.0) == 100.0);
  CHECK(nice_length(0.3) == Approx(0.2));
  CHECK(nice_length(5.5) == 5.0);
  const Scenario sc = two_lanes();  // 100 wide: a quarter is 25, so 20 units
  RenderOptions opt;
  opt.scale_px = 500;
  const Parsed p(render_svg(sc, nullptr, opt));
  const auto bars = p.all("polyline", "scale-bar");
  REQUIRE(bars.size() == 1);
  CHECK(bars[0]->DoubleAttribute("data-length") == 20.0);
  std::istringstream pts(bars[0]->Attribute("points"));
  double x0 = 0, y0 = 0, x1 = 0, y1 = 0, x2 = 0, y2 = 0;
  char comma = 0;
  pts >> x0 >> comma >> y0 >> x1 >> comma >> y1 >> x2 >> comma >> y2;
  CHECK(x2 - x1 == Approx(20.0 * 5.0).margin(0.01));  // 5 px per unit
  CHECK(p.text_of("scale-label") == "20 units");
  // A map 4 wide: a bar of 1, which is one unit.
  Scenario small = two_lanes();
  small.map.bounds = {{0, 0}, {4, 3}};
  small.map.obstacles.clear();
  small.agents = {{"a", {1, 1}, {3, 2}, Body::disk(0.3), 1.0}};
  CHECK(Parsed(render_svg(small, nullptr, RenderOptions{})).text_of("scale-label") == "1 unit");
  CHECK(scale_bar_label(0.5) == "0.5 units");
  CHECK(scale_bar_label(2) == "2 units");
}

namespace {

// The box a label's text takes, from its <text> as svg_labels writes it (start
// of the baseline at x, y; the size estimate of label_placer.hpp).
PxBox label_box(const tinyxml2::XMLElement* e) {
  const double fs = e->DoubleAttribute("font-size");
  const bool bold = e->Attribute("font-weight") && std::string(e->Attribute("font-weight")) == "bold";
  const double x0 = e->DoubleAttribute("x") - 1.0, y1 = e->DoubleAttribute("y") + 0.25 * fs;
  return {x0, y1 - text_height_px(fs), x0 + text_width_px(e->GetText(), fs, bold), y1};
}

// n agents in a w x h map, starts and goals on a jittered grid (a fixed
// sequence, so the test is the same every run), each planned straight across at
// speed 1: a crowded picture, whose plan need not be valid.
std::pair<Scenario, Solution> crowd(int n, double w, double h) {
  Scenario sc;
  sc.map.bounds = {{0, 0}, {w, h}};
  sc.map.obstacles = {{{0.4 * w, 0.4 * h}, {0.6 * w, 0.6 * h}}};
  Solution sol;
  sol.status = Status::Solved;
  unsigned state = 12345;
  auto next = [&state](double lo, double hi) {
    state = state * 1103515245u + 12345u;
    return lo + (hi - lo) * static_cast<double>((state >> 8) % 10000) / 10000.0;
  };
  const int cols = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int k = 0; k < n; ++k) {
    const double cx = (k % cols + 0.5) * w / cols, cy = (k / cols + 0.5) * h / cols;
    const Vec2 start(std::clamp(cx + next(-2, 2), 3.0, w - 3.0), std::clamp(cy + next(-2, 2), 3.0, h - 3.0));
    const Vec2 goal(next(3, w - 3), next(3, h - 3));
    sc.agents.push_back({"agent" + std::to_string(k), start, goal, Body::disk(1.5), 1.0});
    sol.agents.push_back({sc.agents.back().name, Trajectory::from_polyline({start, goal}, 1.0), {}, {}});
  }
  sol.update_costs();
  return {sc, sol};
}

}  // namespace

TEST_CASE("svg labels sit inside the picture, clear of each other, of the markers and of the map's border",
          "[svg][labels]") {
  for (const int n : {4, 20, 40}) {
    const auto [sc, sol] = crowd(n, 100, 100);
    RenderOptions opt;
    const PixelFrame f0 = pixel_frame(sc, opt);
    const Parsed p(render_svg(sc, &sol, opt));
    const double width = p.doc.RootElement()->DoubleAttribute("width");
    const double height = p.doc.RootElement()->DoubleAttribute("height");
    std::vector<PxBox> labels, markers;
    for (const char* cls : {"label", "goal-label", "wait-label", "tick-label", "conflict-label"})
      for (const auto* e : p.all("text", cls)) labels.push_back(label_box(e));
    CHECK(p.all("text", "label").size() == sc.agents.size());  // every name is shown, at both ends
    CHECK(p.all("text", "goal-label").size() == sc.agents.size());
    for (const auto* e : p.all("rect", "start-marker"))
      markers.push_back({e->DoubleAttribute("x"), e->DoubleAttribute("y"),
                         e->DoubleAttribute("x") + e->DoubleAttribute("width"),
                         e->DoubleAttribute("y") + e->DoubleAttribute("height")});
    const PxBox map{f0.to_px({0, 100}).x(), f0.to_px({0, 100}).y(), f0.to_px({100, 0}).x(),
                    f0.to_px({100, 0}).y()};
    for (std::size_t i = 0; i < labels.size(); ++i) {
      INFO(n << " agents, label " << i);
      const PxBox& b = labels[i];
      CHECK(b.x0 >= 0.0);
      CHECK(b.x1 <= width);
      CHECK(b.y0 >= 0.0);
      CHECK(b.y1 <= height);
      const PxBox inner{map.x0 + 1.0, map.y0 + 1.0, map.x1 - 1.0, map.y1 - 1.0};
      CHECK((b.inside(inner) || !b.overlaps(map)));  // never across the border line
      for (std::size_t j = i + 1; j < labels.size(); ++j) CHECK_FALSE(b.overlaps(labels[j]));
      for (const PxBox& m : markers) CHECK_FALSE(b.overlaps(m));
    }
  }
}

namespace {

// two_lanes, where a0 waits 5 at its start, drives to (50, 50), waits there 4 + 6
// (two schedule segments, one wait), and drives on; a1 never waits.
Solution waiting_plan(const Scenario& sc) {
  Solution sol = lanes_plan(sc);
  sol.agents[0].trajectory = Trajectory(std::vector<TimedPoint>{{{10, 50}, 0.0, 0.0},
                                                                {{10, 50}, 5.0, 0.0},
                                                                {{50, 50}, 45.0, 0.0},
                                                                {{50, 50}, 49.0, 0.0},
                                                                {{50, 50}, 55.0, 0.0},
                                                                {{90, 50}, 95.0, 0.0}});
  sol.update_costs(Objective::Flowtime);
  return sol;
}

}  // namespace

TEST_CASE("svg marks every wait with its duration, one mark per wait", "[svg][time]") {
  const Scenario sc = two_lanes();
  const Solution sol = waiting_plan(sc);
  REQUIRE(validate_plan(sc, sol).valid());
  const std::vector<Wait> waits = waits_of(sol.agents[0].trajectory);
  REQUIRE(waits.size() == 2);
  CHECK(waits[1].duration() == 10.0);  // the two segments at (50, 50) are one wait
  RenderOptions opt;
  const PixelFrame f = pixel_frame(sc, opt);
  const Parsed p(render_svg(sc, &sol, opt));
  const auto marks = p.all("g", "wait");
  REQUIRE(marks.size() == waits.size());
  CHECK(agents_of(marks) == std::set<std::string>{"a0"});
  CHECK(marks[0]->DoubleAttribute("data-duration") == 5.0);
  CHECK(marks[1]->DoubleAttribute("data-duration") == 10.0);
  // The mid-path wait sits on the path; the one at the start beside the start marker, tied to it.
  const auto* disk = marks[1]->FirstChildElement("circle");
  REQUIRE(disk != nullptr);
  CHECK((centre(disk) - f.to_px({50, 50})).norm() < 0.01);
  CHECK(p.all("line", "wait-tie").size() == 1);
  std::set<std::string> texts;
  for (const auto* t : p.all("text", "wait-label")) texts.insert(t->GetText());
  CHECK(texts == std::set<std::string>{"wait 5.00", "wait 10.0"});
  std::string legend;
  for (const auto* t : p.all("text", "legend-text")) legend += std::string(t->GetText()) + ";";
  CHECK(legend.find("waits, with their durations") != std::string::npos);
  // No waits, no marks and no legend entry.
  const Solution plain = lanes_plan(sc);
  const Parsed none(render_svg(sc, &plain, opt));
  CHECK(none.all("g", "wait").empty());
  for (const auto* t : none.all("text", "legend-text"))
    CHECK(std::string(t->GetText()).find("wait") == std::string::npos);
  opt.show_waits = false;
  CHECK(Parsed(render_svg(sc, &sol, opt)).all("g", "wait").empty());
}

TEST_CASE("svg puts time along each path: a dot every round step, some numbered", "[svg][time]") {
  const Scenario sc = two_lanes();
  const Solution sol = lanes_plan(sc);  // a0 arrives at t = 80, a1 at about 80.6
  RenderOptions opt;
  const PixelFrame f = pixel_frame(sc, opt);
  const Parsed p(render_svg(sc, &sol, opt));
  const TimeTicks ticks = time_ticks(plan_end_time(sol));
  CHECK(ticks.step == 10.0);
  CHECK(ticks.label_every == 5);
  std::map<std::string, int> per_agent;
  for (const auto* e : p.all("circle", "tick")) {
    const std::string who = e->Attribute("data-agent");
    const double t = e->DoubleAttribute("data-t");
    ++per_agent[who];
    CHECK(std::fmod(t, 10.0) == Approx(0.0).margin(1e-9));
    const Trajectory& tr = sol.agents[static_cast<std::size_t>(sol.find_agent(who))].trajectory;
    CHECK(t < tr.end_time());
    CHECK((centre(e) - f.to_px(tr.position_at(t))).norm() < 0.01);
  }
  CHECK(per_agent["a0"] == 7);  // 10, ..., 70: the arrival at 80 is the goal marker's
  CHECK(per_agent["a1"] == 8);
  std::set<std::string> numbers;
  for (const auto* e : p.all("text", "tick-label")) numbers.insert(e->GetText());
  CHECK(numbers == std::set<std::string>{"50"});
  std::string legend;
  for (const auto* t : p.all("text", "legend-text")) legend += std::string(t->GetText()) + ";";
  CHECK(legend.find("a dot every 10 time units, numbered by time") != std::string::npos);
  opt.show_time_ticks = false;
  CHECK(Parsed(render_svg(sc, &sol, opt)).all("circle", "tick").empty());
}

TEST_CASE("svg axes: ticks and round numbers along the map's lower and left sides, when asked", "[svg]") {
  const Scenario sc = two_lanes();  // [0, 100] x [0, 60]
  RenderOptions opt;
  opt.scale_px = 500;
  CHECK(Parsed(render_svg(sc, nullptr, opt)).all("g", "axes").empty());
  opt.show_axes = true;
  const PixelFrame f = pixel_frame(sc, opt);
  CHECK(f.origin.x() > pixel_frame(sc, RenderOptions{}).origin.x() - 1e-9);
  const Parsed p(render_svg(sc, nullptr, opt));
  std::vector<std::string> numbers;
  for (const auto* e : p.all("text", "axis-label")) {
    numbers.push_back(e->GetText());
    const PxBox b = label_box(e);
    CHECK(b.x0 >= 0.0);
    CHECK(b.y1 <= p.doc.RootElement()->DoubleAttribute("height"));
  }
  // 500 px for 100 units: at least 70 px between numbers along x (a step of 20)
  // and 50 px along y (a step of 10, 50 px).
  CHECK(numbers == std::vector<std::string>{"0", "20", "40", "60", "80", "100", "0", "10", "20", "30", "40",
                                            "50", "60"});
  CHECK(p.all("line", "axis-tick").size() == numbers.size());
}

TEST_CASE("svg: each mark can be dropped for a figure that needs less", "[svg]") {
  const Scenario sc = two_lanes();
  const Solution sol = waiting_plan(sc);
  const Parsed full(render_svg(sc, &sol, RenderOptions{}));
  CHECK(!full.all("text", "label").empty());
  CHECK(!full.all("rect", "start-marker").empty());
  CHECK(!full.all("text", "legend-text").empty());
  CHECK(!full.all("polyline", "scale-bar").empty());
  RenderOptions opt;
  opt.show_names = false;
  opt.show_markers = false;
  const Parsed bare(render_svg(sc, &sol, opt));
  CHECK(bare.all("text", "label").empty());
  CHECK(bare.all("text", "goal-label").empty());
  CHECK(bare.all("rect", "start-marker").empty());
  CHECK(bare.all("path", "goal-marker").empty());
  CHECK(!bare.all("text", "wait-label").empty());  // the durations stay
  opt.show_legend = false;
  const Parsed no_legend(render_svg(sc, &sol, opt));
  CHECK(no_legend.all("text", "legend-text").empty());
  CHECK(!no_legend.all("polyline", "scale-bar").empty());
  opt.show_scale_bar = false;
  const Parsed nothing(render_svg(sc, &sol, opt));
  CHECK(nothing.all("polyline", "scale-bar").empty());
  CHECK(nothing.doc.RootElement()->DoubleAttribute("height") <
        no_legend.doc.RootElement()->DoubleAttribute("height"));
}

TEST_CASE("svg legend wraps into rows that fit the picture", "[svg]") {
  const Scenario sc = two_lanes();
  Solution sol = waiting_plan(sc);
  sol.agents[1].raw_path = {{10, 10}, {90, 10}};
  RenderOptions opt;
  opt.scale_px = 200;  // the narrowest picture, 600 px
  opt.show_raw = true;
  opt.instants = 3;
  const Parsed p(render_svg(sc, &sol, opt));
  const double width = p.doc.RootElement()->DoubleAttribute("width");
  const double height = p.doc.RootElement()->DoubleAttribute("height");
  std::set<double> rows;
  for (const auto* e : p.all("text", "legend-text")) {
    const PxBox b = label_box(e);
    CHECK(b.x1 <= width);
    CHECK(b.y1 <= height);
    rows.insert(e->DoubleAttribute("y"));
  }
  CHECK(rows.size() >= 3);
}

TEST_CASE("svg refuses a plan for another scenario, naming the mismatch", "[svg][errors]") {
  const Scenario sc = two_lanes();
  // The same names, elsewhere (5 lower): both ends of each agent are not its own.
  Solution foreign = lanes_plan(sc);
  for (AgentPlan& plan : foreign.agents) {
    std::vector<TimedPoint> pts = plan.trajectory.points();
    for (TimedPoint& q : pts) q.p += Vec2(0, -5);
    plan.trajectory = Trajectory(pts);
  }
  CHECK(plan_mismatch(sc, foreign) ==
        "agent 'a0' starts at (10, 45), not at its start (10, 50), and ends at (90, 45), not at its goal "
        "(90, 50)");
  CHECK_THROWS_WITH(
      render_svg(sc, &foreign, RenderOptions{}),
      "render: the solution is not a plan for this scenario: agent 'a0' starts at (10, 45), not at "
      "its start (10, 50), and ends at (90, 45), not at its goal (90, 50)");
  Solution fewer = lanes_plan(sc);
  fewer.agents.pop_back();
  CHECK(plan_mismatch(sc, fewer) == "agent 'a1' has no schedule");
  Solution more = lanes_plan(sc);
  more.agents.push_back({"stranger", Trajectory::from_polyline({{5, 5}, {6, 6}}, 1.0), {}, {}});
  CHECK(plan_mismatch(sc, more) == "schedule for unknown agent 'stranger'");
  // A plan of this scenario with one wrong end is an invalid plan, drawn with its violation.
  Solution wrong_end = lanes_plan(sc);
  wrong_end.agents[0].trajectory = Trajectory::from_polyline({{10, 50}, {80, 50}}, 1.0);
  CHECK_FALSE(plan_mismatch(sc, wrong_end));
  CHECK(!Parsed(render_svg(sc, &wrong_end, RenderOptions{})).all("circle", "violation").empty());
  Solution none;
  none.status = Status::Timeout;
  CHECK_FALSE(plan_mismatch(sc, none));
}
