// cecbs.Solution (what solve returns and read_solution reads), write_solution,
// read_solution and validate.

#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "bindings.hpp"
#include "cecbs/collision/plan_validator.hpp"
#include "cecbs/core/kinematics.hpp"
#include "cecbs/core/scenario.hpp"
#include "cecbs/core/solution.hpp"
#include "cecbs/formats/solution_io.hpp"
#include "output_check.hpp"

namespace cecbs::python {

namespace {

// (n, 3) rows x, y, t; (n, 4) rows x, y, t, theta for a plan with a heading.
py::array_t<double> schedule_array(const AgentPlan& plan) {
  const auto& pts = plan.trajectory.points();
  const py::ssize_t cols = plan.has_heading ? 4 : 3;
  py::array_t<double> out({static_cast<py::ssize_t>(pts.size()), cols});
  auto a = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < pts.size(); ++i) {
    a(i, 0) = pts[i].p.x();
    a(i, 1) = pts[i].p.y();
    a(i, 2) = pts[i].t;
    if (plan.has_heading) a(i, 3) = pts[i].theta;
  }
  return out;
}

const AgentPlan& plan_of(const Solution& s, const std::string& name) {
  const int k = s.find_agent(name);
  if (k < 0) throw py::key_error("no plan for agent '" + name + "'");
  return s.agents[static_cast<std::size_t>(k)];
}

// The statistics section of the solution file, in its order.
py::dict statistics(const Solution& s) {
  py::dict d;
  d["sum_of_costs"] = s.sum_of_costs;
  d["makespan"] = s.makespan;
  if (s.flowtime) d["flowtime"] = *s.flowtime;
  if (s.sum_of_lengths) d["sum_of_lengths"] = *s.sum_of_lengths;
  if (s.total_wait) d["total_wait"] = *s.total_wait;
  if (s.total_slowdown) d["total_slowdown"] = *s.total_slowdown;
  d["runtime_s"] = s.runtime_s;
  if (s.seed) d["seed"] = *s.seed;
  for (const auto& [key, value] : s.counters) d[py::str(key)] = value;
  if (!s.cost_curve.empty()) {
    py::list curve;
    for (const CostPoint& p : s.cost_curve) curve.append(py::make_tuple(p.time_s, p.sum_of_costs));
    d["cost_curve"] = curve;
  }
  return d;
}

template <class F>
py::dict per_agent(const Solution& s, F value) {
  py::dict d;
  for (const AgentPlan& plan : s.agents)
    if (py::object v = value(plan); !v.is_none()) d[py::str(plan.name)] = v;
  return d;
}

py::object spline_dict(const AgentPlan& plan) {
  if (!plan.spline) return py::none();
  const SplineData& sp = *plan.spline;
  return py::dict(py::arg("degree") = sp.degree,
                  py::arg("knots") = py::array_t<double>(sp.knots.size(), sp.knots.data()),
                  py::arg("control_points") = points_array(sp.control_points));
}

// What `cecbs validate` decides, as an object: only a solved plan without
// violations is valid; a solved_on_grid plan is checked and its violations
// listed; any other status carries no plan to check.
struct Report {
  bool valid = false;
  std::vector<Violation> violations;
  std::string summary;  // the CLI's last line, e.g. "invalid: 2 violation(s)"
};

Report validate(const Scenario& scenario, const Solution& solution,
                const std::optional<std::string>& at_goal) {
  AtGoal mode = solution_at_goal(solution, "solution");
  if (at_goal) {
    if (*at_goal != "park" && *at_goal != "vanish")
      throw std::invalid_argument("at_goal: expected 'park' or 'vanish', got '" + *at_goal + "'");
    mode = *at_goal == "vanish" ? AtGoal::Vanish : AtGoal::Park;
  }
  Report r;
  const std::string not_solved =
      "status '" + std::string(to_string(solution.status)) + "' is not a solved plan";
  if (!has_plan(solution.status)) {
    r.summary = "invalid: " + not_solved + " (nothing to check)";
    return r;
  }
  r.violations = validate_plan(scenario, solution, mode).violations;
  const std::string count = std::to_string(r.violations.size()) + " violation(s)";
  r.valid = solution.status == Status::Solved && r.violations.empty();
  if (solution.status != Status::Solved)
    r.summary = "invalid: " + not_solved + " (" + count + ")";
  else
    r.summary =
        r.valid ? "valid: " + std::to_string(scenario.agents.size()) + " agents" : "invalid: " + count;
  return r;
}

void write(const std::string& path, const Scenario& scenario, const Solution& solution) {
  std::vector<tools::NamedPath> inputs;
  if (!scenario.source.empty()) inputs.push_back({"the scenario", scenario.source});
  tools::check_outputs({{"path", path}}, inputs);
  write_solution(path, solution);
}

}  // namespace

void bind_solution(py::module_& m) {
  py::class_<Violation>(m, "Violation", "One problem the validator found")
      .def_property_readonly("kind", [](const Violation& v) { return std::string(to_string(v.kind)); })
      .def_readonly("agent", &Violation::agent)
      .def_readonly("other", &Violation::other)
      .def_property_readonly(
          "t",
          [](const Violation& v) -> py::object {
            return has_place(v.kind) ? py::object(py::float_(v.t)) : py::object(py::none());
          },
          "When it happens; None for a plan-wide violation (missing or unknown agent, malformed "
          "schedule, cost mismatch)")
      .def_property_readonly(
          "position",
          [](const Violation& v) -> py::object {
            if (!has_place(v.kind)) return py::none();
            return py::make_tuple(v.position.x(), v.position.y());
          },
          "Where (x, y); None for a plan-wide violation")
      .def_readonly("obstacle", &Violation::obstacle)
      .def_readonly("message", &Violation::message)
      .def("__repr__", [](const Violation& v) { return "<cecbs.Violation: " + v.message + ">"; });

  py::class_<Report>(m, "ValidationReport", "What cecbs.validate found; true when the plan is valid")
      .def_readonly("valid", &Report::valid)
      .def_readonly("violations", &Report::violations)
      .def_readonly("summary", &Report::summary)
      .def("__bool__", [](const Report& r) { return r.valid; })
      .def("__repr__", [](const Report& r) { return "<cecbs.ValidationReport: " + r.summary + ">"; });

  py::class_<Solution>(m, "Solution", "A plan (when solved) and how it was found, as in the solution YAML")
      .def_property_readonly("status", [](const Solution& s) { return std::string(to_string(s.status)); })
      .def_readonly("message", &Solution::message)
      .def_readonly("sum_of_costs", &Solution::sum_of_costs)
      .def_readonly("makespan", &Solution::makespan)
      .def_property_readonly("statistics", &statistics)
      .def_property_readonly("settings",
                             [](const Solution& s) {
                               py::dict d;
                               for (const auto& [key, value] : s.settings)
                                 d[py::str(key)] = setting_value(key, value);
                               return d;
                             })
      .def_property_readonly("agents",
                             [](const Solution& s) {
                               std::vector<std::string> names;
                               for (const AgentPlan& p : s.agents) names.push_back(p.name);
                               return names;
                             })
      .def_property_readonly(
          "paths",
          [](const Solution& s) {
            return per_agent(s, [](const AgentPlan& p) -> py::object { return schedule_array(p); });
          },
          "name -> (n, 3) array x, y, t ((n, 4) with theta [rad] for shaped bodies)")
      .def_property_readonly(
          "pieces",
          [](const Solution& s) {
            return per_agent(s, [](const AgentPlan& p) -> py::object {
              const Trajectory& tr = p.trajectory;
              if (!tr.follows_arcs() || tr.size() < 2) return py::none();
              py::list out;
              for (std::size_t k = 0; k + 1 < tr.size(); ++k) {
                const ArcPiece piece = arc_piece({tr[k].p, tr[k].theta}, {tr[k + 1].p, tr[k + 1].theta});
                out.append(py::make_tuple(piece.curvature, std::string(to_string(piece.gear))));
              }
              return out;
            });
          },
          "name -> [(curvature, gear), ...] for cars: piece k runs from point k to k + 1 of its path "
          "(signed curvature per signed distance; gear 'forward', 'reverse' or 'stop')")
      .def_property_readonly(
          "splines", [](const Solution& s) { return per_agent(s, spline_dict); },
          "name -> {'degree', 'knots', 'control_points'} for agents with a spline")
      .def_property_readonly("raw_paths",
                             [](const Solution& s) {
                               return per_agent(s, [](const AgentPlan& p) -> py::object {
                                 if (p.raw_path.empty()) return py::none();
                                 return points_array(p.raw_path);
                               });
                             })
      .def(
          "path", [](const Solution& s, const std::string& name) { return schedule_array(plan_of(s, name)); },
          py::arg("agent"))
      .def(
          "pose_at",
          [](const Solution& s, const std::string& name, double t) {
            const Trajectory& tr = plan_of(s, name).trajectory;
            if (tr.empty()) throw std::invalid_argument("agent '" + name + "' has an empty schedule");
            const Vec2 p = tr.position_at(t);
            return py::make_tuple(p.x(), p.y(), tr.heading_at(t));
          },
          py::arg("agent"), py::arg("t"),
          "(x, y, theta) of the agent at time t: at its start before, parked at its goal after")
      .def("to_yaml", &solution_to_yaml, "The solution in the YAML format the CLI writes")
      .def("__repr__", [](const Solution& s) {
        std::string out = "<cecbs.Solution: " + std::string(to_string(s.status));
        if (s.sum_of_costs) out += ", sum_of_costs " + std::to_string(*s.sum_of_costs);
        if (s.makespan) out += ", makespan " + std::to_string(*s.makespan);
        return out + ">";
      });

  m.def(
      "read_solution",
      [](const std::string& path) {
        require_existing_file(path);
        return read_solution(path);
      },
      py::arg("path"),
      "Reads a solution YAML file (as the CLI writes it); FileNotFoundError when there is none, "
      "ValueError on bad input.");
  m.def("write_solution", &write, py::arg("path"), py::arg("scenario"), py::arg("solution"),
        "Writes the solution YAML the CLI writes, atomically; ValueError for a path that cannot be "
        "written or that is the scenario's file.");
  m.def("validate", &validate, py::arg("scenario"), py::arg("solution"), py::arg("at_goal") = py::none(),
        "The independent validator (cecbs validate): a ValidationReport, true only for a solved plan "
        "without violations. at_goal: 'park' | 'vanish' (default: the solution's setting, else park).");
}

}  // namespace cecbs::python
