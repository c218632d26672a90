#include "knot_vector.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace cecbs {

namespace {
[[noreturn]] void bad(const std::string& where, const std::string& why) {
  throw std::invalid_argument(where + ": " + why);
}

void check_counts(const char* where, std::size_t n_ctrl, int degree) {
  if (degree < 1) bad(where, "degree must be >= 1 (got " + std::to_string(degree) + ")");
  if (n_ctrl < static_cast<std::size_t>(degree) + 1) {
    bad(where, "degree " + std::to_string(degree) + " needs at least " + std::to_string(degree + 1) +
                   " control points (got " + std::to_string(n_ctrl) + ")");
  }
}

void check_params(const char* where, const std::vector<double>& params) {
  if (params.empty() || params.front() != 0.0 || params.back() != 1.0) {
    bad(where, "parameters must run from 0 to 1");
  }
  for (std::size_t k = 1; k < params.size(); ++k) {
    if (!(params[k] >= params[k - 1])) bad(where, "parameters decrease at index " + std::to_string(k));
  }
}

// p + 1 zeros, then the interior knots, then p + 1 ones.
std::vector<double> clamped(const std::vector<double>& interior, int degree) {
  std::vector<double> knots(static_cast<std::size_t>(degree) + 1, 0.0);
  knots.insert(knots.end(), interior.begin(), interior.end());
  knots.insert(knots.end(), static_cast<std::size_t>(degree) + 1, 1.0);
  return knots;
}
}  // namespace

std::vector<double> chord_length_parameters(const std::vector<Vec2>& points) {
  if (points.size() < 2) {
    bad("chord_length_parameters", "needs at least 2 points (got " + std::to_string(points.size()) + ")");
  }
  std::vector<double> params(points.size(), 0.0);
  for (std::size_t k = 1; k < points.size(); ++k) {
    params[k] = params[k - 1] + (points[k] - points[k - 1]).norm();
  }
  const double total = params.back();
  if (!(total > 0.0) || !std::isfinite(total)) {
    std::ostringstream msg;
    msg << "total chord length must be finite and > 0 (got " << total << ")";
    bad("chord_length_parameters", msg.str());
  }
  for (double& u : params) u /= total;
  params.back() = 1.0;  // exact, whatever the rounding of the division
  return params;
}

std::vector<double> uniform_knots(std::size_t n_ctrl, int degree) {
  check_counts("uniform_knots", n_ctrl, degree);
  const std::size_t spans = n_ctrl - static_cast<std::size_t>(degree);
  std::vector<double> interior;
  for (std::size_t j = 1; j < spans; ++j) {
    interior.push_back(static_cast<double>(j) / static_cast<double>(spans));
  }
  return clamped(interior, degree);
}

std::vector<double> averaged_knots(const std::vector<double>& params, int degree) {
  check_counts("averaged_knots", params.size(), degree);
  check_params("averaged_knots", params);
  const auto p = static_cast<std::size_t>(degree);
  std::vector<double> interior;
  for (std::size_t j = 1; j + p < params.size(); ++j) {
    double sum = 0.0;
    for (std::size_t i = j; i < j + p; ++i) sum += params[i];
    interior.push_back(sum / static_cast<double>(p));
  }
  return clamped(interior, degree);
}

std::vector<double> approximation_knots(const std::vector<double>& params, std::size_t n_ctrl, int degree) {
  check_counts("approximation_knots", n_ctrl, degree);
  check_params("approximation_knots", params);
  if (params.size() <= n_ctrl) {
    bad("approximation_knots", "needs more data points (" + std::to_string(params.size()) +
                                   ") than control points (" + std::to_string(n_ctrl) + ")");
  }
  const std::size_t spans = n_ctrl - static_cast<std::size_t>(degree);
  const double d = static_cast<double>(params.size()) / static_cast<double>(spans);
  std::vector<double> interior;
  for (std::size_t j = 1; j < spans; ++j) {
    const double jd = static_cast<double>(j) * d;
    const auto i = static_cast<std::size_t>(jd);
    const double alpha = jd - static_cast<double>(i);
    interior.push_back((1.0 - alpha) * params[i - 1] + alpha * params[i]);
  }
  return clamped(interior, degree);
}

}  // namespace cecbs
