#include "PhotometricController.h"

#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <siftvs/Exception.h>
#include <siftvs/TwistLimits.h>

#include "Numeric.h"


namespace siftvs::control
{
namespace
{

constexpr unsigned int kMinHalfSide = 48; // vpFeatureLuminance leaves 10 px each side: keep a usable middle
constexpr std::array<unsigned int, 4> kAxes4Dof = {0, 1, 2, 5}; // vx, vy, vz, wz

// ms between two time points
double milliseconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}


// pixel (i, j) of the half image averages full pixels 2i, 2i+1: its centre is at full coordinate 2i + 0.5
vpCameraParameters halved(const vpCameraParameters &cam, unsigned int factor)
{
  const double f = static_cast<double>(factor);
  const double shift = 0.5 * (f - 1.0);
  return vpCameraParameters(cam.get_px() / f, cam.get_py() / f, (cam.get_u0() - shift) / f, (cam.get_v0() - shift) / f);
}


// the intrinsics, checked: finite focal lengths > 0 and a finite principal point
const vpCameraParameters &checkedCamera(const vpCameraParameters &cam)
{
  if (!detail::isPositiveFinite(cam.get_px()) || !detail::isPositiveFinite(cam.get_py()) ||
      !std::isfinite(cam.get_u0()) || !std::isfinite(cam.get_v0())) {
    throw Exception(Exception::Code::InvalidArgument,
                    "photometric: the camera's focal lengths must be finite and > 0, its principal point finite");
  }
  return cam;
}


// the (vx, vy, vz, wz) block of a 6x6 matrix
Eigen::Matrix4d axes4Dof(const Eigen::Matrix<double, 6, 6> &H)
{
  Eigen::Matrix4d A;
  for (unsigned int r = 0; r < 4; ++r) {
    for (unsigned int c = 0; c < 4; ++c) {
      A(r, c) = H(kAxes4Dof[r], kAxes4Dof[c]);
    }
  }
  return A;
}

} // namespace


// I* at half resolution, its features and L*, H* once
PhotometricController::PhotometricController(const BaselineSettings &settings, const vpImage<unsigned char> &reference,
                                             const vpCameraParameters &camera)
  : m_settings(checkedBaselineSettings(settings, "photometric")),
    m_fullRows(reference.getRows()),
    m_fullCols(reference.getCols()),
    m_camera(halved(checkedCamera(camera), kDownsample))
{
  const unsigned int rows = m_fullRows / kDownsample, cols = m_fullCols / kDownsample;
  if (rows < kMinHalfSide || cols < kMinHalfSide) {
    throw Exception(Exception::Code::InvalidArgument,
                    "photometric: the reference image is " + std::to_string(m_fullCols) + "x" +
                        std::to_string(m_fullRows) + ", at least " + std::to_string(kDownsample * kMinHalfSide) +
                        " pixels a side are needed");
  }
  m_halfRef.resize(rows, cols);
  m_half.resize(rows, cols);
  downsample(reference, m_halfRef);
  for (vpFeatureLuminance *feature : {&m_desired, &m_current}) {
    feature->init(rows, cols, settings.desiredDepth); // before the camera: init() resets it
    feature->setCameraParameters(m_camera);
  }
  m_desired.buildFrom(m_halfRef);
  m_desired.interaction(m_Lstar);
  for (unsigned int a = 0; a < 6; ++a) {
    for (unsigned int b = 0; b < 6; ++b) {
      double sum = 0.0;
      for (unsigned int r = 0; r < m_Lstar.getRows(); ++r) {
        sum += m_Lstar[r][a] * m_Lstar[r][b];
      }
      m_H(a, b) = sum;
    }
  }
  m_error.resize(m_Lstar.getRows(), 0.0);
  requireTexture();
}


// H* on the servoed axes must be invertible: a blank or one-directional reference gives the law nothing to solve
void PhotometricController::requireTexture() const
{
  const Eigen::MatrixXd A = m_settings.dof == 6 ? Eigen::MatrixXd(m_H) : Eigen::MatrixXd(axes4Dof(m_H));
  const Eigen::VectorXd eigenvalues = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues(); // ascending
  if (!(eigenvalues[0] > kMinConditioning * eigenvalues[eigenvalues.size() - 1])) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    "photometric: the reference image has too little texture (its intensity gradients do not "
                    "determine every servoed axis); photometric servoing needs a textured view");
  }
}


// 2x2 block means, rounded
static_assert(PhotometricController::kDownsample == 2, "downsample() averages 2x2 blocks");
void PhotometricController::downsample(const vpImage<unsigned char> &full, vpImage<unsigned char> &half)
{
  for (unsigned int i = 0; i < half.getRows(); ++i) {
    const unsigned char *top = full[kDownsample * i];
    const unsigned char *bottom = full[kDownsample * i + 1];
    unsigned char *out = half[i];
    for (unsigned int j = 0; j < half.getCols(); ++j) {
      const unsigned int k = kDownsample * j;
      out[j] = static_cast<unsigned char>((top[k] + top[k + 1] + bottom[k] + bottom[k + 1] + 2u) / 4u);
    }
  }
}


// the image, not correspondences
const vpColVector &PhotometricController::computeControlLaw(const Correspondences &)
{
  throw Exception(Exception::Code::InvalidArgument,
                  "photometric: servoes on the camera image, not on correspondences (Observer::observeImage)");
}


// a new run: the Levenberg-Marquardt stage again, no lowest error yet
void PhotometricController::startRun()
{
  m_calls = 0;
  m_diverging = 0;
  m_sinceLowest = 0;
  m_lowestSse = 0.0;
  m_firstSse = 0.0;
  m_sse = 0.0;
}


// (mu diag(H) + H) x = g on the servoed axes; v = -lambda x, limited
void PhotometricController::solveTwist(const Eigen::Matrix<double, 6, 1> &g, double mu)
{
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Zero();
  if (m_settings.dof == 6) {
    Hessian A = m_H;
    A.diagonal() *= 1.0 + mu;
    x = A.ldlt().solve(g);
  }
  else {
    Eigen::Matrix4d A = axes4Dof(m_H);
    A.diagonal() *= 1.0 + mu;
    Eigen::Vector4d b;
    for (unsigned int r = 0; r < 4; ++r) {
      b[r] = g[kAxes4Dof[r]];
    }
    const Eigen::Vector4d y = A.ldlt().solve(b);
    for (unsigned int r = 0; r < 4; ++r) {
      x[kAxes4Dof[r]] = y[r];
    }
  }
  for (unsigned int i = 0; i < 6; ++i) {
    m_twist[i] = -m_settings.gain * x[i];
  }
  saturateTwist(m_twist, m_settings.maxLinear, m_settings.maxAngular); // throws InvalidValue on a NaN
}


// the two stop rules on the error's course
void PhotometricController::checkProgress(double sse)
{
  if (m_calls == 0 || sse < kProgress * m_lowestSse) {
    m_lowestSse = sse;
    m_sinceLowest = 0;
  }
  else {
    ++m_sinceLowest;
  }
  m_diverging = sse > kDivergenceFactor * m_lowestSse ? m_diverging + 1 : 0;
  if (m_diverging >= kDivergenceIterations) {
    throw Exception(Exception::Code::InvalidValue,
                    "photometric: the image error has stayed above " + std::to_string(kDivergenceFactor).substr(0, 3) +
                        " times its lowest for " + std::to_string(kDivergenceIterations) +
                        " iterations (diverging: the target leaving the view, or an occluder)");
  }
  if (m_sinceLowest >= kStallIterations) {
    throw Exception(Exception::Code::InvalidValue,
                    "photometric: the image error has not decreased for " + std::to_string(kStallIterations) +
                        " iterations (a local minimum: outside the basin, or the scene no longer looks like the "
                        "reference)");
  }
}


// e = I - I*, g = L*^T e, the law; the stop rules
const vpColVector &PhotometricController::computeImageControlLaw(const vpImage<unsigned char> &image)
{
  if (image.getRows() != m_fullRows || image.getCols() != m_fullCols) {
    throw Exception(Exception::Code::InvalidArgument, "photometric: the image is " + std::to_string(image.getCols()) +
                                                          "x" + std::to_string(image.getRows()) + ", the reference " +
                                                          std::to_string(m_fullCols) + "x" +
                                                          std::to_string(m_fullRows));
  }
  const auto start = Clock::now();
  downsample(image, m_half);
  m_current.buildFrom(m_half);
  m_current.error(m_desired, m_error);
  Eigen::Matrix<double, 6, 1> g = Eigen::Matrix<double, 6, 1>::Zero();
  double sse = 0.0;
  for (unsigned int r = 0; r < m_Lstar.getRows(); ++r) {
    const double e = m_error[r];
    const double *row = m_Lstar[r];
    for (unsigned int a = 0; a < 6; ++a) {
      g[a] += row[a] * e;
    }
    sse += e * e;
  }
  const auto built = Clock::now();

  if (m_calls == 0) {
    m_firstSse = sse;
  }
  checkProgress(sse);
  solveTwist(g, m_calls < kLevenbergMarquardtIterations ? kMuLevenbergMarquardt : kMuGaussNewton);
  ++m_calls;
  m_sse = sse;
  m_timings = {milliseconds(start, built), milliseconds(built, Clock::now())};
  return m_twist;
}

} // namespace siftvs::control
