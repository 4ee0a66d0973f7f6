// PhotometricController on images of a smooth poster rendered by ViSP's vpImageSimulator: L* agrees with
// central differences of the intensities it actually uses (so the halved intrinsics and the signs are right),
// the twist is zero at the reference and reduces the error along every axis, 4DOF leaves wx, wy at 0, the
// Levenberg-Marquardt stage ends after its 90 calls and startRun() brings it back, a small twist settles only
// once the error has fallen, and the two stop rules (diverging, stalled) end a run with InvalidValue.
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <visp3/core/vpExponentialMap.h>
#include <visp3/robot/vpImageSimulator.h>

#include <siftvs/Exception.h>

#include "PhotometricController.h"

namespace siftvs::control
{
namespace
{

constexpr unsigned int kRows = 480, kCols = 640;
constexpr double kZstar = 0.6; // m, the poster ahead of the reference camera
// the finite differences' half steps: 1-2 px at the image's edge, so that 8-bit rounding of the intensities
// stays small against the change (measured: at half these steps the cosines fall to 0.95 (vz) and 0.91 (wz))
constexpr double kStepTranslation = 4e-3;    // m
constexpr double kStepRotation = 0.4e-2;     // rad
constexpr double kMinColumnCosine = 0.96;    // L* column against its central difference (direction)
constexpr double kMaxColumnNormRatio = 0.05; // and their norms, |1 - |fd| / |L*||
constexpr double kPeriod = 0.04;             // s

vpCameraParameters camera()
{
  vpCameraParameters cam;
  cam.initPersProjWithoutDistortion(502.3, 502.3, 319.5, 239.5);
  return cam;
}


// smooth grey blobs: photometric servoing needs gradients that are wide compared with the motion
vpImage<unsigned char> smoothTexture()
{
  vpImage<double> sum(300, 400, 0.0);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int b = 0; b < 60; ++b) {
    const double ci = 300 * u(rng), cj = 400 * u(rng), s = 8 + 25 * u(rng), a = u(rng) < 0.5 ? -1.0 : 1.0;
    for (unsigned int i = 0; i < 300; ++i) {
      for (unsigned int j = 0; j < 400; ++j) {
        const double d2 = (i - ci) * (i - ci) + (j - cj) * (j - cj);
        sum[i][j] += a * 90.0 * std::exp(-0.5 * d2 / (s * s));
      }
    }
  }
  vpImage<unsigned char> texture(300, 400);
  for (unsigned int i = 0; i < 300; ++i) {
    for (unsigned int j = 0; j < 400; ++j) {
      texture[i][j] = static_cast<unsigned char>(std::min(255.0, std::max(0.0, 128.0 + sum[i][j])));
    }
  }
  return texture;
}


// a 1.2 x 0.9 m poster kZstar ahead of the reference camera (wider than the view at every test pose)
struct Poster
{
  vpImageSimulator simulator;

  Poster()
  {
    std::vector<vpPoint> corners; // TL, TR, BR, BL in the reference camera frame
    for (const auto &[x, y] : {std::pair{-0.6, -0.45}, {0.6, -0.45}, {0.6, 0.45}, {-0.6, 0.45}}) {
      corners.emplace_back(x, y, kZstar);
    }
    vpImage<unsigned char> texture = smoothTexture();
    simulator.setInterpolationType(vpImageSimulator::BILINEAR_INTERPOLATION);
    simulator.init(texture, corners);
  }

  // the view from the reference camera moved by dMc
  vpImage<unsigned char> view(const vpHomogeneousMatrix &dMc)
  {
    vpImage<unsigned char> I(kRows, kCols, 0); // the simulator keeps stale pixels where it draws nothing
    simulator.setCameraPosition(dMc.inverse());
    simulator.getImage(I, camera());
    return I;
  }
};


// a motion along axis k (0-2 translation, 3-5 rotation) of size s
vpHomogeneousMatrix along(unsigned int k, double s)
{
  vpColVector v(6, 0.0);
  v[k] = s;
  return vpExponentialMap::direct(v, 1.0);
}


BaselineSettings settings(int dof)
{
  BaselineSettings s;
  s.dof = dof;
  s.gain = 30.0;
  s.desiredDepth = kZstar;
  return s;
}


// sum of squared errors of an image for a controller fresh from startRun()
double sseOf(PhotometricController &c, const vpImage<unsigned char> &I)
{
  c.startRun();
  c.computeImageControlLaw(I);
  return c.sumOfSquaredErrors();
}

TEST(PhotometricController, InteractionMatrixMatchesCentralDifferences)
{
  Poster poster;
  PhotometricController controller(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  const vpMatrix &L = controller.interactionMatrix();
  ASSERT_GT(L.getRows(), 60000u); // (240 - 20) x (320 - 20) pixels
  for (unsigned int k = 0; k < 6; ++k) {
    const double h = k < 3 ? kStepTranslation : kStepRotation;
    controller.startRun();
    controller.computeImageControlLaw(poster.view(along(k, h)));
    const vpColVector plus = controller.error();
    controller.startRun();
    controller.computeImageControlLaw(poster.view(along(k, -h)));
    const vpColVector minus = controller.error();
    double dot = 0.0, fd2 = 0.0, l2 = 0.0;
    for (unsigned int r = 0; r < L.getRows(); ++r) {
      const double fd = (plus[r] - minus[r]) / (2.0 * h);
      dot += fd * L[r][k];
      fd2 += fd * fd;
      l2 += L[r][k] * L[r][k];
    }
    const double cosine = dot / std::sqrt(fd2 * l2);
    EXPECT_GT(cosine, kMinColumnCosine) << "axis " << k;
    EXPECT_LT(std::abs(1.0 - std::sqrt(fd2 / l2)), kMaxColumnNormRatio) << "axis " << k;
  }
}

TEST(PhotometricController, TheHalvedIntrinsicsKeepThePixelCentres)
{
  Poster poster;
  const PhotometricController controller(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  const vpCameraParameters &half = controller.featureCamera();
  EXPECT_DOUBLE_EQ(half.get_px(), 251.15);
  EXPECT_DOUBLE_EQ(half.get_py(), 251.15);
  EXPECT_DOUBLE_EQ(half.get_u0(), 159.5); // full pixels 2j, 2j+1 average at 2j + 0.5
  EXPECT_DOUBLE_EQ(half.get_v0(), 119.5);
}

TEST(PhotometricController, ZeroAtTheReferenceAndDescentAlongEveryAxis)
{
  Poster poster;
  PhotometricController controller(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  controller.startRun();
  const vpColVector &atGoal = controller.computeImageControlLaw(poster.view(vpHomogeneousMatrix()));
  EXPECT_EQ(atGoal.frobeniusNorm(), 0.0);
  EXPECT_EQ(controller.sumOfSquaredErrors(), 0.0);
  for (unsigned int k = 0; k < 6; ++k) {
    for (double sign : {-1.0, 1.0}) {
      const vpHomogeneousMatrix dMc = along(k, sign * (k < 3 ? 5e-3 : 0.5e-2));
      const double before = sseOf(controller, poster.view(dMc));
      const vpColVector v = controller.computeImageControlLaw(poster.view(dMc)); // same image, same twist
      EXPECT_LT(v[k] * sign, 0.0) << "axis " << k << ": the twist must undo the motion";
      const vpHomogeneousMatrix after = dMc * vpExponentialMap::direct(v, kPeriod);
      EXPECT_LT(sseOf(controller, poster.view(after)), before) << "axis " << k << " sign " << sign;
    }
  }
}

TEST(PhotometricController, FourDofDrivesNoTilt)
{
  Poster poster;
  PhotometricController controller(settings(4), poster.view(vpHomogeneousMatrix()), camera());
  controller.startRun();
  const vpColVector &v = controller.computeImageControlLaw(poster.view(along(3, 0.01) * along(0, 0.004)));
  EXPECT_EQ(v[3], 0.0);
  EXPECT_EQ(v[4], 0.0);
  EXPECT_LT(v[0], 0.0);
}

TEST(PhotometricController, TheLevenbergMarquardtStageEndsAndStartRunRestartsIt)
{
  Poster poster;
  PhotometricController controller(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  controller.startRun();
  double d = 0.02; // m along x, shrinking: the error falls every call, so neither stop rule fires
  for (int k = 0; k < PhotometricController::kLevenbergMarquardtIterations; ++k, d *= 0.97) {
    controller.computeImageControlLaw(poster.view(along(0, d)));
  }
  const vpImage<unsigned char> I = poster.view(along(0, d));
  const vpColVector gaussNewton = controller.computeImageControlLaw(I);
  controller.startRun();
  const vpColVector levenbergMarquardt = controller.computeImageControlLaw(I);
  EXPECT_GT(std::abs(gaussNewton[0]), std::abs(levenbergMarquardt[0])) << "less damping, a longer step";
  PhotometricController fresh(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  fresh.startRun();
  EXPECT_EQ(fresh.computeImageControlLaw(I), levenbergMarquardt) << "startRun() forgets the run";
}

TEST(PhotometricController, ASmallTwistSettlesOnlyOnceTheErrorHasFallen)
{
  Poster poster;
  PhotometricController controller(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  controller.startRun();
  EXPECT_FALSE(controller.maySettle()) << "no call yet";
  controller.computeImageControlLaw(poster.view(along(0, 0.02)));
  const double first = controller.sumOfSquaredErrors();
  EXPECT_FALSE(controller.maySettle()) << "far from the goal a small twist is a local minimum, not the goal";
  controller.computeImageControlLaw(poster.view(along(0, 0.01)));
  EXPECT_GT(controller.sumOfSquaredErrors(), PhotometricController::kSettleErrorFraction * first);
  EXPECT_FALSE(controller.maySettle());
  controller.computeImageControlLaw(poster.view(along(0, 0.0002)));
  EXPECT_LE(controller.sumOfSquaredErrors(), PhotometricController::kSettleErrorFraction * first);
  EXPECT_TRUE(controller.maySettle());
  controller.startRun();
  EXPECT_FALSE(controller.maySettle()) << "a new run";
}

TEST(PhotometricController, AStalledErrorEndsTheRun)
{
  Poster poster;
  PhotometricController controller(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  const vpImage<unsigned char> I = poster.view(along(1, 0.01));
  controller.startRun();
  for (int k = 0; k <= PhotometricController::kStallIterations - 1; ++k) { // the first sets the lowest
    ASSERT_NO_THROW(controller.computeImageControlLaw(I)) << k;
  }
  try {
    controller.computeImageControlLaw(I);
    ADD_FAILURE() << "no exception after " << PhotometricController::kStallIterations << " calls without progress";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidValue);
    EXPECT_NE(std::string(e.what()).find("not decreased"), std::string::npos) << e.what();
  }
  controller.startRun();
  EXPECT_NO_THROW(controller.computeImageControlLaw(I)) << "a new run starts afresh";
}

TEST(PhotometricController, ADivergingErrorEndsTheRun)
{
  Poster poster;
  PhotometricController controller(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  controller.startRun();
  const vpImage<unsigned char> near = poster.view(along(0, 0.001));
  const vpImage<unsigned char> far = poster.view(along(0, 0.03) * along(5, 0.2));
  controller.computeImageControlLaw(near);
  const double lowest = controller.sumOfSquaredErrors();
  controller.computeImageControlLaw(far);
  ASSERT_GT(controller.sumOfSquaredErrors(), PhotometricController::kDivergenceFactor * lowest);
  for (int k = 2; k < PhotometricController::kDivergenceIterations; ++k) {
    ASSERT_NO_THROW(controller.computeImageControlLaw(far)) << k;
  }
  try {
    controller.computeImageControlLaw(far);
    ADD_FAILURE() << "no exception while diverging";
  }
  catch (const Exception &e) {
    EXPECT_EQ(e.code(), Exception::Code::InvalidValue);
    EXPECT_NE(std::string(e.what()).find("diverging"), std::string::npos) << e.what();
  }
}

TEST(PhotometricController, BadInputIsRejected)
{
  Poster poster;
  PhotometricController controller(settings(6), poster.view(vpHomogeneousMatrix()), camera());
  const auto codeOf = [](auto &&f) {
    try {
      f();
    }
    catch (const Exception &e) {
      return e.code();
    }
    return Exception::Code::IoError;
  };
  EXPECT_EQ(codeOf([&] { controller.computeImageControlLaw(vpImage<unsigned char>(240, 320, 0)); }),
            Exception::Code::InvalidArgument);
  EXPECT_EQ(codeOf([&] { controller.computeControlLaw(Correspondences{}); }), Exception::Code::InvalidArgument);
  BaselineSettings bad = settings(5);
  EXPECT_EQ(codeOf([&] { PhotometricController(bad, poster.view(vpHomogeneousMatrix()), camera()); }),
            Exception::Code::InvalidArgument);
  bad = settings(6);
  bad.desiredDepth = std::nan("");
  EXPECT_EQ(codeOf([&] { PhotometricController(bad, poster.view(vpHomogeneousMatrix()), camera()); }),
            Exception::Code::InvalidArgument);
  EXPECT_EQ(codeOf([&] { PhotometricController(settings(6), vpImage<unsigned char>(480, 640, 128), camera()); }),
            Exception::Code::DegeneratePointSet)
      << "a blank reference gives the law nothing to solve";
  vpImage<unsigned char> stripes(480, 640);
  for (unsigned int i = 0; i < 480; ++i) {
    for (unsigned int j = 0; j < 640; ++j) {
      stripes[i][j] = static_cast<unsigned char>(128 + 100 * std::sin(0.1 * j)); // no gradient along y
    }
  }
  EXPECT_EQ(codeOf([&] { PhotometricController(settings(4), stripes, camera()); }), Exception::Code::DegeneratePointSet)
      << "vertical stripes do not determine vy";
  vpCameraParameters nanCamera;
  nanCamera.initPersProjWithoutDistortion(std::nan(""), 502.3, 319.5, 239.5);
  EXPECT_EQ(codeOf([&] { PhotometricController(settings(6), poster.view(vpHomogeneousMatrix()), nanCamera); }),
            Exception::Code::InvalidArgument);
}

} // namespace
} // namespace siftvs::control
