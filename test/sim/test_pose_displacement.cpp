// The displacement convention shared by siftvs_render --pose and the servo application.
#include <siftvs/Exception.h>
#include <siftvs/sim/PoseDisplacement.h>

#include <gtest/gtest.h>

#include "PoseCompare.h"
#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpThetaUVector.h>

#include <cmath>

namespace
{

constexpr double kExact = 1e-12;

using siftvs::sim::Displacement;

// Rotation about one axis by a (rad).
vpRotationMatrix axisRotation(int axis, double a)
{
  vpThetaUVector tu(0, 0, 0);
  tu[static_cast<unsigned int>(axis)] = a;
  return vpRotationMatrix(tu);
}

using siftvs::sim::test::maxDiff;

TEST(PoseDisplacement, TranslationIsInMillimetresInTheReferenceFrame)
{
  const vpHomogeneousMatrix M = siftvs::sim::displacementToPose({10, -20, 30, 0, 0, 0});
  EXPECT_NEAR(M[0][3], 0.010, kExact);
  EXPECT_NEAR(M[1][3], -0.020, kExact);
  EXPECT_NEAR(M[2][3], 0.030, kExact);
  EXPECT_LT(maxDiff(vpHomogeneousMatrix(vpTranslationVector(), M.getRotationMatrix()), vpHomogeneousMatrix()), kExact);
}

TEST(PoseDisplacement, RotationIsRxThenRyThenRzInDegrees)
{
  const double rx = 10, ry = -25, rz = 140;
  const vpHomogeneousMatrix M = siftvs::sim::displacementToPose({0, 0, 0, rx, ry, rz});
  const vpRotationMatrix expected =
      axisRotation(0, rx * M_PI / 180) * axisRotation(1, ry * M_PI / 180) * axisRotation(2, rz * M_PI / 180);
  EXPECT_LT(maxDiff(M, vpHomogeneousMatrix(vpTranslationVector(), expected)), kExact);
}

TEST(PoseDisplacement, PositiveRzTurnsTheImageXAxisTowardsImageY)
{
  // The displaced camera's x axis, seen in c_ref, turns from +x towards +y (down in the image).
  const vpHomogeneousMatrix M = siftvs::sim::displacementToPose({0, 0, 0, 0, 0, 90});
  EXPECT_NEAR(M[0][0], 0.0, kExact);
  EXPECT_NEAR(M[1][0], 1.0, kExact);
}

TEST(PoseDisplacement, RoundTrip)
{
  const Displacement p{12.5, -3, 40, 20, -35, 170};
  const Displacement q = siftvs::sim::poseToDisplacement(siftvs::sim::displacementToPose(p));
  EXPECT_NEAR(q.dx_mm, p.dx_mm, 1e-9);
  EXPECT_NEAR(q.dy_mm, p.dy_mm, 1e-9);
  EXPECT_NEAR(q.dz_mm, p.dz_mm, 1e-9);
  EXPECT_NEAR(q.rx_deg, p.rx_deg, 1e-9);
  EXPECT_NEAR(q.ry_deg, p.ry_deg, 1e-9);
  EXPECT_NEAR(q.rz_deg, p.rz_deg, 1e-9);
}

TEST(PoseDisplacement, ParsesBlankOrCommaSeparatedNumbers)
{
  const Displacement p = siftvs::sim::parseDisplacement("  1 -2.5e1\t3, 4,5 6 ");
  EXPECT_EQ(p.dx_mm, 1);
  EXPECT_EQ(p.dy_mm, -25);
  EXPECT_EQ(p.dz_mm, 3);
  EXPECT_EQ(p.rx_deg, 4);
  EXPECT_EQ(p.ry_deg, 5);
  EXPECT_EQ(p.rz_deg, 6);
  EXPECT_LT(maxDiff(siftvs::sim::displacementFromString("1 -25 3 4 5 6"), siftvs::sim::displacementToPose(p)), kExact);
}

TEST(PoseDisplacement, RejectsMalformedText)
{
  for (const char *bad :
       {"", "1 2 3 4 5", "1 2 3 4 5 6 7", "1 2 3 4 5 x", "1 2 3 4 5 nan", "1 2 3 4 5 6mm", "inf 0 0 0 0 0"}) {
    try {
      siftvs::sim::parseDisplacement(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    }
    catch (const siftvs::Exception &e) {
      EXPECT_EQ(e.code(), siftvs::Exception::Code::InvalidArgument) << bad;
    }
  }
}

TEST(PoseDisplacement, LookAtPoseAimsRollsAndRefusesItsOwnCentre)
{
  const vpColVector centre({0.3, -0.2, 0.1}), target({-0.05, 0.08, 0.6});
  for (const double roll : {0.0, 0.7, -2.5}) {
    const vpHomogeneousMatrix M = siftvs::sim::lookAtPose(centre, target, roll);
    // the target on the optical axis, in front
    const vpColVector t = M.inverse() * vpColVector({target[0], target[1], target[2], 1.0});
    EXPECT_NEAR(t[0], 0.0, 1e-12) << roll;
    EXPECT_NEAR(t[1], 0.0, 1e-12) << roll;
    EXPECT_GT(t[2], 0.0) << roll;
    // the roll: the x axis against the reference x made orthogonal to the axis
    const vpHomogeneousMatrix M0 = siftvs::sim::lookAtPose(centre, target, 0.0);
    EXPECT_GT(M0[0][0], 0.0); // x on the reference x's side
    vpColVector x0(3), x(3), z(3);
    for (unsigned int k = 0; k < 3; ++k) {
      x0[k] = M0[k][0];
      x[k] = M[k][0];
      z[k] = M[k][2];
    }
    const double angle =
        std::atan2(vpColVector::dotProd(vpColVector::crossProd(x0, x), z), vpColVector::dotProd(x0, x));
    EXPECT_NEAR(angle, roll, 1e-12) << roll;
  }
  EXPECT_THROW(siftvs::sim::lookAtPose(centre, centre, 0.0), siftvs::Exception);
}

} // namespace
