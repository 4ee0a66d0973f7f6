// Test support for the simulator tests: comparison of homogeneous matrices.
#ifndef SIFTVS_TEST_SIM_POSECOMPARE_H
#define SIFTVS_TEST_SIM_POSECOMPARE_H

#include <algorithm>
#include <cmath>

#include <visp3/core/vpHomogeneousMatrix.h>

namespace siftvs::sim::test
{

// largest absolute entry of A - B
inline double maxDiff(const vpHomogeneousMatrix &A, const vpHomogeneousMatrix &B)
{
  double e = 0.0;
  for (unsigned int r = 0; r < 4; ++r) {
    for (unsigned int c = 0; c < 4; ++c) {
      e = std::max(e, std::fabs(A[r][c] - B[r][c]));
    }
  }
  return e;
}

} // namespace siftvs::sim::test

#endif
