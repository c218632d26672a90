#pragma once
// B-spline basis functions on a knot vector U = {u_0, ..., u_m} (The NURBS Book,
// Piegl & Tiller, 2nd ed., ch. 2). Our own implementation; Eigen's unsupported
// Splines module is not used.
//
// Conventions: a basis of degree p on m + 1 knots has n_ctrl = m - p basis functions
// N_{0,p} .. N_{n_ctrl-1,p}. The domain is [u_p, u_{n_ctrl}]. The functions here
// take the knots as a span and do not validate the whole vector (BSplineCurve
// does that once); they only check what they index.

#include <Eigen/Core>
#include <cstddef>
#include <span>

namespace cecbs {

// Largest degree supported, so that per-point work uses fixed-size buffers and
// never allocates. 7 is far above what path smoothing needs (3).
inline constexpr int kMaxSplineDegree = 7;

// ders(k, j) = k-th derivative of N_{span-p+j, p} at u (k = 0 is the value).
using BasisDerivatives = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor,
                                       kMaxSplineDegree + 1, kMaxSplineDegree + 1>;

// FindSpan (A2.1): the knot span index i with u_i <= u < u_{i+1}, i in
// [p, n_ctrl - 1]; u equal to the domain end maps to the last non-empty span so
// the closed domain is covered. Requires knots.size() >= 2p + 2.
// Throws std::out_of_range if u is NaN or outside [u_p, u_{n_ctrl}].
std::size_t find_span(int degree, std::span<const double> knots, double u);

// BasisFuns (A2.2), the triangular form of the Cox-de Boor recursion (eq. 2.5):
// writes N_{span-p+j, p}(u), j = 0..p, to out (out.size() must be p + 1). The
// values are non-negative and sum to 1 on the domain (partition of unity, P2.4).
void basis_functions(std::size_t span, double u, int degree, std::span<const double> knots,
                     std::span<double> out);

// DersBasisFuns (A2.3): the values and derivatives up to `order` of the p + 1
// non-zero basis functions at u (eq. 2.9 evaluated in the triangular table);
// the result has order + 1 rows and p + 1 columns. Derivatives above p are zero
// on a degree-p piece, so `order` must be in [0, p]; throws std::invalid_argument
// otherwise.
BasisDerivatives basis_function_derivatives(std::size_t span, double u, int degree, int order,
                                            std::span<const double> knots);

}  // namespace cecbs
