// MomentServo: 4DOF decoupling of any size, the measured 6DOF coupling pattern, closed loops on
// vpSimulatorCamera (paper's 4DOF start, six 6DOF starts, a half turn, noise and outliers, a
// changing correspondence set), and bad input that must throw without emitting a twist.
#include <siftvs/MomentServo.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include <siftvs/Exception.h>
#include <siftvs/synthetic/SyntheticServoLoop.h>

#include "FiniteDifference.h"

namespace siftvs
{
using namespace siftvs::synthetic;
namespace
{

constexpr double kDeg = M_PI / 180.0;
constexpr double kDecouplingTolerance = 1e-9; // error in other features after a pure displacement
constexpr double kStructuralZero = 1e-9;      // entries of L that vanish by construction
constexpr double kZstar = 0.3;                // desired depth (m)
constexpr double kGain = 7.5;                 // 1/s: 0.3 per 40 ms iteration, the paper's ~12 iterations
constexpr double kFovHalfX = 0.53;            // 640x480 at f = 600 px
constexpr double kFovHalfY = 0.40;
constexpr double kOneToOneTiltDirection = 15.0 * M_PI / 180.0; // one-to-one vs full-L (omega_x, omega_y) direction

// the test target: 80 keypoints over 0.2 x 0.15 m, its centroid 3 cm right of the optical axis
SyntheticScene testScene()
{
  SceneOptions options;
  options.count = 80;
  options.centreX = 0.03;
  options.seed = 2;
  return SyntheticScene(options);
}

// a servo with the test gain, depth and generous limits
MomentServo makeServo(Scheme scheme, Controller controller = Controller::FullInteraction)
{
  MomentServo servo(scheme, controller);
  servo.setLambda(kGain);
  servo.setDesiredDepth(kZstar);
  servo.setVelocityLimits(2.0, 10.0);
  return servo;
}

// loop options: 640x480-like field of view
SyntheticLoopOptions loopOptions()
{
  SyntheticLoopOptions options;
  options.fieldOfViewHalfX = kFovHalfX;
  options.fieldOfViewHalfY = kFovHalfY;
  return options;
}

// largest |component| of the camera position (desired frame) over a run, m
double maxAbsTranslation(const SyntheticLoopResult &r, unsigned int axis)
{
  double m = 0.0;
  for (const auto &h : r.history) {
    m = std::max(m, std::abs(h.translation[axis]));
  }
  return m;
}

TEST(MomentServo, FourDofDisplacementsOfAnySizeMoveOnlyTheirOwnFeature)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  // (axis in the displacement, feature row it must move): x->f_x, y->f_y, z->f_z, gamma->f_gamma
  const std::array<std::pair<int, int>, 4> axisToRow = {{{0, 0}, {1, 1}, {2, 2}, {5, 3}}};
  for (const auto &[axis, row] : axisToRow) {
    for (double size : {0.002, 0.03, 0.12}) {
      double d[6] = {0, 0, 0, 0, 0, 0};
      d[axis] = axis == 5 ? size * 20.0 : size; // gamma up to 2.4 rad
      const vpHomogeneousMatrix cMo = displacedPose(cdMo, d[0], d[1], d[2], d[3], d[4], d[5]);
      MomentServo servo = makeServo(Scheme::Decoupled4Dof);
      servo.computeControlLaw(scene.correspondences(cMo, cdMo));
      const vpColVector e = servo.error();
      for (int r = 0; r < 4; ++r) {
        if (r == row) {
          EXPECT_GT(std::abs(e[r]), 1e-6) << "axis " << axis << " must move its own feature";
        }
        else {
          EXPECT_NEAR(e[r], 0.0, kDecouplingTolerance) << "axis " << axis << " size " << size << " row " << r;
        }
      }
    }
  }
}

TEST(MomentServo, CoupledCentroidMovesWithDepthWhenOffCentre)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const vpHomogeneousMatrix cMo = displacedPose(cdMo, 0, 0, 0.04, 0, 0, 0);
  MomentServo coupled = makeServo(Scheme::Coupled4Dof);
  MomentServo decoupled = makeServo(Scheme::Decoupled4Dof);
  coupled.computeControlLaw(scene.correspondences(cMo, cdMo));
  decoupled.computeControlLaw(scene.correspondences(cMo, cdMo));
  EXPECT_GT(std::abs(coupled.error()[0]), 1e-2); // x̄ dz/(Z - dz): about 0.015
  EXPECT_NEAR(decoupled.error()[0], 0.0, kDecouplingTolerance);
  EXPECT_GT(std::abs(coupled.interaction()[0][2]), 0.1); // K_xz
  EXPECT_NEAR(decoupled.interaction()[0][2], 0.0, kStructuralZero);
}

TEST(MomentServo, SixDofCouplingPatternAtTheDesiredPose)
{
  // Measured pattern of Decoupled6Dof on a fronto-parallel target (documented in the README
  // next to the paper's eq. 9). Rows f_x f_y f_z f_alpha f_beta f_gamma; columns vx vy vz wx wy wz.
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  MomentServo decoupled = makeServo(Scheme::Decoupled6Dof);
  MomentServo coupled = makeServo(Scheme::Coupled6Dof);
  decoupled.computeControlLaw(scene.correspondences(cdMo, cdMo));
  coupled.computeControlLaw(scene.correspondences(cdMo, cdMo));
  const vpMatrix L = decoupled.interaction();
  const vpMatrix Lc = coupled.interaction();
  std::cout << "Decoupled6Dof L at the desired pose:\n" << L << "\nCoupled6Dof:\n" << Lc << std::endl;
  // zeros by construction (fronto-parallel plane, Delta = 0, de-rotation cancels omega_z)
  const int zeros[][2] = {{0, 1}, {0, 2}, {0, 5}, {1, 0}, {1, 2}, {1, 5}, {2, 0}, {2, 1}, {2, 5}, {3, 0},
                          {3, 1}, {3, 2}, {3, 5}, {4, 0}, {4, 1}, {4, 2}, {4, 5}, {5, 0}, {5, 1}, {5, 2}};
  for (const auto &z : zeros) {
    EXPECT_NEAR(L[z[0]][z[1]], 0.0, kStructuralZero) << "entry (" << z[0] << ", " << z[1] << ")";
  }
  // diagonal
  EXPECT_NEAR(L[0][0], -1.0 / kZstar, 1e-9);
  EXPECT_NEAR(L[1][1], -1.0 / kZstar, 1e-9);
  EXPECT_GT(L[2][2], 0.0);
  EXPECT_GT(std::abs(L[3][3]), 0.01);
  EXPECT_GT(std::abs(L[4][4]), 0.01);
  EXPECT_NEAR(L[5][5], -1.0, 1e-12);
  // the two constraints cancel K_xalpha and K_ybeta up to the de-rotation's leak (coupled: 1e-3)
  EXPECT_LT(std::abs(L[0][3]), 0.1 * std::abs(Lc[0][3]));
  EXPECT_LT(std::abs(L[0][3]), 1e-4);
  EXPECT_LT(std::abs(L[1][4]), 1e-3);
  // the residual couplings the paper names: K_xbeta, K_yalpha (order 1), K_alphabeta, K_betaalpha
  EXPECT_GT(std::abs(L[0][4]), 0.9);
  EXPECT_GT(std::abs(L[1][3]), 0.9);
  // and the ones it does not: f_gamma and f_z feel omega_x, omega_y through perspective
  EXPECT_GT(std::abs(L[5][3]), 1e-3);
  EXPECT_GT(std::abs(L[2][4]), 1e-4);
  // the 6DOF weights also remove K_xz as the 4DOF ones do
  EXPECT_GT(std::abs(Lc[0][2]), 0.1);
}

TEST(MomentServo, PaperFourDofStartConvergesWithBothSchemesAndControllers)
{
  // the paper's Katana start: dx = 20 mm, dz = 40 mm, dgamma = 25 deg
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const vpHomogeneousMatrix start = displacedPose(cdMo, 0.02, 0.0, 0.04, 0.0, 0.0, 25.0 * kDeg);
  for (Scheme scheme : {Scheme::Coupled4Dof, Scheme::Decoupled4Dof}) {
    for (Controller controller : {Controller::FullInteraction, Controller::OneToOne}) {
      MomentServo servo = makeServo(scheme, controller);
      const SyntheticLoopResult r = runSyntheticServo(scene, servo, cdMo, start, loopOptions());
      std::cout << "4DOF scheme " << static_cast<int>(scheme) << " controller " << static_cast<int>(controller) << ": "
                << r.stopReason << "; converged in " << r.iterationsToConverge << " iterations, max |y| "
                << 1e3 * maxAbsTranslation(r, 1) << " mm, path ratio " << r.pathLength / r.straightDistance
                << std::endl;
      EXPECT_TRUE(r.converged) << r.stopReason;
      EXPECT_EQ(r.reason, control::StopReason::Settled);
      EXPECT_GT(r.iterationsToConverge, 0);
      EXPECT_LE(r.iterationsToConverge, 20);
      EXPECT_LT(maxAbsTranslation(r, 1), 1e-3); // no y disturbance beyond 1 mm
      for (const auto &h : r.history) {
        EXPECT_LT(std::abs(h.thetaU[0]) + std::abs(h.thetaU[1]), 1e-12); // 4DOF never tilts
      }
    }
  }
}

TEST(MomentServo, WeightNormalizationCancelsInAnInteractionBasedController)
{
  // eq. 14 shrinks the centroid's gain by ~1/n, but both controllers divide by L, which carries
  // the same factor: the loop converges as with UnitSum (a fixed-gain controller would not)
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const vpHomogeneousMatrix start = displacedPose(cdMo, 0.02, 0.0, 0.04, 0.0, 0.0, 25.0 * kDeg);
  for (Controller controller : {Controller::FullInteraction, Controller::OneToOne}) {
    int iterations[3] = {0, 0, 0};
    int k = 0;
    for (WeightNormalization n :
         {WeightNormalization::UnitSum, WeightNormalization::PrintedEq14, WeightNormalization::None}) {
      MomentServo servo = makeServo(Scheme::Decoupled4Dof, controller);
      servo.setWeightNormalization(n);
      const SyntheticLoopResult r = runSyntheticServo(scene, servo, cdMo, start, loopOptions());
      EXPECT_TRUE(r.converged) << r.stopReason;
      iterations[k++] = r.iterationsToConverge;
    }
    EXPECT_LE(std::abs(iterations[1] - iterations[0]), 2);
    EXPECT_LE(std::abs(iterations[2] - iterations[0]), 2);
  }
}

// iteration at which |value| first drops below 5 % of its first value
template <typename Get>
int firstBelowFivePercent(const SyntheticLoopResult &r, Get get)
{
  const double first = std::abs(get(r.history.front()));
  for (const auto &h : r.history) {
    if (h.error.size() > 0 && std::abs(get(h)) < 0.05 * first) {
      return h.iteration;
    }
  }
  return -1;
}

TEST(MomentServo, PaperCouplingArtefactsAppearWhenDepthConvergesSlower)
{
  // The paper's coupled 4DOF run: f_x compensated after ~12 iterations, task x error until ~25,
  // a y disturbance. With one gain for every axis the uniform centroid's z coupling decays with z
  // and barely shows; with z a third as fast (K_z = 1/3) on a set skewed right and down it does,
  // and the decoupled centroid removes it.
  SceneOptions options;
  options.count = 80;
  options.centreX = 0.06;
  options.centreY = 0.03;
  options.seed = 2;
  const SyntheticScene scene(options);
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const vpHomogeneousMatrix start = displacedPose(cdMo, 0.02, 0.0, 0.04, 0.0, 0.0, 25.0 * kDeg);
  vpColVector gains(4, 1.0);
  gains[2] = 1.0 / 3.0;
  SyntheticLoopResult runs[2];
  for (int k = 0; k < 2; ++k) {
    MomentServo servo = makeServo(k == 0 ? Scheme::Coupled4Dof : Scheme::Decoupled4Dof, Controller::OneToOne);
    servo.setFeatureGains(gains);
    runs[k] = runSyntheticServo(scene, servo, cdMo, start, loopOptions());
    ASSERT_TRUE(runs[k].converged) << runs[k].stopReason;
  }
  const auto fx = [](const SyntheticLoopSample &h) { return h.error[0]; };
  const auto tx = [](const SyntheticLoopSample &h) { return h.translation[0]; };
  const int coupledFx = firstBelowFivePercent(runs[0], fx), coupledTx = firstBelowFivePercent(runs[0], tx);
  const int decoupledFx = firstBelowFivePercent(runs[1], fx), decoupledTx = firstBelowFivePercent(runs[1], tx);
  std::cout << "K_z = 1/3: coupled f_x 5 % at " << coupledFx << ", task x at " << coupledTx << ", max |y| "
            << 1e3 * maxAbsTranslation(runs[0], 1) << " mm; decoupled " << decoupledFx << ", " << decoupledTx << ", "
            << 1e3 * maxAbsTranslation(runs[1], 1) << " mm" << std::endl;
  EXPECT_GE(coupledTx - coupledFx, 5);               // image error gone long before the task error
  EXPECT_LE(std::abs(decoupledTx - decoupledFx), 1); // together
  EXPECT_GT(maxAbsTranslation(runs[0], 1), 3.0 * maxAbsTranslation(runs[1], 1));
  EXPECT_LT(maxAbsTranslation(runs[1], 1), 1e-3);
}

TEST(MomentServo, SixDofStartsConvergeUnderBothControllers)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const double starts[][6] = {{0.05, 0.03, -0.05, 10, -10, 30}, {-0.04, 0.05, 0.06, -15, 5, -40},
                              {0.0, 0.0, 0.0, 15, 0, 0},        {0.0, 0.0, 0.0, 0, 15, 0},
                              {0.02, 0.0, 0.04, 0, 0, 25},      {0.03, -0.02, 0.02, 8, 8, -60},
                              {0.03, -0.03, 0.03, 5, 10, 90}}; // lost by one-to-one before its (wx, wy) fix
  for (Scheme scheme : {Scheme::Coupled6Dof, Scheme::Decoupled6Dof}) {
    for (Controller controller : {Controller::FullInteraction, Controller::OneToOne}) {
      for (const auto &s : starts) {
        MomentServo servo = makeServo(scheme, controller);
        const vpHomogeneousMatrix start = displacedPose(cdMo, s[0], s[1], s[2], s[3] * kDeg, s[4] * kDeg, s[5] * kDeg);
        const SyntheticLoopResult r = runSyntheticServo(scene, servo, cdMo, start, loopOptions());
        std::cout << "6DOF scheme " << static_cast<int>(scheme) << " controller " << static_cast<int>(controller)
                  << " start (" << s[0] << ", " << s[1] << ", " << s[2] << " m; " << s[3] << ", " << s[4] << ", "
                  << s[5] << " deg): " << r.stopReason << "; converged in " << r.iterationsToConverge << " iterations"
                  << std::endl;
        EXPECT_TRUE(r.converged) << r.stopReason;
        EXPECT_GT(r.iterationsToConverge, 0);
        EXPECT_LE(r.iterationsToConverge, 40);
      }
    }
  }
}

TEST(MomentServo, HalfTurnAboutTheOpticalAxisConvergesWithoutRetreat)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  for (Scheme scheme : {Scheme::Decoupled4Dof, Scheme::Decoupled6Dof, Scheme::Coupled4Dof}) {
    MomentServo servo = makeServo(scheme);
    const SyntheticLoopResult r =
        runSyntheticServo(scene, servo, cdMo, displacedPose(cdMo, 0, 0, 0, 0, 0, 180.0 * kDeg), loopOptions());
    EXPECT_TRUE(r.converged) << r.stopReason;
    EXPECT_LT(maxAbsTranslation(r, 2), 1e-3) << "camera retreat along z";
    EXPECT_LT(maxAbsTranslation(r, 0), 1e-3);
  }
}

TEST(MomentServo, SurvivesKeypointNoise)
{
  // noise of a real matcher: ~0.5 px position, 5 % scale, 0.05 rad orientation. The loop does not reach
  // 0.5 mm reliably; it must settle within a few mm/tenths of a degree and never throw.
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  for (Scheme scheme : {Scheme::Decoupled4Dof, Scheme::Decoupled6Dof}) {
    MomentServo servo = makeServo(scheme);
    SyntheticLoopOptions options = loopOptions();
    options.noise.position = 1e-3;
    options.noise.relativeScale = 0.05;
    options.noise.angle = 0.05;
    options.maxIterations = 80;
    options.convergedTranslation = 0.0; // run to the limit and look at the steady state
    const SyntheticLoopResult r =
        runSyntheticServo(scene, servo, cdMo, displacedPose(cdMo, 0.02, 0, 0.04, 0, 0, 25 * kDeg), options);
    EXPECT_EQ(r.reason, control::StopReason::IterationLimit) << r.stopReason;
    double worstT = 0.0, worstR = 0.0;
    for (std::size_t k = 40; k < r.history.size(); ++k) {
      worstT = std::max(worstT, r.history[k].translation.frobeniusNorm());
      worstR = std::max(worstR, r.history[k].thetaU.frobeniusNorm());
    }
    std::cout << "noise, scheme " << static_cast<int>(scheme) << ": steady-state |t| <= " << 1e3 * worstT
              << " mm, |theta u| <= " << worstR / kDeg << " deg" << std::endl;
    EXPECT_LT(worstT, 3e-3);       // measured 1.7 mm (4DOF), 1.9 mm (6DOF)
    EXPECT_LT(worstR, 0.5 * kDeg); // measured 0.27 deg, 0.28 deg
  }
}

TEST(MomentServo, TwentyPercentWrongCorrespondencesBiasTheResultMeasurably)
{
  // Wrong matches shift every mean: the loop stays stable but settles away from the goal. This
  // is why perception rejects outliers (RANSAC) before the features; the test pins the behaviour.
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  MomentServo servo = makeServo(Scheme::Decoupled4Dof);
  SyntheticLoopOptions options = loopOptions();
  options.noise.outlierFraction = 0.2;
  options.maxIterations = 80;
  const SyntheticLoopResult r =
      runSyntheticServo(scene, servo, cdMo, displacedPose(cdMo, 0.02, 0, 0.04, 0, 0, 25 * kDeg), options);
  double finalT = r.history.back().translation.frobeniusNorm();
  std::cout << "20 % outliers: " << r.stopReason << ", final |t| " << 1e3 * finalT << " mm, |theta u| "
            << r.history.back().thetaU.frobeniusNorm() / kDeg << " deg" << std::endl;
  EXPECT_FALSE(r.converged) << "outliers should not be harmless to a mean feature";
  EXPECT_EQ(r.reason, control::StopReason::IterationLimit) << r.stopReason;
  EXPECT_LT(finalT, 0.05); // bounded: no divergence
  for (const auto &h : r.history) {
    for (unsigned int j = 0; j < h.velocity.size(); ++j) {
      EXPECT_TRUE(std::isfinite(h.velocity[j]));
    }
  }
}

TEST(MomentServo, ConvergesWhenTheCorrespondenceSetChangesEveryIteration)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  MomentServo servo = makeServo(Scheme::Decoupled6Dof);
  std::mt19937 rng(9);
  vpHomogeneousMatrix cMo = displacedPose(cdMo, 0.02, -0.01, 0.03, 5 * kDeg, -5 * kDeg, 20 * kDeg);
  std::size_t smallest = 1000, largest = 0;
  for (int k = 0; k < 60; ++k) {
    Correspondences c = scene.correspondences(cMo, cdMo);
    std::shuffle(c.begin(), c.end(), rng);
    c.resize(std::uniform_int_distribution<std::size_t>(10, c.size())(rng));
    smallest = std::min(smallest, c.size());
    largest = std::max(largest, c.size());
    const vpColVector v = servo.computeControlLaw(c);
    cMo = test::moveCamera(cMo, v, 0.04);
  }
  const vpHomogeneousMatrix cdMc = cdMo * cMo.inverse();
  EXPECT_LT(cdMc.getTranslationVector().frobeniusNorm(), 0.5e-3);
  EXPECT_LT(std::sqrt(vpThetaUVector(cdMc.getRotationMatrix()).sumSquare()), 0.5 * kDeg);
  EXPECT_LT(smallest + 20, largest); // the set really changed size
}

TEST(MomentServo, BadInputThrowsAndKeepsTheLastGoodTwist)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const Correspondences good = scene.correspondences(displacedPose(cdMo, 0.01, 0, 0, 0, 0, 0), cdMo);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();

  for (Scheme scheme : {Scheme::Coupled4Dof, Scheme::Decoupled4Dof, Scheme::Coupled6Dof, Scheme::Decoupled6Dof}) {
    MomentServo servo = makeServo(scheme);
    const vpColVector v0 = servo.computeControlLaw(good);
    std::vector<std::pair<Correspondences, Exception::Code>> cases;
    cases.push_back({Correspondences(good.begin(),
                                     good.begin() + static_cast<long>(MomentServo::minimumCorrespondences(scheme) - 1)),
                     Exception::Code::TooFewCorrespondences});
    cases.push_back({{}, Exception::Code::TooFewCorrespondences});
    for (double bad : {nan, inf, -inf}) {
      Correspondences c = good;
      c[4].current.y = bad;
      cases.push_back({c, Exception::Code::InvalidValue});
      c = good;
      c[1].desired.scale = bad;
      cases.push_back({c, Exception::Code::InvalidValue});
    }
    Correspondences zeroScale = good;
    zeroScale[0].current.scale = 0.0;
    cases.push_back({zeroScale, Exception::Code::InvalidValue});
    Correspondences coincident = good, collinear = good;
    for (std::size_t i = 0; i < good.size(); ++i) {
      coincident[i].current.x = 0.05;
      coincident[i].current.y = -0.02;
      collinear[i].current.y = 0.3 * collinear[i].current.x + 0.01;
    }
    cases.push_back({coincident, Exception::Code::DegeneratePointSet});
    cases.push_back({collinear, Exception::Code::DegeneratePointSet});
    for (const auto &[c, code] : cases) {
      try {
        servo.computeControlLaw(c);
        ADD_FAILURE() << "scheme " << static_cast<int>(scheme) << ": expected an exception";
      }
      catch (const Exception &e) {
        EXPECT_EQ(e.code(), code) << e.what();
        EXPECT_GT(std::string(e.what()).size(), 20u);
      }
      const vpColVector v = servo.velocity();
      for (unsigned int j = 0; j < 6; ++j) {
        EXPECT_TRUE(std::isfinite(v[j]));
        EXPECT_DOUBLE_EQ(v[j], v0[j]); // the last good twist, untouched
      }
    }
  }
  MomentServo servo = makeServo(Scheme::Decoupled4Dof);
  EXPECT_THROW(servo.setDesiredDepth(0.0), Exception);
  EXPECT_THROW(servo.setDesiredDepth(-0.3), Exception);
  EXPECT_THROW(servo.setDesiredDepth(nan), Exception);
  EXPECT_THROW(servo.setLambda(-1.0), Exception);
  EXPECT_THROW(servo.setVelocityLimits(0.0, 1.0), Exception);
  EXPECT_THROW(servo.setFeatureGains(vpColVector(6, 1.0)), Exception); // 4DOF has 4 rows
  EXPECT_THROW(servo.setFeatureGains(vpColVector(4, 0.0)), Exception);
  servo.setDepthMode(DepthMode::UserPlane);
  servo.setDepthPlane(PlaneDepth{0.0, 0.0, -2.0}); // a plane behind the camera
  EXPECT_THROW(servo.computeControlLaw(good), Exception);
}

TEST(MomentServo, RowTableNamesTheErrorRowsAndTheirAxes)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  // a 170 deg roll: the orientation row must come out wrapped, the others not
  const Correspondences c = scene.correspondences(displacedPose(cdMo, 0.01, 0.0, 0.0, 0, 0, 170 * kDeg), cdMo);
  for (Scheme scheme : {Scheme::Decoupled4Dof, Scheme::Decoupled6Dof}) {
    MomentServo servo = makeServo(scheme);
    servo.computeControlLaw(c);
    const std::vector<std::string> names = servo.featureNames();
    ASSERT_EQ(names.size(), servo.dimension());
    EXPECT_EQ(names.front(), "f_x");
    EXPECT_EQ(names.back(), "f_gamma");
    const FeatureRow &gamma = servo.row(servo.dimension() - 1);
    EXPECT_TRUE(gamma.angular);
    EXPECT_EQ(gamma.axis, 5u);
    EXPECT_LE(std::abs(servo.error()[servo.dimension() - 1]), M_PI);
    EXPECT_NEAR(std::abs(servo.error()[servo.dimension() - 1]), 170 * kDeg, 1e-6);
    for (unsigned int k = 0; k + 1 < servo.dimension(); ++k) {
      EXPECT_FALSE(servo.row(k).angular) << names[k];
    }
    EXPECT_THROW(servo.row(servo.dimension()), Exception);
  }
  EXPECT_EQ(makeServo(Scheme::Decoupled6Dof).row(3).axis, 3u);
  EXPECT_EQ(makeServo(Scheme::Decoupled4Dof).row(3).axis, 5u);
}

TEST(MomentServo, OneToOneTwistPointsLikeTheFullOneAtEveryRoll)
{
  // ideal keypoints, tilts, offsets and a roll swept over a half turn: the one-to-one controller
  // must turn (omega_x, omega_y) with the roll as the full-L controller does (it commanded
  // omega_x = -1.50 rad/s against 0.00 at 10 deg of tilt and 90 deg of roll before the block was
  // inverted)
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  double worstTilt = 0.0, worstTwist = 0.0;
  const std::array<std::array<double, 5>, 6> starts = {{{0, 0, 0, 10, 0},
                                                        {0, 0, 0, 0, -10},
                                                        {0, 0, 0, 8, 6},
                                                        {0.02, -0.01, 0.02, 10, 0},
                                                        {-0.02, 0.02, -0.02, 0, -10},
                                                        {0.01, 0.01, 0.03, 8, 6}}};
  for (const std::array<double, 5> &st : starts) {
    for (int roll = 0; roll <= 180; roll += 10) {
      const vpHomogeneousMatrix cMo = displacedPose(cdMo, st[0], st[1], st[2], st[3] * kDeg, st[4] * kDeg, roll * kDeg);
      const Correspondences c = scene.correspondences(cMo, cdMo);
      MomentServo full = makeServo(Scheme::Decoupled6Dof);
      MomentServo oneToOne = makeServo(Scheme::Decoupled6Dof, Controller::OneToOne);
      const vpColVector vf = full.computeControlLaw(c);
      const vpColVector vo = oneToOne.computeControlLaw(c);
      // direction of the tilt rates, and of the whole twist
      const double tiltAngle = std::abs(std::remainder(std::atan2(vo[4], vo[3]) - std::atan2(vf[4], vf[3]), 2 * M_PI));
      const double cosine = vo * vf / (vo.frobeniusNorm() * vf.frobeniusNorm());
      worstTilt = std::max(worstTilt, tiltAngle);
      worstTwist = std::max(worstTwist, std::acos(std::min(1.0, cosine)));
      EXPECT_LT(tiltAngle, kOneToOneTiltDirection)
          << "start " << st[0] << " " << st[3] << " " << st[4] << ", roll " << roll;
    }
  }
  std::cout << "one-to-one vs full L over rolls 0..180 deg: worst (omega_x, omega_y) direction " << worstTilt / kDeg
            << " deg, worst twist direction " << worstTwist / kDeg << " deg" << std::endl;
}

TEST(MomentServo, LineDistortionPairsAreForwardedToBothSides)
{
  // the servo's f_alpha, f_beta errors are those of a FeatureLineDistortion with the same pair count
  const SyntheticScene scene = testScene(); // 80 keypoints: more than 2k + 1 for k = 4 and 16
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  const Correspondences c =
      scene.correspondences(displacedPose(cdMo, 0.01, -0.01, 0.02, 6 * kDeg, -4 * kDeg, 30 * kDeg), cdMo);
  std::vector<double> alphas;
  for (std::size_t k : {FeatureLineDistortion::kAllPairs, std::size_t{4}, std::size_t{16}}) {
    MomentServo servo = makeServo(Scheme::Decoupled6Dof);
    servo.setLineDistortionPairsPerKeypoint(k);
    servo.computeControlLaw(c);
    FeatureLineDistortion s, sStar;
    s.setPairsPerKeypoint(k);
    s.buildFrom(c, PlaneDepth::constant(kZstar), sStar);
    EXPECT_NEAR(servo.error()[3], s.get_alpha() - sStar.get_alpha(), 1e-15) << k;
    EXPECT_NEAR(servo.error()[4], s.get_beta() - sStar.get_beta(), 1e-15) << k;
    alphas.push_back(servo.error()[3]);
  }
  EXPECT_NE(alphas[0], alphas[1]); // the pair count does change the sums
  EXPECT_NE(alphas[1], alphas[2]);
}

TEST(MomentServo, VelocityIsSaturatedWithItsDirectionKept)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  MomentServo servo(Scheme::Decoupled6Dof);
  servo.setLambda(100.0);
  servo.setDesiredDepth(kZstar);
  servo.setVelocityLimits(0.1, 0.2);
  const vpColVector v =
      servo.computeControlLaw(scene.correspondences(displacedPose(cdMo, 0.05, 0, 0.05, 0.1, 0, 0.5), cdMo));
  EXPECT_TRUE(servo.velocitySaturated());
  const double linear = std::hypot(v[0], v[1], v[2]);
  const double angular = std::hypot(v[3], v[4], v[5]);
  EXPECT_LE(linear, 0.1 + 1e-12);
  EXPECT_LE(angular, 0.2 + 1e-12);
  EXPECT_TRUE(std::abs(linear - 0.1) < 1e-12 || std::abs(angular - 0.2) < 1e-12);
}

TEST(MomentServo, ScaleRatioDepthTracksTheTrueDepth)
{
  const SyntheticScene scene = testScene();
  const vpHomogeneousMatrix cdMo = frontoParallelPose(kZstar);
  MomentServo servo = makeServo(Scheme::Decoupled4Dof);
  servo.setDepthMode(DepthMode::ScaleRatio);
  servo.computeControlLaw(scene.correspondences(displacedPose(cdMo, 0, 0, 0.1, 0, 0, 0.3), cdMo));
  EXPECT_NEAR(servo.lastDepth(), 0.2, 1e-9);
}

} // namespace
} // namespace siftvs
