#pragma once
// A small seeded generator whose sequence is fixed by this file alone, so seeded runs (vision's
// sample picking, learning's weight initialisation and data splits) are bit-reproducible across
// compilers and standard libraries (std::uniform_*_distribution and std::shuffle are
// implementation-defined).
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace softbench {

// SplitMix64 (Steele, Lea & Flood 2014): 64-bit state, full period, passes BigCrush, trivially seedable.
class SeededRandom {
 public:
  explicit SeededRandom(uint64_t seed) : state_(seed) {}

  uint64_t NextU64() {
    uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }

  // Uniform in [0, 1) with 53 random bits.
  double Uniform01() { return static_cast<double>(NextU64() >> 11) * 0x1.0p-53; }

  // Uniform in [lo, hi).
  double Uniform(double lo, double hi) { return lo + (hi - lo) * Uniform01(); }

  // Uniform integer in [0, n), n > 0, by modulo (bias < n/2^64, irrelevant for data splits).
  uint64_t Below(uint64_t n) { return NextU64() % n; }

  // Uniform index in [0, n), n > 0, from the high 32 bits by Lemire's multiply-shift (bias below 2^-32
  // for n < 2^32). Not the same numbers as Below(n): each seeded caller keeps the one it started with.
  int Index(int n) { return static_cast<int>(((NextU64() >> 32) * static_cast<uint64_t>(n)) >> 32); }

  // Fisher–Yates shuffle (with Below).
  template <typename T>
  void Shuffle(std::vector<T>* v) {
    for (std::size_t i = v->size(); i > 1; --i) std::swap((*v)[i - 1], (*v)[Below(i)]);
  }

 private:
  uint64_t state_;
};

}  // namespace softbench
