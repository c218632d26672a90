#pragma once
// A symmetric positive definite band matrix and its Cholesky solve.
// The normal equations of a B-spline fit are banded (a basis function overlaps
// only its p neighbours on each side), so factorising costs O(n b^2) instead of
// the O(n^3) of a dense solve: this is what keeps the bisection on the penalty
// well under a millisecond.

#include <cstddef>
#include <vector>

#include "cecbs/core/geometry.hpp"

namespace cecbs {

class BandedSpdMatrix {
 public:
  // An n x n zero matrix with half-bandwidth b (A(i, j) = 0 for |i - j| > b).
  BandedSpdMatrix(std::size_t n, std::size_t b);

  std::size_t size() const { return n_; }
  std::size_t half_bandwidth() const { return b_; }
  // Lower-triangle access, j <= i <= j + b (not checked: this is the inner loop).
  double& at(std::size_t i, std::size_t j) { return band_[i * (b_ + 1) + (i - j)]; }
  double at(std::size_t i, std::size_t j) const { return band_[i * (b_ + 1) + (i - j)]; }
  // A(i, j) for any i, j (zero outside the band).
  double get(std::size_t i, std::size_t j) const;

  // Solves A X = B in place of B (one planar point per row, B.size() == n) by
  // the band Cholesky A = L L^T, overwriting this matrix with L (so a matrix is
  // solved with once). Throws std::invalid_argument if B.size() != n, and
  // std::runtime_error if A is not numerically positive definite.
  void factor_and_solve(std::vector<Vec2>& rhs);

 private:
  std::size_t n_;
  std::size_t b_;
  std::vector<double> band_;  // row-major: band_[i (b + 1) + k] = A(i, i - k), k = 0..b
};

}  // namespace cecbs
