// solution_to_yaml / write_solution and the spline rule shared with the reader
// (yaml_solution_reader.cpp).

#include <cmath>
#include <stdexcept>

#include "cecbs/core/agent.hpp"
#include "cecbs/formats/atomic_write.hpp"
#include "cecbs/formats/solution_io.hpp"

#include "cecbs/core/kinematics.hpp"
#include "solution_format_internal.hpp"
#include "yaml_util_internal.hpp"

namespace cecbs {

namespace solution_format {

std::optional<std::string> spline_problem(const SplineData& spline) {
  if (spline.degree < 1) return "degree must be >= 1 (got " + std::to_string(spline.degree) + ")";
  const std::size_t p = static_cast<std::size_t>(spline.degree);
  const std::size_t n_points = spline.control_points.size();
  if (n_points < p + 1)
    return "a degree " + std::to_string(p) + " spline needs at least " + std::to_string(p + 1) +
           " control points (got " + std::to_string(n_points) + ")";
  if (spline.knots.size() != n_points + p + 1)
    return "expected control points + degree + 1 = " + std::to_string(n_points + p + 1) + " knots (got " +
           std::to_string(spline.knots.size()) + ")";
  for (std::size_t k = 0; k < spline.knots.size(); ++k) {
    if (!std::isfinite(spline.knots[k])) return "knot " + std::to_string(k) + " is not finite";
    if (k > 0 && spline.knots[k] < spline.knots[k - 1])
      return "knots decrease at knot " + std::to_string(k) + " (" + format_number(spline.knots[k - 1]) +
             " -> " + format_number(spline.knots[k]) + ")";
  }
  for (std::size_t k = 0; k < n_points; ++k)
    if (!spline.control_points[k].allFinite()) return "control point " + std::to_string(k) + " is not finite";
  return std::nullopt;
}

}  // namespace solution_format

namespace {

using yaml_io::format_string;

[[noreturn]] void reject(const std::string& what) {
  throw std::invalid_argument("solution_to_yaml: " + what);
}

template <typename Named, typename NameOf>
void check_names(const std::vector<Named>& items, NameOf name_of, const char* what) {
  for (std::size_t j = 0; j < items.size(); ++j) {
    const std::string& name = name_of(items[j]);
    if (name.empty()) reject(std::string(what) + " " + std::to_string(j) + " has an empty name");
    for (std::size_t i = 0; i < j; ++i)
      if (name_of(items[i]) == name) reject(std::string("repeated ") + what + " '" + name + "'");
  }
}

void check_writable(const Solution& s) {
  check_names(
      s.agents, [](const AgentPlan& a) -> const std::string& { return a.name; }, "agent");
  for (std::size_t j = 0; j < s.agents.size(); ++j)
    if (const auto problem = agent_name_problem(s.agents[j].name))
      reject("agent " + std::to_string(j) + ": " + *problem);
  check_names(
      s.counters, [](const auto& c) -> const std::string& { return c.first; }, "counter");
  check_names(
      s.settings, [](const auto& c) -> const std::string& { return c.first; }, "setting");
  for (const auto& [name, value] : s.counters)
    for (const std::string& fixed : solution_format::kFixedStatistics)
      if (name == fixed) reject("counter '" + name + "' has the name of a fixed statistic");
  for (const AgentPlan& plan : s.agents)
    if (plan.spline)
      if (const auto problem = solution_format::spline_problem(*plan.spline))
        reject("spline of agent '" + plan.name + "': " + *problem);
}

std::string statistics_yaml(const Solution& s) {
  std::string out = "statistics:\n";
  // A solution without a plan has no costs: they are left out, never written as 0.
  const bool plan = has_plan(s.status);
  if (plan && s.sum_of_costs) out += "  sum_of_costs: " + format_number(*s.sum_of_costs) + "\n";
  if (plan && s.makespan) out += "  makespan: " + format_number(*s.makespan) + "\n";
  if (plan && s.flowtime) out += "  flowtime: " + format_number(*s.flowtime) + "\n";
  if (plan && s.sum_of_lengths) out += "  sum_of_lengths: " + format_number(*s.sum_of_lengths) + "\n";
  if (plan && s.total_wait) out += "  total_wait: " + format_number(*s.total_wait) + "\n";
  if (plan && s.total_slowdown) out += "  total_slowdown: " + format_number(*s.total_slowdown) + "\n";
  out += "  runtime_s: " + format_number(s.runtime_s) + "\n";
  if (s.seed) out += "  seed: " + std::to_string(*s.seed) + "\n";
  for (const auto& [name, value] : s.counters)
    out += "  " + format_string(name) + ": " + format_number(value) + "\n";
  if (!s.cost_curve.empty()) {
    out += "  cost_curve: [";
    for (std::size_t k = 0; k < s.cost_curve.size(); ++k)
      out += std::string(k ? ", " : "") + "[" + format_number(s.cost_curve[k].time_s) + ", " +
             format_number(s.cost_curve[k].sum_of_costs) + "]";
    out += "]\n";
  }
  if (s.settings.empty()) return out;
  out += "settings:\n";
  for (const auto& [key, text] : s.settings)
    out += "  " + format_string(key) + ": " + yaml_io::format_raw_value(text) + "\n";
  return out;
}

std::string number_list(const std::vector<double>& values) {
  std::string out = "[";
  for (std::size_t k = 0; k < values.size(); ++k) out += (k ? ", " : "") + format_number(values[k]);
  return out + "]";
}

std::string point_list(const std::vector<Vec2>& points) {
  std::string out = "[";
  for (std::size_t k = 0; k < points.size(); ++k) out += (k ? ", " : "") + format_point(points[k]);
  return out + "]";
}

std::string plans_yaml(const Solution& s) {
  std::string out = s.agents.empty() ? "schedule: {}\n" : "schedule:\n";
  bool any_spline = false;
  bool any_raw = false;
  for (const AgentPlan& plan : s.agents) {
    any_spline = any_spline || plan.spline.has_value();
    any_raw = any_raw || !plan.raw_path.empty();
    out += "  " + format_string(plan.name) + (plan.trajectory.empty() ? ": []\n" : ":\n");
    const std::vector<TimedPoint>& pts = plan.trajectory.points();
    for (std::size_t k = 0; k < pts.size(); ++k) {
      const TimedPoint& q = pts[k];
      out += "    - {x: " + format_number(q.p.x()) + ", y: " + format_number(q.p.y()) +
             ", t: " + format_number(q.t) +
             (plan.has_heading ? ", theta: " + format_number(q.theta) : std::string());
      // A car's piece from this point to the next, for programs that replay the curve.
      if (plan.trajectory.follows_arcs() && k + 1 < pts.size()) {
        const ArcPiece piece = arc_piece({q.p, q.theta}, {pts[k + 1].p, pts[k + 1].theta});
        out += ", curvature: " + format_number(piece.curvature) + ", gear: " + to_string(piece.gear);
      }
      out += "}\n";
    }
  }
  if (any_spline) out += "splines:\n";
  for (const AgentPlan& plan : s.agents) {
    if (!plan.spline) continue;
    out += "  " + format_string(plan.name) + ":\n";
    out += "    degree: " + std::to_string(plan.spline->degree) + "\n";
    out += "    knots: " + number_list(plan.spline->knots) + "\n";
    out += "    control_points: " + point_list(plan.spline->control_points) + "\n";
  }
  if (any_raw) out += "raw_paths:\n";
  for (const AgentPlan& plan : s.agents)
    if (!plan.raw_path.empty())
      out += "  " + format_string(plan.name) + ": " + point_list(plan.raw_path) + "\n";
  return out;
}

}  // namespace

std::string solution_to_yaml(const Solution& solution) {
  check_writable(solution);
  std::string out = "status: " + std::string(to_string(solution.status)) + "\n";
  if (!solution.message.empty()) out += "message: " + format_string(solution.message) + "\n";
  return out + statistics_yaml(solution) + plans_yaml(solution);
}

void write_solution(const std::string& path, const Solution& solution) {
  write_file_atomically(path, solution_to_yaml(solution));
}

}  // namespace cecbs
