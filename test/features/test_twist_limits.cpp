// saturateTwist: one factor for the whole twist, both limits respected, bad input rejected.
#include <siftvs/TwistLimits.h>

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>

namespace siftvs
{
namespace
{

TEST(TwistLimits, KeepsTheDirectionAndBothLimits)
{
  vpColVector v(6);
  v[0] = 0.3;
  v[1] = -0.4; // |linear| = 0.5
  v[5] = 2.0;  // |angular| = 2
  const vpColVector original = v;
  const double factor = saturateTwist(v, 0.25, 0.5);
  EXPECT_DOUBLE_EQ(factor, 0.25); // the angular limit binds harder
  for (unsigned int i = 0; i < 6; ++i) {
    EXPECT_DOUBLE_EQ(v[i], 0.25 * original[i]);
  }
  vpColVector small(6, 1e-3);
  EXPECT_DOUBLE_EQ(saturateTwist(small, 1.0, 1.0), 1.0);
  EXPECT_DOUBLE_EQ(small[2], 1e-3);
}

TEST(TwistLimits, RejectsNonFiniteAndBadArguments)
{
  vpColVector v(6, 0.0);
  v[3] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(saturateTwist(v, 1.0, 1.0), Exception);
  vpColVector w(6, 0.0);
  w[0] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(saturateTwist(w, 1.0, 1.0), Exception);
  vpColVector three(3, 0.0);
  EXPECT_THROW(saturateTwist(three, 1.0, 1.0), Exception);
  vpColVector ok(6, 0.0);
  EXPECT_THROW(saturateTwist(ok, 0.0, 1.0), Exception);
}

} // namespace
} // namespace siftvs
