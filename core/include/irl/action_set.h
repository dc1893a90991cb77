// A set of actions as a bit mask: the affordance bypass removes actions from it,
// learners choose within it. Environments have at most 64 actions.
#pragma once

#include <bit>
#include <cstdint>

namespace irl {

inline constexpr int kMaxActions = 64;

/// Actions 0..n-1 as bits of one word; cheap to copy on the hot path.
class ActionSet final {
 public:
  constexpr ActionSet() = default;
  /// All of the first n actions.
  static constexpr ActionSet first(int n) {
    return ActionSet(n >= 64 ? ~std::uint64_t{0} : (std::uint64_t{1} << n) - 1);
  }
  constexpr bool contains(int a) const { return (bits_ >> a) & 1U; }
  constexpr void remove(int a) { bits_ &= ~(std::uint64_t{1} << a); }
  constexpr int size() const {
#if defined(__x86_64__) && !defined(__POPCNT__)
    // Baseline x86-64 has no POPCNT instruction, and std::popcount becomes a call into
    // libgcc on the learners' hot path; the same count inline, by halves.
    std::uint64_t b = bits_ - ((bits_ >> 1) & 0x5555555555555555ull);
    b = (b & 0x3333333333333333ull) + ((b >> 2) & 0x3333333333333333ull);
    b = (b + (b >> 4)) & 0x0f0f0f0f0f0f0f0full;
    return static_cast<int>((b * 0x0101010101010101ull) >> 56);
#else
    return std::popcount(bits_);
#endif
  }
  constexpr bool empty() const { return bits_ == 0; }
  constexpr std::uint64_t bits() const { return bits_; }
  /// The k-th action in the set (0-based, k < size()).
  constexpr int nth(int k) const {
    std::uint64_t b = bits_;
    for (; k > 0; --k) b &= b - 1;
    return std::countr_zero(b);
  }
  constexpr bool operator==(const ActionSet&) const = default;

 private:
  explicit constexpr ActionSet(std::uint64_t bits) : bits_(bits) {}
  std::uint64_t bits_ = 0;
};

}  // namespace irl
