#include "common/seeded_random.h"

#include <gtest/gtest.h>

namespace softbench {
namespace {

// Seeded runs in vision/ and learning/ are reproducible only while these sequences stay as they are.
TEST(SeededRandomTest, MatchesTheSplitMix64ReferenceSequence) {
  // Vigna's splitmix64.c from state 0.
  SeededRandom r(0);
  EXPECT_EQ(r.NextU64(), 0xE220A8397B1DCDAFull);
  EXPECT_EQ(r.NextU64(), 0x6E789E6AA1B965F4ull);
  EXPECT_EQ(r.NextU64(), 0x06C45D188009454Full);
  EXPECT_EQ(r.NextU64(), 0xF88BB8A8724C81ECull);
}

TEST(SeededRandomTest, IndexAndBelowMapTheSameDrawsDifferently) {
  // The same four draws as above: Index takes the high bits (multiply-shift), Below the remainder.
  SeededRandom a(0), b(0);
  for (int expected : {883, 431, 26, 970}) EXPECT_EQ(a.Index(1000), expected);
  for (uint64_t expected : {535u, 700u, 679u, 444u}) EXPECT_EQ(b.Below(1000), expected);
}

TEST(SeededRandomTest, UniformUsesTheTop53Bits) {
  SeededRandom r(0);
  EXPECT_EQ(r.Uniform01(), static_cast<double>(0xE220A8397B1DCDAFull >> 11) * 0x1.0p-53);
  SeededRandom s(0);
  EXPECT_EQ(s.Uniform(2.0, 4.0), 2.0 + 2.0 * (static_cast<double>(0xE220A8397B1DCDAFull >> 11) * 0x1.0p-53));
}

}  // namespace
}  // namespace softbench
