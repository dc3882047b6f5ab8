#include "formation/analysis/mt19937_64_block.hpp"

namespace formation {
namespace {
// The parameters of std::mt19937_64 ([rand.predef]).
constexpr std::uint64_t kUpperMask = ~std::uint64_t{0} << 31;  // r = 31
constexpr std::uint64_t kLowerMask = ~kUpperMask;
constexpr std::uint64_t kMatrixA = 0xb5026f5aa96619e9ULL;
constexpr std::uint64_t kInitMultiplier = 6364136223846793005ULL;

inline std::uint64_t twist(std::uint64_t far, std::uint64_t self, std::uint64_t next) {
  const std::uint64_t y = (self & kUpperMask) | (next & kLowerMask);
  return far ^ (y >> 1) ^ ((std::uint64_t{0} - (y & 1u)) & kMatrixA);
}
}  // namespace

Mt19937_64Block::Mt19937_64Block(std::uint64_t seed) {
  state_[0] = seed;
  for (std::size_t i = 1; i < kStateWords; ++i) {
    state_[i] = kInitMultiplier * (state_[i - 1] ^ (state_[i - 1] >> 62)) + i;
  }
}

void Mt19937_64Block::refill() {
  constexpr std::size_t n = kStateWords, m = kShift;
  std::uint64_t* x = state_;
  // The same three ranges as the reference generator: each reads only words that are either not
  // yet rewritten (k + 1, k + m) or rewritten in an earlier range (k + m - n, 0).
  for (std::size_t k = 0; k < n - m; ++k) x[k] = twist(x[k + m], x[k], x[k + 1]);
  for (std::size_t k = n - m; k < n - 1; ++k) x[k] = twist(x[k + m - n], x[k], x[k + 1]);
  x[n - 1] = twist(x[m - 1], x[n - 1], x[0]);
  for (std::size_t k = 0; k < n; ++k) {  // tempering: u, d, s, b, t, c, l of mt19937_64
    std::uint64_t z = x[k];
    z ^= (z >> 29) & 0x5555555555555555ULL;
    z ^= (z << 17) & 0x71d67fffeda60000ULL;
    z ^= (z << 37) & 0xfff7eee000000000ULL;
    z ^= z >> 43;
    block_[k] = z;
  }
  next_ = 0;
}

}  // namespace formation
