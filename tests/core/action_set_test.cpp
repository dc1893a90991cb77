// ActionSet, the learners' allowed actions: its count (inline by halves on baseline
// x86-64, std::popcount elsewhere) and its k-th member on masks of every density.
#include "irl/action_set.h"

#include <gtest/gtest.h>

#include "irl/rng.h"

namespace irl {
namespace {

/// The set of the actions whose bits are set in `mask`.
ActionSet from_mask(std::uint64_t mask) {
  ActionSet s = ActionSet::first(64);
  for (int a = 0; a < 64; ++a)
    if (!((mask >> a) & 1U)) s.remove(a);
  return s;
}

TEST(ActionSet, SizeAndNthAgreeWithCountingBitByBit) {
  Rng rng(17);
  std::vector<std::uint64_t> masks = {0, 1, ~std::uint64_t{0}, std::uint64_t{1} << 63,
                                      0x5555555555555555ull, 0xaaaaaaaaaaaaaaaaull};
  for (int n = 0; n <= 64; ++n) masks.push_back(ActionSet::first(n).bits());
  for (int i = 0; i < 2000; ++i) {
    // Sparse, dense and in between: and-ing or or-ing random words.
    std::uint64_t m = rng.next();
    for (int j = 0; j < i % 4; ++j) m = (i % 8 < 4) ? (m & rng.next()) : (m | rng.next());
    masks.push_back(m);
  }
  for (std::uint64_t m : masks) {
    const ActionSet s = from_mask(m);
    ASSERT_EQ(s.bits(), m);
    int count = 0;
    for (int a = 0; a < 64; ++a) {
      if (!s.contains(a)) continue;
      EXPECT_EQ(s.nth(count), a) << std::hex << m;
      ++count;
    }
    EXPECT_EQ(s.size(), count) << std::hex << m;
    EXPECT_EQ(s.empty(), count == 0);
  }
  static_assert(ActionSet::first(64).size() == 64 && ActionSet::first(7).size() == 7);
}

}  // namespace
}  // namespace irl
