// The two kernels of the line-distortion pair loop (portable Eigen packets, AVX2 + FMA where the
// CPU has it) give the same sums and gradients, including coincident pairs and row tails, over all
// pairs and over the bands of a ring selection; and the band is the set of pairs it claims.
#include "LineDistortionPairs.h"

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace siftvs::detail
{
namespace
{

constexpr double kKernelTolerance = 1e-12; // relative: the kernels differ only in summation order and FMA

// runs a kernel on the band (rows, band) of the given points and returns sums then gradients in one vector
template <typename Kernel>
std::vector<double> run(Kernel kernel, long rows, long band, const std::vector<double> &px,
                        const std::vector<double> &py, const std::vector<double> &qx, const std::vector<double> &qy)
{
  const std::size_t n = px.size();
  std::vector<double> g(6 * n, 0.0);
  PairSums sums;
  kernel(rows, static_cast<long>(n), band, px.data(), py.data(), qx.data(), qy.data(),
         PairGradients{&g[0], &g[n], &g[2 * n], &g[3 * n], &g[4 * n], &g[5 * n]}, sums);
  std::vector<double> out = {sums.length,        sums.alpha,        sums.beta,
                             sums.desiredLength, sums.desiredAlpha, sums.desiredBeta};
  out.insert(out.end(), g.begin(), g.end());
  return out;
}

// random points in [-0.4, 0.4]^2, current and desired, with a coincident pair (1, 3) in both views
struct Points
{
  std::vector<double> px, py, qx, qy;
};
Points randomPoints(std::size_t n, std::mt19937 &rng)
{
  std::uniform_real_distribution<double> u(-0.4, 0.4);
  Points p{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  for (std::size_t i = 0; i < n; ++i) {
    p.px[i] = u(rng);
    p.py[i] = u(rng);
    p.qx[i] = u(rng);
    p.qy[i] = u(rng);
  }
  if (n > 4) {
    p.px[3] = p.px[1];
    p.py[3] = p.py[1];
    p.qx[3] = p.qx[1];
    p.qy[3] = p.qy[1];
  }
  return p;
}

// expects two kernel outputs equal to kKernelTolerance relative to the largest entry
void expectSame(const std::vector<double> &a, const std::vector<double> &b, const std::string &what)
{
  ASSERT_EQ(a.size(), b.size()) << what;
  double scale = 1.0;
  for (double v : a) {
    scale = std::max(scale, std::abs(v));
  }
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_TRUE(std::isfinite(b[k])) << what << " entry " << k;
    EXPECT_NEAR(a[k], b[k], kKernelTolerance * scale) << what << " entry " << k;
  }
}

TEST(LineDistortionPairs, KernelsAgree)
{
  if (!haveAvx2Fma()) {
    GTEST_SKIP() << "no AVX2 + FMA on this CPU: only the portable kernel runs";
  }
  std::mt19937 rng(3);
  for (std::size_t n : {2u, 3u, 5u, 9u, 17u, 64u, 301u}) { // tails of every length
    const Points p = randomPoints(n, rng);
    const long m = static_cast<long>(n);
    expectSame(run(accumulatePairsPortable, m, m, p.px, p.py, p.qx, p.qy),
               run(accumulatePairsAvx2, m, m, p.px, p.py, p.qx, p.qy), "all pairs, n " + std::to_string(n));
    for (long band : {1L, 3L, 4L, 7L, 8L, 9L, 16L, 33L}) { // ring bands on n - band rows of a padded array
      if (band < m) {
        expectSame(run(accumulatePairsPortable, m - band, band, p.px, p.py, p.qx, p.qy),
                   run(accumulatePairsAvx2, m - band, band, p.px, p.py, p.qx, p.qy),
                   "band " + std::to_string(band) + ", n " + std::to_string(n));
      }
    }
  }
}

TEST(LineDistortionPairs, BandIsThePairsItClaims)
{
  // the kernel's sums over the band (rows, band) equal a plain sum over its pairs, and each kernel
  // zeroes nothing it was not given: gradients of points outside the band stay 0
  std::mt19937 rng(5);
  const std::size_t n = 40;
  const Points p = randomPoints(n, rng);
  const long rows = 30, band = 6;
  double length = 0.0, alpha = 0.0, desiredBeta = 0.0;
  for (long i = 0; i < rows; ++i) {
    for (long j = i + 1; j <= std::min(i + band, static_cast<long>(n) - 1); ++j) {
      const double l = std::hypot(p.px[j] - p.px[i], p.py[j] - p.py[i]);
      length += l;
      alpha += -(p.qy[i] + p.qy[j]) * l;
      desiredBeta += -(p.qx[i] + p.qx[j]) * std::hypot(p.qx[j] - p.qx[i], p.qy[j] - p.qy[i]);
    }
  }
  for (auto kernel : {accumulatePairsPortable, accumulatePairsAvx2}) {
    if (kernel == accumulatePairsAvx2 && !haveAvx2Fma()) {
      continue;
    }
    const std::vector<double> out = run(kernel, rows, band, p.px, p.py, p.qx, p.qy);
    EXPECT_NEAR(out[0], length, kKernelTolerance * length);
    EXPECT_NEAR(out[1], alpha, kKernelTolerance * length);
    EXPECT_NEAR(out[5], desiredBeta, kKernelTolerance * length);
    // lx of point 37 (beyond row 29 + band 6 = 35) is untouched
    EXPECT_EQ(out[6 + 4 * n + 37], 0.0);
  }
}

} // namespace
} // namespace siftvs::detail
