// The trainer's dense kernels (plugins/lib/mlp/fixed_order.h): their fast paths give the
// bits of the entry-by-entry definitions (baseline and AVX2 alike, at sizes that cross
// every tile, panel and edge), the factor is a Cholesky factor, matrices that are not
// positive definite are refused, and both products keep their order too.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>

#include <Eigen/Dense>

#include "fixed_order.h"
#include "irl/rng.h"

namespace irl::mlp {
namespace {

const int kSizes[] = {1, 2, 3, 4, 5, 7, 8, 9, 12, 31, 32, 33, 36, 63, 64, 65, 97, 130};

Eigen::MatrixXd random_matrix(int rows, int cols, std::uint64_t seed) {
  Rng rng(seed);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    for (Eigen::Index r = 0; r < m.rows(); ++r) m(r, c) = rng.uniform() * 2 - 1;
  return m;
}

/// M M^T + n/10 I: positive definite, with entries that round in every product.
Eigen::MatrixXd spd(int n, std::uint64_t seed) {
  const Eigen::MatrixXd m = random_matrix(n, n, seed);
  return m * m.transpose() + 0.1 * n * Eigen::MatrixXd::Identity(n, n);
}

std::vector<Isa> fast_paths() {
  std::vector<Isa> paths = {Isa::baseline};
  if (resolved_isa() == Isa::avx2) paths.push_back(Isa::avx2);
  return paths;
}

const char* name(Isa isa) { return isa == Isa::avx2 ? "avx2" : "baseline"; }

/// The lower triangles of a and b hold the same bits.
::testing::AssertionResult same_lower(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  for (Eigen::Index j = 0; j < a.cols(); ++j)
    for (Eigen::Index i = j; i < a.rows(); ++i)
      if (std::memcmp(&a(i, j), &b(i, j), sizeof(double)) != 0)
        return ::testing::AssertionFailure()
               << "entry (" << i << ", " << j << "): " << a(i, j) << " against " << b(i, j)
               << " (difference " << a(i, j) - b(i, j) << ")";
  return ::testing::AssertionSuccess();
}

TEST(FixedOrder, TheReferenceIsACholeskyFactor) {
  for (int n : {1, 5, 64, 130}) {
    const Eigen::MatrixXd a = spd(n, 11 + static_cast<std::uint64_t>(n));
    Eigen::MatrixXd l = a;
    ASSERT_TRUE(cholesky_lower_reference(l.data(), n, n));
    const Eigen::MatrixXd lower = l.triangularView<Eigen::Lower>();
    EXPECT_LT((lower * lower.transpose() - a).norm(), 1e-12 * a.norm()) << n;
    const Eigen::MatrixXd eigen = a.llt().matrixL();
    EXPECT_LT((lower - eigen).norm(), 1e-12 * eigen.norm()) << n;
  }
}

TEST(FixedOrder, FastPathsGiveTheReferenceBitsAtEverySize) {
  for (int n : kSizes)
    for (Isa isa : fast_paths()) {
      // A leading dimension larger than n, as a block of a bigger matrix has.
      const int ld = n + 3;
      Eigen::MatrixXd a = Eigen::MatrixXd::Constant(ld, n, 7.0);
      a.topRows(n) = spd(n, 100 + static_cast<std::uint64_t>(n));
      Eigen::MatrixXd reference = a, fast = a;
      ASSERT_TRUE(cholesky_lower_reference(reference.data(), n, ld));
      ASSERT_TRUE(cholesky_lower(fast.data(), n, ld, isa)) << n << " " << name(isa);
      EXPECT_TRUE(same_lower(fast.topRows(n), reference.topRows(n)))
          << "n " << n << ", " << name(isa);
      // Rows past n (another matrix's, in a block) are not touched.
      EXPECT_EQ(fast.bottomRows(3), Eigen::MatrixXd::Constant(3, n, 7.0)) << n << " " << name(isa);
    }
}

TEST(FixedOrder, RefusesMatricesThatAreNotPositiveDefinite) {
  for (int n : {1, 9, 40, 97})
    for (Isa isa : fast_paths()) {
      // Indefinite: one eigenvalue made negative. Then a NaN on the diagonal.
      Eigen::MatrixXd a = spd(n, 5);
      a(n - 1, n - 1) = -1;
      Eigen::MatrixXd copy = a;
      EXPECT_FALSE(cholesky_lower(copy.data(), n, n, isa)) << n << " " << name(isa);
      copy = a;
      EXPECT_FALSE(cholesky_lower_reference(copy.data(), n, n)) << n;
      copy = spd(n, 6);
      copy(n / 2, n / 2) = std::numeric_limits<double>::quiet_NaN();
      EXPECT_FALSE(cholesky_lower(copy.data(), n, n, isa)) << n << " " << name(isa);
    }
}

TEST(FixedOrder, TheLowerProductKeepsItsOrderOnEveryPath) {
  for (int n : kSizes)
    for (int k : {1, 3, 31})
      for (bool from_zero : {true, false}) {
        const Eigen::MatrixXd x = random_matrix(n, k, 40 + static_cast<std::uint64_t>(n * k));
        const Eigen::MatrixXd c0 = random_matrix(n, n, 41);
        Eigen::MatrixXd reference = c0;
        for (int j = 0; j < n; ++j)
          for (int i = j; i < n; ++i) {
            double s = from_zero ? 0.0 : c0(i, j);
            for (int q = 0; q < k; ++q) s -= x(i, q) * x(j, q);
            reference(i, j) = s;
          }
        for (Isa isa : fast_paths()) {
          Eigen::MatrixXd c = c0;
          subtract_gram_lower(x.data(), n, k, n, c.data(), n, from_zero, isa);
          EXPECT_TRUE(same_lower(c, reference))
              << "n " << n << ", k " << k << ", from_zero " << from_zero << ", " << name(isa);
        }
      }
}

TEST(FixedOrder, TheRectangularProductKeepsItsOrderOnEveryPath) {
  for (int m : {1, 3, 8, 30, 32, 37})
    for (int n : {1, 4, 6, 30})
      for (int k : {0, 1, 5, 64})
        for (bool from_zero : {true, false}) {
          const auto seed = static_cast<std::uint64_t>(m * 1000 + n * 10 + k);
          const Eigen::MatrixXd x = random_matrix(m, k, seed), y = random_matrix(n, k, seed + 1);
          const Eigen::MatrixXd c0 = random_matrix(m, n, seed + 2);
          Eigen::MatrixXd reference(m, n);
          for (int j = 0; j < n; ++j)
            for (int i = 0; i < m; ++i) {
              double s = from_zero ? 0.0 : c0(i, j);
              for (int q = 0; q < k; ++q) s -= x(i, q) * y(j, q);
              reference(i, j) = s;
            }
          for (Isa isa : fast_paths()) {
            Eigen::MatrixXd c = c0;
            subtract_product(x.data(), m, y.data(), n, m, n, k, c.data(), m, from_zero, isa);
            EXPECT_EQ(std::memcmp(c.data(), reference.data(), sizeof(double) * m * n), 0)
                << "m " << m << ", n " << n << ", k " << k << ", from_zero " << from_zero << ", "
                << name(isa) << ": largest difference " << (c - reference).cwiseAbs().maxCoeff();
            if (!from_zero) continue;
            // C = X Y^T: the negation of the product from zero, bit for bit.
            Eigen::MatrixXd plus(m, n);
            multiply_transposed(x.data(), m, y.data(), n, m, n, k, plus.data(), m, isa);
            const Eigen::MatrixXd expected = -reference;
            EXPECT_EQ(std::memcmp(plus.data(), expected.data(), sizeof(double) * m * n), 0)
                << "multiply_transposed, m " << m << ", n " << n << ", k " << k << ", "
                << name(isa);
            if (k > 0) {
              EXPECT_LT((plus - x * y.transpose()).norm(), 1e-12 * (1 + plus.norm()));
            }
          }
        }
}

}  // namespace
}  // namespace irl::mlp
