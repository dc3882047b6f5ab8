#pragma once
// The std::mt19937_64 stream (the same numbers for the same seed, tested), generated 312 at a
// time: the state update and the tempering run as plain loops over the whole block, which the
// compiler vectorises, instead of libstdc++'s one number per call. The bootstrap of
// docs/monte-carlo.md draws 10,000 n numbers from it, so that stream is its cost.

#include <cstddef>
#include <cstdint>

namespace formation {

class Mt19937_64Block {
 public:
  static constexpr std::size_t kStateWords = 312;  // n
  static constexpr std::size_t kShift = 156;        // m

  explicit Mt19937_64Block(std::uint64_t seed);

  std::uint64_t operator()() {
    if (next_ == kStateWords) refill();
    return block_[next_++];
  }

 private:
  void refill();

  std::uint64_t state_[kStateWords];
  std::uint64_t block_[kStateWords];  // the tempered outputs of the current state
  std::size_t next_ = kStateWords;
};

/// static_cast<double>(x) without the branch GCC emits for x >= 2^63 (a random sign bit makes it
/// a mispredicted branch every other call): both halves convert exactly, and their sum is the one
/// correctly rounded addition of the exact value, i.e. the same double.
inline double u64_to_double(std::uint64_t x) {
  return static_cast<double>(static_cast<std::int64_t>(x >> 32)) * 0x1p32 +
         static_cast<double>(static_cast<std::int64_t>(x & 0xffffffffu));
}

}  // namespace formation
