#include "banded_spd_matrix.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>

namespace cecbs {

BandedSpdMatrix::BandedSpdMatrix(std::size_t n, std::size_t b) : n_(n), b_(b), band_(n * (b + 1), 0.0) {}

double BandedSpdMatrix::get(std::size_t i, std::size_t j) const {
  if (i < j) std::swap(i, j);
  return i - j <= b_ ? at(i, j) : 0.0;
}

void BandedSpdMatrix::factor_and_solve(std::vector<Vec2>& rhs) {
  if (rhs.size() != n_) {
    throw std::invalid_argument("banded Cholesky: " + std::to_string(rhs.size()) +
                                " right-hand sides for size " + std::to_string(n_));
  }
  // Band Cholesky, row by row: L(i, j) = (A(i, j) - sum_k L(i, k) L(j, k)) / L(j, j)
  // with k over the columns both rows share inside the band; L(i, j) replaces
  // A(i, j), which is not read again. The solve is a chain of dependent steps,
  // so the reciprocals of the pivots are kept to multiply by instead of dividing.
  std::vector<double> inv_pivot(n_);
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t k0 = i > b_ ? i - b_ : 0;
    for (std::size_t j = k0; j <= i; ++j) {
      double sum = at(i, j);
      for (std::size_t k = k0; k < j; ++k) sum -= at(i, k) * at(j, k);
      if (j < i) {
        at(i, j) = sum * inv_pivot[j];
      } else if (sum > 0.0 && std::isfinite(sum)) {
        at(i, i) = std::sqrt(sum);
        inv_pivot[i] = 1.0 / at(i, i);
      } else {
        std::ostringstream msg;
        msg << "banded Cholesky: matrix is not positive definite (pivot " << i << " = " << sum << ")";
        throw std::runtime_error(msg.str());
      }
    }
  }
  // Forward substitution L y = rhs, then back substitution L^T x = y.
  for (std::size_t i = 0; i < n_; ++i) {
    const std::size_t k0 = i > b_ ? i - b_ : 0;
    for (std::size_t k = k0; k < i; ++k) rhs[i] -= at(i, k) * rhs[k];
    rhs[i] *= inv_pivot[i];
  }
  for (std::size_t i = n_; i-- > 0;) {
    const std::size_t k1 = std::min(n_ - 1, i + b_);
    for (std::size_t k = i + 1; k <= k1; ++k) rhs[i] -= at(k, i) * rhs[k];
    rhs[i] *= inv_pivot[i];
  }
}

}  // namespace cecbs
