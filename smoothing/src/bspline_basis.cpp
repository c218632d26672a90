#include "bspline_basis.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace cecbs {

namespace {
constexpr std::size_t kMaxOrder = static_cast<std::size_t>(kMaxSplineDegree) + 1;

void check_degree(const char* where, int degree) {
  if (degree < 0 || degree > kMaxSplineDegree) {
    std::ostringstream msg;
    msg << where << ": degree must be in [0, " << kMaxSplineDegree << "] (got " << degree << ")";
    throw std::invalid_argument(msg.str());
  }
}
}  // namespace

std::size_t find_span(int degree, std::span<const double> knots, double u) {
  check_degree("find_span", degree);
  if (knots.size() < 2 * static_cast<std::size_t>(degree) + 2) {
    std::ostringstream msg;
    msg << "find_span: " << knots.size() << " knots are too few for degree " << degree;
    throw std::invalid_argument(msg.str());
  }
  const auto p = static_cast<std::size_t>(degree);
  const std::size_t n_ctrl = knots.size() - p - 1;
  const double a = knots[p];
  const double b = knots[n_ctrl];
  if (!(u >= a && u <= b)) {
    std::ostringstream msg;
    msg << "find_span: parameter " << u << " outside the domain [" << a << ", " << b << "]";
    throw std::out_of_range(msg.str());
  }
  // Binary search of A2.1 over u_{p+1} .. u_{n_ctrl-1}: the first knot above u
  // ends the span; none above means the last span (this also handles u == b).
  const auto first = knots.begin() + static_cast<std::ptrdiff_t>(p + 1);
  const auto last = knots.begin() + static_cast<std::ptrdiff_t>(n_ctrl);
  const auto above = std::upper_bound(first, last, u);
  return static_cast<std::size_t>(above - knots.begin()) - 1;
}

void basis_functions(std::size_t span, double u, int degree, std::span<const double> knots,
                     std::span<double> out) {
  check_degree("basis_functions", degree);
  const auto p = static_cast<std::size_t>(degree);
  if (out.size() != p + 1) throw std::invalid_argument("basis_functions: out must hold degree + 1 values");
  std::array<double, kMaxOrder> left{};
  std::array<double, kMaxOrder> right{};
  out[0] = 1.0;
  // A2.2: raise the degree one step at a time; on a non-empty span the
  // denominators u_{i+r+1} - u_{i+1-j+r} are >= u_{i+1} - u_i > 0.
  for (std::size_t j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (std::size_t r = 0; r < j; ++r) {
      const double temp = out[r] / (right[r + 1] + left[j - r]);
      out[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    out[j] = saved;
  }
}

namespace {
using Table = std::array<std::array<double, kMaxOrder>, kMaxOrder>;

// The triangular table of A2.3: ndu[r][j] (r <= j) holds N_{span-j+r, j}(u),
// ndu[j][r] (r < j) the knot differences used as denominators.
Table basis_table(std::size_t span, double u, std::size_t p, std::span<const double> knots) {
  Table ndu{};
  std::array<double, kMaxOrder> left{};
  std::array<double, kMaxOrder> right{};
  ndu[0][0] = 1.0;
  for (std::size_t j = 1; j <= p; ++j) {
    left[j] = u - knots[span + 1 - j];
    right[j] = knots[span + j] - u;
    double saved = 0.0;
    for (std::size_t r = 0; r < j; ++r) {
      ndu[j][r] = right[r + 1] + left[j - r];
      const double temp = ndu[r][j - 1] / ndu[j][r];
      ndu[r][j] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    ndu[j][j] = saved;
  }
  return ndu;
}

// Derivatives 1..order of N_{span-p+r, p} into column r of ders: eq. 2.9 applied
// repeatedly, with the coefficients a_{k,j} of A2.3 kept in two alternating rows.
void derivatives_of(const Table& ndu, int p, int r, int order, BasisDerivatives& ders) {
  Table a{};
  int s1 = 0;
  int s2 = 1;
  a[0][0] = 1.0;
  for (int k = 1; k <= order; ++k) {
    double d = 0.0;
    const int rk = r - k;
    const int pk = p - k;
    if (r >= k) {
      a[s2][0] = a[s1][0] / ndu[pk + 1][rk];
      d = a[s2][0] * ndu[rk][pk];
    }
    const int j1 = rk >= -1 ? 1 : -rk;
    const int j2 = r - 1 <= pk ? k - 1 : p - r;
    for (int j = j1; j <= j2; ++j) {
      a[s2][j] = (a[s1][j] - a[s1][j - 1]) / ndu[pk + 1][rk + j];
      d += a[s2][j] * ndu[rk + j][pk];
    }
    if (r <= pk) {
      a[s2][k] = -a[s1][k - 1] / ndu[pk + 1][r];
      d += a[s2][k] * ndu[r][pk];
    }
    ders(k, r) = d;
    std::swap(s1, s2);
  }
}
}  // namespace

BasisDerivatives basis_function_derivatives(std::size_t span, double u, int degree, int order,
                                            std::span<const double> knots) {
  check_degree("basis_function_derivatives", degree);
  if (order < 0 || order > degree) {
    std::ostringstream msg;
    msg << "basis_function_derivatives: order must be in [0, " << degree << "] (got " << order << ")";
    throw std::invalid_argument(msg.str());
  }
  const auto p = static_cast<std::size_t>(degree);
  const Table ndu = basis_table(span, u, p, knots);
  BasisDerivatives ders(order + 1, degree + 1);
  for (std::size_t j = 0; j <= p; ++j) ders(0, static_cast<Eigen::Index>(j)) = ndu[j][p];
  for (int r = 0; r <= degree; ++r) derivatives_of(ndu, degree, r, order, ders);
  // The factor p! / (p - k)! of eq. 2.10.
  double factor = degree;
  for (int k = 1; k <= order; ++k) {
    ders.row(k) *= factor;
    factor *= degree - k;
  }
  return ders;
}

}  // namespace cecbs
