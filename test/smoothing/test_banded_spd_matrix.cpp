// The band Cholesky solve against Eigen's dense LLT.
#include <catch2/catch.hpp>

#include <Eigen/Cholesky>

#include "cecbs/core/random.hpp"

#include "banded_spd_matrix.hpp"

using namespace cecbs;

TEST_CASE("band Cholesky solves like a dense Cholesky", "[banded]") {
  Rng rng(21);
  for (std::size_t n : {1, 2, 5, 40}) {
    for (std::size_t b : {0, 1, 3, 6}) {
      // Symmetric with off-diagonals in [-1, 1] and a diagonal above 2b: strictly
      // diagonally dominant, hence positive definite.
      BandedSpdMatrix a(n, b);
      Eigen::MatrixXd dense =
          Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = i > b ? i - b : 0; j < i; ++j) {
          const double v = uniform(rng, -1, 1);
          a.at(i, j) = v;
          dense(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = v;
          dense(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(i)) = v;
        }
      }
      for (std::size_t i = 0; i < n; ++i) {
        const double d = 2.0 * static_cast<double>(b) + uniform(rng, 0.5, 1.5);
        a.at(i, i) = d;
        dense(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) = d;
      }
      for (std::size_t i = 0; i < n; ++i) {
        for (std::size_t j = 0; j < n; ++j) {
          CHECK(a.get(i, j) == dense(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)));
        }
      }
      Eigen::MatrixX2d dense_rhs(static_cast<Eigen::Index>(n), 2);
      std::vector<Vec2> rhs;
      for (std::size_t i = 0; i < n; ++i) {
        rhs.emplace_back(uniform(rng, -1, 1), uniform(rng, -1, 1));
        dense_rhs.row(static_cast<Eigen::Index>(i)) = rhs.back().transpose();
      }
      const Eigen::MatrixX2d expected = dense.llt().solve(dense_rhs);
      a.factor_and_solve(rhs);
      for (std::size_t i = 0; i < n; ++i) {
        CHECK((rhs[i] - expected.row(static_cast<Eigen::Index>(i)).transpose()).norm() <=
              1e-12 * (1.0 + expected.norm()));
      }
    }
  }
}

TEST_CASE("band Cholesky refuses a matrix that is not positive definite", "[banded]") {
  BandedSpdMatrix a(3, 1);
  a.at(0, 0) = 1.0;
  a.at(1, 0) = 2.0;  // [[1, 2], [2, 1]] has a negative eigenvalue
  a.at(1, 1) = 1.0;
  a.at(2, 2) = 1.0;
  std::vector<Vec2> rhs(3, Vec2(1, 1));
  CHECK_THROWS_WITH(a.factor_and_solve(rhs),
                    "banded Cholesky: matrix is not positive definite (pivot 1 = -3)");
  std::vector<Vec2> short_rhs(2, Vec2(1, 1));
  CHECK_THROWS_WITH(a.factor_and_solve(short_rhs), "banded Cholesky: 2 right-hand sides for size 3");
}
