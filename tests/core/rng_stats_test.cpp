// Random streams and the statistics of the result files.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "irl/rng.h"
#include "util/stats.h"

namespace irl {
namespace {

TEST(Rng, BelowIsUniform) {
  Rng rng(42);
  std::vector<int> counts(7, 0);
  const int n = 700000;
  for (int i = 0; i < n; ++i) ++counts[rng.below(7)];
  for (int c : counts) EXPECT_NEAR(c, n / 7, 1500);
}

TEST(Rng, UniformIsInTheUnitInterval) {
  Rng rng(1);
  double sum = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = rng.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000, 0.5, 0.005);
}

TEST(Rng, DerivedSeedsDifferPerAgentAndStream) {
  EXPECT_NE(derive_seed(1, 2, 3, 4), derive_seed(1, 2, 4, 4));
  EXPECT_NE(derive_seed(1, 2, 3, 4), derive_seed(1, 2, 3, 5));
  EXPECT_NE(derive_seed(1, 2, 3, 4), derive_seed(2, 2, 3, 4));
  EXPECT_EQ(derive_seed(1, 2, 3, 4), derive_seed(1, 2, 3, 4));
  Rng a(derive_seed(1, 2, 3)), b(derive_seed(1, 2, 3));
  for (int i = 0; i < 10; ++i) EXPECT_EQ(a.next(), b.next());
}

TEST(Stats, StudentQuantiles) {
  EXPECT_NEAR(t_quantile_975(1), 12.7062, 1e-4);
  EXPECT_NEAR(t_quantile_975(10), 2.2281, 1e-3);
  EXPECT_NEAR(t_quantile_975(99), 1.9842, 1e-3);
  EXPECT_NEAR(t_quantile_975(100000), 1.96, 1e-3);
}

TEST(Stats, MeanAndConfidenceInterval) {
  const std::vector<double> v{1, 2, 3, 4, 5};
  const MeanCi m = mean_ci(v);
  EXPECT_DOUBLE_EQ(m.mean, 3);
  EXPECT_NEAR(m.std, std::sqrt(2.5), 1e-12);
  EXPECT_NEAR(m.high - m.mean, 2.7764 * std::sqrt(2.5) / std::sqrt(5.0), 1e-4);
  EXPECT_NEAR(m.mean - m.low, m.high - m.mean, 1e-12);
  const std::vector<double> one{7};
  EXPECT_DOUBLE_EQ(mean_ci(one).low, 7);
}

}  // namespace
}  // namespace irl
