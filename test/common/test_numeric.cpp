// Numeric.h: SplitMix64 gives the published stream, the unit draw stays in [0, 1), degrees and
// radians invert each other in the order of operations the code relied on, a usable setting
// is > 0 and finite, and a component copy copies the first n.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "Numeric.h"

namespace siftvs::detail
{
namespace
{

TEST(Numeric, SplitMix64GivesThePublishedStream)
{
  // SplitMix64 seeded with 0: its outputs are splitMix64(k * golden gamma), k = 0, 1, ...
  EXPECT_EQ(splitMix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitMix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
  EXPECT_NE(splitMix64(1), splitMix64(2));
}

TEST(Numeric, UnitDrawIsInTheHalfOpenInterval)
{
  EXPECT_EQ(unitFrom53Bits(0), 0.0);
  EXPECT_LT(unitFrom53Bits(std::numeric_limits<std::uint64_t>::max()), 1.0);
  EXPECT_EQ(unitFrom53Bits(std::uint64_t{1} << 63), 0.5);
}

TEST(Numeric, DegreesAndRadiansKeepTheOrderOfOperations)
{
  EXPECT_EQ(kPi, M_PI);
  for (double deg : {-120.0, -0.5, 0.1, 1.0, 10.0, 57.3, 180.0}) {
    EXPECT_EQ(radians(deg), deg * M_PI / 180.0); // bit-identical to the expressions it replaced
    const double rad = radians(deg);
    EXPECT_EQ(degrees(rad), rad * 180.0 / M_PI);
    EXPECT_NEAR(degrees(radians(deg)), deg, 1e-12);
  }
  EXPECT_DOUBLE_EQ(kDegPerRad, 180.0 / M_PI);
}

TEST(Numeric, AUsableSettingIsPositiveAndFinite)
{
  EXPECT_TRUE(isPositiveFinite(1e-300));
  EXPECT_TRUE(isPositiveFinite(2.0f));
  EXPECT_FALSE(isPositiveFinite(0.0));
  EXPECT_FALSE(isPositiveFinite(-1.0));
  EXPECT_FALSE(isPositiveFinite(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(isPositiveFinite(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(isPositiveFinite(std::numeric_limits<float>::quiet_NaN()));
}

TEST(Numeric, CopyComponentsCopiesTheFirstNAndNoMore)
{
  const std::array<double, 6> from = {1, 2, 3, 4, 5, 6};
  std::vector<double> to(6, -1.0);
  copyComponents(to, from, 4);
  EXPECT_EQ(to, (std::vector<double>{1, 2, 3, 4, -1, -1}));
  copyComponents(to, from);
  EXPECT_EQ(to, (std::vector<double>{1, 2, 3, 4, 5, 6}));
}

} // namespace
} // namespace siftvs::detail
