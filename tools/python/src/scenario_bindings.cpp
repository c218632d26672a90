// cecbs.Scenario (built from dicts and arrays, or read by load_scenario),
// cecbs.generate and cecbs.bound.

#include <pybind11/stl.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cecbs/core/agent.hpp"
#include "cecbs/core/suggest.hpp"
#include "cecbs/formats/scenario_io.hpp"
#include "cecbs/free_space/lower_bound.hpp"
#include "cecbs/highlevel/settings_registry.hpp"
#include "cecbs/tools/reachable_scenario.hpp"

namespace cecbs::python {

namespace {

// The keys of a Python agent or shape dict: those of the scenario format, and
// the reader's message for another ("agents[0].raduis: unknown key ...").
void check_keys(const py::dict& d, const std::vector<std::string>& known, const std::string& field) {
  for (const auto& [key, value] : d) {
    const std::string name = py::str(key);
    if (std::find(known.begin(), known.end(), name) == known.end())
      throw std::invalid_argument(field + "." + name + ": " + unknown_key_message(name, known));
  }
}

py::handle required(const py::dict& d, const char* key, const std::string& field) {
  if (!d.contains(key)) throw std::invalid_argument(field + ": missing key '" + key + "'");
  return d[key];
}

double number(const py::handle& value, const std::string& field) {
  try {
    if (py::isinstance<py::str>(value)) throw py::cast_error();
    return value.cast<double>();
  } catch (const py::cast_error&) {
    throw std::invalid_argument(field + ": expected a number, got " + py::repr(value).cast<std::string>());
  }
}

// Runs `make` and prefixes what it throws with the field it was making.
template <class F>
auto in_field(const std::string& field, F make) {
  try {
    return make();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(field + ": " + e.what());
  }
}

std::vector<Vec2> point_list(const py::handle& value, const std::string& field) {
  std::vector<Vec2> out;
  std::size_t k = 0;
  for (const py::handle p : value) out.push_back(to_point(p, field + "[" + std::to_string(k++) + "]"));
  return out;
}

// {type: disk, radius} | {type: box, size: [l, w]} | {type: polygon, vertices: [[x, y], ...]}.
Body body_from_shape(const py::dict& shape, const std::string& field) {
  const std::string type = py::str(required(shape, "type", field));
  if (type == "disk") {
    check_keys(shape, {"type", "radius"}, field);
    return in_field(field + ".radius",
                    [&] { return Body::disk(number(required(shape, "radius", field), field + ".radius")); });
  }
  if (type == "box") {
    check_keys(shape, {"type", "size"}, field);
    const Vec2 size = to_point(required(shape, "size", field), field + ".size");
    return in_field(field + ".size", [&] { return Body::box(size.x(), size.y()); });
  }
  if (type == "polygon") {
    check_keys(shape, {"type", "vertices"}, field);
    std::vector<Vec2> vertices = point_list(required(shape, "vertices", field), field + ".vertices");
    return in_field(field + ".vertices", [&] { return Body::polygon(std::move(vertices)); });
  }
  throw std::invalid_argument(field + ".type: " + unknown_key_message(type, {"disk", "box", "polygon"}));
}

// {'type': 'car', 'turning_radius': R, 'reverse': bool} or {'type': 'holonomic'}, as in YAML.
Kinematics kinematics_from_dict(const py::handle& value, const std::string& field) {
  if (!py::isinstance<py::dict>(value))
    throw std::invalid_argument(field + ": expected a dict such as {'type': 'car', 'turning_radius': 3}");
  const py::dict d = py::reinterpret_borrow<py::dict>(value);
  const std::string type = d.contains("type") ? std::string(py::str(d["type"])) : "";
  if (type == "holonomic") {
    check_keys(d, {"type"}, field);
    return {};
  }
  if (type != "car")
    throw std::invalid_argument(field + ".type: " + unknown_key_message(type, {"holonomic", "car"}));
  check_keys(d, {"type", "turning_radius", "reverse"}, field);
  const double r = number(required(d, "turning_radius", field), field + ".turning_radius");
  if (!(r > 0.0)) throw std::invalid_argument(field + ".turning_radius: must be > 0");
  bool reverse = false;
  if (d.contains("reverse")) {
    if (!py::isinstance<py::bool_>(d["reverse"]))
      throw std::invalid_argument(field + ".reverse: expected True or False");
    reverse = d["reverse"].cast<bool>();
  }
  return Kinematics::car(r, reverse);
}

// A car's start or goal: (x, y) or (x, y, heading in degrees).
Vec2 car_end(const py::handle& value, const std::string& field, std::optional<double>& theta) {
  if (!py::isinstance<py::str>(value) && py::hasattr(value, "__len__") && py::len(value) == 3) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(value);
    theta = number(seq[2], field + "[2]") * std::numbers::pi / 180.0;  // degrees, as in YAML
    return {number(seq[0], field + "[0]"), number(seq[1], field + "[1]")};
  }
  return to_point(value, field);
}

Agent agent_from_dict(const py::handle& item, std::size_t i) {
  const std::string field = "agents[" + std::to_string(i) + "]";
  if (!py::isinstance<py::dict>(item)) throw std::invalid_argument(field + ": expected a dict");
  const py::dict d = py::reinterpret_borrow<py::dict>(item);
  check_keys(d, {"name", "start", "goal", "radius", "shape", "speed", "heading", "theta", "kinematics"},
             field);
  Agent a;
  a.name = d.contains("name") ? std::string(py::str(d["name"])) : default_agent_name(i);
  if (d.contains("kinematics")) a.kinematics = kinematics_from_dict(d["kinematics"], field + ".kinematics");
  if (a.is_car()) {
    std::optional<double> start_theta;
    a.start = car_end(required(d, "start", field), field + ".start", start_theta);
    a.goal = car_end(required(d, "goal", field), field + ".goal", a.goal_theta);
    if (!start_theta)
      throw std::invalid_argument(field + ".start: a car starts at a heading: (x, y, degrees)");
    a.start_theta = *start_theta;
    if (d.contains("heading") || d.contains("theta"))
      throw std::invalid_argument(field +
                                  ": a car takes no heading or theta (its heading is its path's tangent)");
  } else {
    a.start = to_point(required(d, "start", field), field + ".start");
    a.goal = to_point(required(d, "goal", field), field + ".goal");
  }
  if (d.contains("radius") == d.contains("shape"))
    throw std::invalid_argument(field + ": give exactly one of 'radius' and 'shape'");
  if (d.contains("radius"))
    a.body = in_field(field + ".radius", [&] { return Body::disk(number(d["radius"], field + ".radius")); });
  else if (py::isinstance<py::dict>(d["shape"]))
    a.body = body_from_shape(py::reinterpret_borrow<py::dict>(d["shape"]), field + ".shape");
  else
    throw std::invalid_argument(field + ".shape: expected a dict such as {'type': 'box', 'size': [4, 2]}");
  if (d.contains("speed")) a.speed = number(d["speed"], field + ".speed");
  if (a.is_car()) return a;
  if (a.body.is_disk() && (d.contains("heading") || d.contains("theta")))
    throw std::invalid_argument(field + ": a disk has no heading");
  const std::string heading = d.contains("heading") ? std::string(py::str(d["heading"])) : "tangent";
  if (heading != "tangent" && heading != "fixed")
    throw std::invalid_argument(field + ".heading: expected 'tangent' or 'fixed', got '" + heading + "'");
  a.heading = heading == "fixed" ? HeadingMode::Fixed : HeadingMode::Tangent;
  if (d.contains("theta")) {
    if (a.heading != HeadingMode::Fixed)
      throw std::invalid_argument(field + ".theta: theta requires heading 'fixed'");
    a.theta = number(d["theta"], field + ".theta") * std::numbers::pi / 180.0;  // degrees, as in YAML
  }
  return a;
}

// {type: box, min, max} (type optional) | {type: circle, center, radius} |
// {type: polygon, vertices}, as in the scenario format.
Obstacle obstacle_from_dict(const py::dict& d, const std::string& field) {
  const std::string type = d.contains("type") ? std::string(py::str(d["type"])) : "box";
  if (type == "box") {
    check_keys(d, {"type", "min", "max"}, field);
    return Rect{to_point(required(d, "min", field), field + ".min"),
                to_point(required(d, "max", field), field + ".max")};
  }
  if (type == "circle") {
    check_keys(d, {"type", "center", "radius"}, field);
    const Vec2 center = to_point(required(d, "center", field), field + ".center");
    const double radius = number(required(d, "radius", field), field + ".radius");
    return in_field(field, [&] { return Obstacle::circle(center, radius); });
  }
  if (type == "polygon") {
    check_keys(d, {"type", "vertices"}, field);
    std::vector<Vec2> vertices = point_list(required(d, "vertices", field), field + ".vertices");
    return in_field(field + ".vertices", [&] { return Obstacle::polygon(std::move(vertices)); });
  }
  throw std::invalid_argument(field + ".type: " + unknown_key_message(type, {"box", "circle", "polygon"}));
}

// Rows x0, y0, x1, y1 (boxes; a (k, 4) array serves) or dicts of any shape.
std::vector<Obstacle> obstacles_from(const py::handle& value) {
  std::vector<Obstacle> out;
  if (value.is_none()) return out;
  std::size_t k = 0;
  for (const py::handle row : value) {
    const std::string field = "map.obstacles[" + std::to_string(k++) + "]";
    if (py::isinstance<py::dict>(row)) {
      out.push_back(obstacle_from_dict(py::reinterpret_borrow<py::dict>(row), field));
      continue;
    }
    if (py::isinstance<py::str>(row) || !py::hasattr(row, "__len__") || py::len(row) != 4)
      throw std::invalid_argument(
          field +
          ": expected [x0, y0, x1, y1] or a dict such as {'type': 'circle', 'center': "
          "[x, y], 'radius': r}");
    const py::sequence s = py::reinterpret_borrow<py::sequence>(row);
    out.push_back(
        Rect{{number(s[0], field), number(s[1], field)}, {number(s[2], field), number(s[3], field)}});
  }
  return out;
}

Scenario make_scenario(const py::handle& agents, const py::object& width, const py::object& height,
                       const py::object& bounds, const py::object& obstacles, const py::object& planner) {
  Scenario sc;
  if (bounds.is_none() == (width.is_none() || height.is_none()))
    throw std::invalid_argument("map: give bounds=((x0, y0), (x1, y1)) or width= and height=, not both");
  if (bounds.is_none()) {
    sc.map.bounds = {{0.0, 0.0}, {number(width, "map.width"), number(height, "map.height")}};
  } else {
    if (py::isinstance<py::str>(bounds) || py::len(bounds) != 2)
      throw std::invalid_argument("map.bounds: expected ((x0, y0), (x1, y1))");
    const py::sequence b = py::reinterpret_borrow<py::sequence>(bounds);
    sc.map.bounds = {to_point(b[0], "map.bounds[0]"), to_point(b[1], "map.bounds[1]")};
  }
  sc.map.obstacles = obstacles_from(obstacles);
  std::size_t i = 0;
  for (const py::handle a : agents) sc.agents.push_back(agent_from_dict(a, i++));
  if (!planner.is_none())
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(planner)) {
      const std::string name = py::str(key);
      sc.planner[name] = RawSetting{yaml_text(value, "planner." + name), SourceMark{"cecbs.Scenario"}};
    }
  check_scenario(sc);
  return sc;
}

// An agent as the dict make_scenario takes (a box reads back as its polygon).
py::dict agent_dict(const Agent& a) {
  py::dict d;
  d["name"] = a.name;
  const double deg = 180.0 / std::numbers::pi;
  d["start"] = a.is_car() ? py::make_tuple(a.start.x(), a.start.y(), a.start_theta * deg)
                          : py::make_tuple(a.start.x(), a.start.y());
  d["goal"] = a.is_car() && a.goal_theta ? py::make_tuple(a.goal.x(), a.goal.y(), *a.goal_theta * deg)
                                         : py::make_tuple(a.goal.x(), a.goal.y());
  if (a.is_car())
    d["kinematics"] =
        py::dict(py::arg("type") = "car", py::arg("turning_radius") = a.kinematics.turning_radius,
                 py::arg("reverse") = a.kinematics.reverse);
  if (a.body.is_disk()) {
    d["radius"] = a.body.radius();
  } else if (a.is_car()) {
    d["shape"] = py::dict(py::arg("type") = "polygon", py::arg("vertices") = points_array(a.body.vertices()));
  } else {
    d["shape"] = py::dict(py::arg("type") = "polygon", py::arg("vertices") = points_array(a.body.vertices()));
    d["heading"] = a.heading == HeadingMode::Fixed ? "fixed" : "tangent";
    if (a.heading == HeadingMode::Fixed) d["theta"] = a.theta * 180.0 / std::numbers::pi;
  }
  d["speed"] = a.speed;
  return d;
}

// Each obstacle as the dict obstacles_from takes.
py::list obstacle_dicts(const Map& map) {
  py::list out;
  for (const Obstacle& o : map.obstacles) {
    py::dict d;
    switch (o.kind()) {
      case Obstacle::Kind::Box:
        d["type"] = "box";
        d["min"] = py::make_tuple(o.box().min.x(), o.box().min.y());
        d["max"] = py::make_tuple(o.box().max.x(), o.box().max.y());
        break;
      case Obstacle::Kind::Circle:
        d["type"] = "circle";
        d["center"] = py::make_tuple(o.center().x(), o.center().y());
        d["radius"] = o.radius();
        break;
      case Obstacle::Kind::Polygon:
        d["type"] = "polygon";
        d["vertices"] = points_array(o.vertices());
        break;
    }
    out.append(d);
  }
  return out;
}

// The obstacles' bounding boxes as rows x0, y0, x1, y1 (a box's is itself).
py::array_t<double> bounding_box_array(const Map& map) {
  py::array_t<double> out({static_cast<py::ssize_t>(map.obstacles.size()), py::ssize_t{4}});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t k = 0; k < map.obstacles.size(); ++k) {
    const Rect r = map.obstacles[k].bounding_box();
    a(k, 0) = r.min.x();
    a(k, 1) = r.min.y();
    a(k, 2) = r.max.x();
    a(k, 3) = r.max.y();
  }
  return out;
}

const Agent& agent_at(const Scenario& sc, py::ssize_t i) {
  if (i < 0 || i >= static_cast<py::ssize_t>(sc.agents.size()))
    throw py::index_error("agent index " + std::to_string(i) + " out of range");
  return sc.agents[static_cast<std::size_t>(i)];
}

// `cecbs bound --yaml`: the bound on the objective the scenario's planner block
// solves for, and both sums.
py::dict bound_dict(const Scenario& sc) {
  const Objective objective = objective_of(settings_from_scenario(sc).low.waiting);
  const LowerBound b = lower_bound(sc);
  py::list agents;
  bool all = true;
  for (std::size_t i = 0; i < b.agents.size(); ++i) {
    all = all && b.agents[i].reachable;
    agents.append(py::dict(py::arg("name") = sc.agents[i].name,
                           py::arg("lower_bound") = agent_objective_bound(sc, b, i, objective),
                           py::arg("arrival_time") = agent_objective_bound(sc, b, i, Objective::Flowtime),
                           py::arg("length") = b.agents[i].length,
                           py::arg("reachable") = b.agents[i].reachable));
  }
  return py::dict(py::arg("objective") = objective == Objective::Flowtime ? "flowtime" : "sum_of_lengths",
                  py::arg("lower_bound") = objective_bound(sc, b, objective),
                  py::arg("flowtime") = objective_bound(sc, b, Objective::Flowtime),
                  py::arg("sum_of_lengths") = objective_bound(sc, b, Objective::SumOfLengths),
                  py::arg("all_reachable") = all, py::arg("agents") = agents);
}

Scenario generate(std::uint64_t seed, std::pair<double, double> size, int obstacles,
                  std::optional<std::pair<double, double>> obstacle_size, int agents, double radius,
                  std::optional<std::pair<double, double>> radius_range, double speed, int max_attempts,
                  const std::string& obstacle_shape) {
  GeneratorSettings s;
  const std::optional<ObstacleShape> shape = parse_obstacle_shape(obstacle_shape);
  if (!shape)
    throw std::invalid_argument("generate: obstacle_shape: " +
                                unknown_key_message(obstacle_shape, obstacle_shape_names()));
  s.obstacle_shape = *shape;
  s.width = size.first;
  s.height = size.second;
  s.obstacles = obstacles;
  const auto sides = obstacle_size.value_or(default_obstacle_size(s.width, s.height));
  s.obstacle_min = sides.first;
  s.obstacle_max = sides.second;
  s.agents = agents;
  s.radius_min = radius_range ? radius_range->first : radius;
  s.radius_max = radius_range ? radius_range->second : radius;
  s.speed = speed;
  s.max_attempts = max_attempts;
  return tools::generate_reachable_scenario(s, seed);
}

}  // namespace

void bind_scenario(py::module_& m) {
  py::class_<Scenario>(
      m, "Scenario", "A map (bounds; box, circle and convex polygon obstacles) and the agents that cross it.")
      .def(py::init(&make_scenario), py::arg("agents"), py::kw_only(), py::arg("width") = py::none(),
           py::arg("height") = py::none(), py::arg("bounds") = py::none(), py::arg("obstacles") = py::none(),
           py::arg("planner") = py::none(),
           "agents: dicts with start, goal, radius or shape, speed (default 1), name (default a<i>),\n"
           "heading ('tangent' | 'fixed') and theta (degrees) for shapes; obstacles: boxes as rows\n"
           "x0, y0, x1, y1 (a (k, 4) array serves) and/or dicts as in the scenario format:\n"
           "{'min': [x, y], 'max': [x, y]}, {'type': 'circle', 'center': [x, y], 'radius': r},\n"
           "{'type': 'polygon', 'vertices': [[x, y], ...]} (counter-clockwise, convex).\n"
           "Raises ValueError naming the field on bad input, as the scenario reader does.")
      .def_property_readonly("bounds",
                             [](const Scenario& s) {
                               const Rect& b = s.map.bounds;
                               return py::make_tuple(py::make_tuple(b.min.x(), b.min.y()),
                                                     py::make_tuple(b.max.x(), b.max.y()));
                             })
      .def_property_readonly(
          "obstacles", [](const Scenario& s) { return obstacle_dicts(s.map); },
          "list of dicts: {'type': 'box', 'min', 'max'}, {'type': 'circle', 'center', 'radius'} or "
          "{'type': 'polygon', 'vertices': (k, 2) array}")
      .def_property_readonly(
          "obstacle_boxes", [](const Scenario& s) { return bounding_box_array(s.map); },
          "(k, 4) array of each obstacle's bounding box x0, y0, x1, y1")
      .def_property_readonly("agents",
                             [](const Scenario& s) {
                               py::list out;
                               for (const Agent& a : s.agents) out.append(agent_dict(a));
                               return out;
                             })
      .def_property_readonly("planner",
                             [](const Scenario& s) {
                               py::dict out;
                               for (const auto& [key, raw] : s.planner) out[py::str(key)] = raw.yaml;
                               return out;
                             })
      .def_readonly("source", &Scenario::source)
      .def(
          "outline",
          [](const Scenario& s, py::ssize_t i, double x, double y, double theta) {
            return points_array(agent_at(s, i).body.outline({x, y}, theta));
          },
          py::arg("agent"), py::arg("x"), py::arg("y"), py::arg("theta") = 0.0,
          "Agent i's body outline at pose (x, y, theta [rad]) as a (k, 2) array (a disk: a circumscribed "
          "32-gon)")
      .def("to_yaml", &scenario_to_yaml, "The scenario in the YAML format cecbs reads")
      .def("__len__", [](const Scenario& s) { return s.agents.size(); })
      .def("__repr__", [](const Scenario& s) {
        return "<cecbs.Scenario: " + std::to_string(s.agents.size()) + " agents, " +
               std::to_string(s.map.obstacles.size()) + " obstacles" +
               (s.source.empty() ? std::string() : ", from " + s.source) + ">";
      });

  m.def(
      "load_scenario",
      [](const std::string& path) {
        require_existing_file(path);
        return load_scenario(path);
      },
      py::arg("path"),
      "Reads a scenario YAML file; FileNotFoundError when there is none, ValueError "
      "(file:line:column: field: message) on bad input.");
  const GeneratorSettings d;  // the generator's defaults, also those of `cecbs generate`
  m.def("generate", &generate, py::kw_only(), py::arg("seed") = std::uint64_t{1},
        py::arg("size") = std::pair{d.width, d.height}, py::arg("obstacles") = d.obstacles,
        py::arg("obstacle_size") = py::none(), py::arg("agents") = d.agents, py::arg("radius") = d.radius_min,
        py::arg("radius_range") = py::none(), py::arg("speed") = d.speed,
        py::arg("max_attempts") = d.max_attempts, py::arg("obstacle_shape") = "box",
        "A random scenario, as `cecbs generate` with the same options and seed writes it "
        "(obstacle_size: default (10, 60), each at most the map's shorter side; obstacle_shape: "
        "'box', 'circle', 'polygon' or 'mixed').");
  m.def("bound", &bound_dict, py::arg("scenario"),
        "The lower bound of `cecbs bound --yaml`: {'objective', 'lower_bound' (on the objective), "
        "'flowtime', 'sum_of_lengths', 'all_reachable', 'agents': [{'name', 'lower_bound', 'arrival_time', "
        "'length', 'reachable'}]}");
}

}  // namespace cecbs::python
