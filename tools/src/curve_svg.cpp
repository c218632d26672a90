#include "cecbs/tools/curve_svg.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "cecbs/formats/atomic_write.hpp"
#include "cecbs/tools/svg_render.hpp"

namespace cecbs::tools {

namespace {

constexpr double kWidth = 640;
constexpr double kHeight = 400;
constexpr double kLeft = 80;  // room for the y tick labels
constexpr double kRight = 20;
constexpr double kTop = 30;
constexpr double kBottom = 50;  // room for the x tick labels and the axis name

// Ticks at multiples of 1, 2 or 5 x 10^k, about `count` of them over [lo, hi].
std::vector<double> round_ticks(double lo, double hi, int count) {
  const double raw = (hi - lo) / count;
  const double power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * power;
  for (double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  std::vector<double> out;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step) out.push_back(v);
  return out;
}

std::string label(double v) {
  std::ostringstream s;
  s << (std::abs(v) < 1e-12 ? 0.0 : v);
  return s.str();
}

struct Axes {
  double t_max, c_lo, c_hi;
  double x(double t) const { return kLeft + (kWidth - kLeft - kRight) * t / t_max; }
  double y(double c) const {
    return kHeight - kBottom - (kHeight - kTop - kBottom) * (c - c_lo) / (c_hi - c_lo);
  }
};

}  // namespace

std::string render_curve_svg(const Solution& solution) {
  const std::vector<CostPoint>& curve = solution.cost_curve;
  if (curve.empty())
    throw std::invalid_argument("the solution has no cost curve: it was not solved with --anytime");
  const std::optional<double> bound = solution.counter("lower_bound");
  const double t_end = std::max(solution.runtime_s, curve.back().time_s);
  double lo = curve.back().sum_of_costs;
  double hi = curve.front().sum_of_costs;
  if (bound && std::isfinite(*bound)) lo = std::min(lo, *bound);
  const double pad = std::max(1e-9, 0.05 * (hi - lo > 0 ? hi - lo : std::max(1.0, std::abs(hi))));
  const Axes a{t_end > 0 ? t_end : 1.0, lo - pad, hi + pad};

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << kHeight
      << "\" viewBox=\"0 0 " << kWidth << ' ' << kHeight
      << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
      << "<title>sum of costs over time</title>\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  // Axes and ticks.
  const double x0 = a.x(0), y0 = kHeight - kBottom;
  svg << "<g class=\"axes\" stroke=\"black\">\n"
      << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << kWidth - kRight << "\" y2=\"" << y0
      << "\"/>\n"
      << "<line x1=\"" << x0 << "\" y1=\"" << y0 << "\" x2=\"" << x0 << "\" y2=\"" << kTop << "\"/>\n";
  for (double t : round_ticks(0, a.t_max, 6))
    svg << "<line x1=\"" << a.x(t) << "\" y1=\"" << y0 << "\" x2=\"" << a.x(t) << "\" y2=\"" << y0 + 5
        << "\"/>\n"
        << "<text stroke=\"none\" x=\"" << a.x(t) << "\" y=\"" << y0 + 18 << "\" text-anchor=\"middle\">"
        << label(t) << "</text>\n";
  for (double c : round_ticks(a.c_lo, a.c_hi, 5))
    svg << "<line x1=\"" << x0 - 5 << "\" y1=\"" << a.y(c) << "\" x2=\"" << x0 << "\" y2=\"" << a.y(c)
        << "\"/>\n"
        << "<text stroke=\"none\" x=\"" << x0 - 8 << "\" y=\"" << a.y(c) + 4 << "\" text-anchor=\"end\">"
        << label(c) << "</text>\n";
  svg << "</g>\n"
      << "<text x=\"" << (x0 + kWidth - kRight) / 2 << "\" y=\"" << kHeight - 10
      << "\" text-anchor=\"middle\">time [s]</text>\n"
      << "<text x=\"15\" y=\"" << (kTop + y0) / 2 << "\" text-anchor=\"middle\" transform=\"rotate(-90 15 "
      << (kTop + y0) / 2 << ")\">sum of costs</text>\n";
  if (bound && std::isfinite(*bound))
    svg << "<line class=\"lower-bound\" x1=\"" << x0 << "\" y1=\"" << a.y(*bound) << "\" x2=\""
        << a.x(a.t_max) << "\" y2=\"" << a.y(*bound) << "\" stroke=\"grey\" stroke-dasharray=\"6 4\"/>\n"
        << "<text x=\"" << a.x(a.t_max) << "\" y=\"" << a.y(*bound) - 4
        << "\" text-anchor=\"end\" fill=\"grey\">lower bound " << label(*bound) << "</text>\n";
  // The plan's cost holds from one improvement to the next: a step line.
  svg << "<polyline class=\"curve\" fill=\"none\" stroke=\"" << agent_colour(0)
      << "\" stroke-width=\"2\" points=\"";
  for (std::size_t k = 0; k < curve.size(); ++k) {
    if (k > 0) svg << a.x(curve[k].time_s) << ',' << a.y(curve[k - 1].sum_of_costs) << ' ';
    svg << a.x(curve[k].time_s) << ',' << a.y(curve[k].sum_of_costs) << ' ';
  }
  svg << a.x(a.t_max) << ',' << a.y(curve.back().sum_of_costs) << "\"/>\n";
  for (const CostPoint& p : curve)
    svg << "<circle class=\"improvement\" cx=\"" << a.x(p.time_s) << "\" cy=\"" << a.y(p.sum_of_costs)
        << "\" r=\"3\" fill=\"" << agent_colour(0) << "\"/>\n";
  svg << "</svg>\n";
  return svg.str();
}

void write_curve_svg(const std::string& path, const Solution& solution) {
  write_file_atomically(path, render_curve_svg(solution));
}

}  // namespace cecbs::tools
