// Input validation shared by every feature: counts, finite fields, positive scales, magnitudes a
// camera can produce, and depth planes whose inverse depth is positive and finite at every keypoint.
// The magnitude and overflow cases were found by fuzz_features (a plane of 1e300 at keypoints of
// 1e300 gave an infinite interaction matrix).
#include <limits>

#include <gtest/gtest.h>

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/Exception.h>
#include <siftvs/FeatureWeightedCentroid.h>

#include "CorrespondenceChecks.h"

namespace siftvs
{
namespace
{

Correspondence sample(double x, double y)
{
  return Correspondence{SiftPoint{x, y, 0.01, 0.3}, SiftPoint{x + 0.01, y - 0.02, 0.011, 0.2}};
}

Correspondences square() { return {sample(-0.1, -0.1), sample(0.1, -0.1), sample(0.1, 0.1), sample(-0.1, 0.12)}; }

// the message of the check's exception, or "none"
std::string reasonOf(const Correspondence &c)
{
  try {
    checkCorrespondence(c, 7, "test");
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidValue);
    return e.what();
  }
  return "none";
}

TEST(CorrespondenceChecks, AcceptsACameraKeypoint) { EXPECT_EQ(reasonOf(sample(0.3, -0.2)), "none"); }

TEST(CorrespondenceChecks, RefusesNonFiniteFieldsNamingTheIndex)
{
  Correspondence c = sample(0.1, 0.1);
  c.desired.angle = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(reasonOf(c).find("correspondence 7 has a NaN or infinite field"), std::string::npos);
}

TEST(CorrespondenceChecks, RefusesNonPositiveScales)
{
  Correspondence c = sample(0.1, 0.1);
  c.current.scale = 0.0;
  EXPECT_NE(reasonOf(c).find("non-positive scale"), std::string::npos);
}

// fuzz_features: a desired scale of 1.5e-154 made a scale ratio, then its square, infinite
TEST(CorrespondenceChecks, RefusesScalesNoCameraProduces)
{
  Correspondence c = sample(0.1, 0.1);
  c.desired.scale = 1.49167e-154;
  EXPECT_NE(reasonOf(c).find("scale below 1e-6"), std::string::npos);
  c.desired.scale = kMinKeypointScale; // the bound itself is accepted
  EXPECT_EQ(reasonOf(c), "none");
  c.current.scale = 0.99 * kMinKeypointScale;
  EXPECT_NE(reasonOf(c).find("scale below 1e-6"), std::string::npos);
}

TEST(CorrespondenceChecks, RefusesMagnitudesNoCameraProduces)
{
  for (int field = 0; field < 4; ++field) {
    Correspondence c = sample(0.1, 0.1);
    double *values[] = {&c.current.x, &c.current.y, &c.desired.scale, &c.desired.angle};
    *values[field] = 1.01 * kMaxKeypointMagnitude;
    EXPECT_NE(reasonOf(c).find("beyond 1e3"), std::string::npos) << "field " << field;
    *values[field] = kMaxKeypointMagnitude; // the bound itself is accepted
    EXPECT_EQ(reasonOf(c), "none") << "field " << field;
  }
}

TEST(CorrespondenceChecks, RefusesPlanesWhoseInverseDepthOverflowsOrIsTooLarge)
{
  AlignedCorrespondences aligned;
  Correspondences c = square();
  c[0].current.x = 900.0;
  c[0].current.y = 900.0;
  EXPECT_NO_THROW(aligned.build(c, PlaneDepth::constant(0.3)));
  // finite coefficients whose A x + B y overflows to infinity at keypoint 0
  try {
    aligned.build(c, PlaneDepth{1e306, 1e306, 1.0});
    FAIL() << "overflowing plane accepted";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidValue);
    EXPECT_NE(std::string(e.what()).find("below 1 micrometre at correspondence 0"), std::string::npos) << e.what();
  }
  EXPECT_THROW(aligned.build(square(), PlaneDepth::constant(0.5e-6)), Exception);
  EXPECT_NO_THROW(aligned.build(square(), PlaneDepth::constant(2e-6)));
}

TEST(CorrespondenceChecks, ExtremeButAcceptedInputGivesAFiniteInteractionMatrix)
{
  // the largest accepted magnitudes and the nearest accepted depth
  Correspondences c = square();
  for (std::size_t i = 0; i < c.size(); ++i) {
    c[i].current.x *= kMaxKeypointMagnitude / 0.2;
    c[i].current.y *= kMaxKeypointMagnitude / 0.2;
    c[i].current.scale = kMaxKeypointMagnitude;
  }
  FeatureWeightedCentroid s(Weighting::Uniform), sStar(Weighting::Uniform);
  s.buildFrom(c, PlaneDepth::constant(1.0 / kMaxInverseDepth), sStar);
  const vpMatrix L = s.interaction();
  for (unsigned int i = 0; i < L.getRows(); ++i) {
    for (unsigned int j = 0; j < L.getCols(); ++j) {
      EXPECT_TRUE(std::isfinite(L[i][j])) << i << "," << j;
    }
  }
}

} // namespace
} // namespace siftvs
