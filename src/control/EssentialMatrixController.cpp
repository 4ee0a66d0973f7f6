#include <siftvs/control/EssentialMatrixController.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include <siftvs/Exception.h>

#include "PoseTwist.h"

namespace siftvs::control
{
namespace
{

using Clock = std::chrono::steady_clock;
using Matrix9 = Eigen::Matrix<double, 9, 9>;

// the second-smallest singular value of the epipolar system over the smallest: below it the points leave E
// undetermined (coplanar points or no parallax leave a family of solutions, as in the noise)
constexpr double kMinSingularGap = 3.0;
// the second-smallest singular value relative to the largest, for exact data (no noise to compare with; the
// normal equations' rounding leaves their eigenvalues ~1e-16 of the largest, singular values ~1e-8)
constexpr double kMinRelativeSingular = 1e-6;

// below this median parallax left by the best pure rotation (rad; 1.5 px at a 500 px focal length, a few times
// SIFT's localization noise) the translation is not observable: at 0.3 m it is about 1 mm
constexpr double kMinParallax = 0.003;
// correspondences whose Sampson residual exceeds this many times the median are left out of the refit of E
constexpr double kOutlierResidualFactor = 3.0;

// ms since t
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }


// all finite and > 0
bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }


// x = (x, y, 1) of a normalized point
Eigen::Vector3d homogeneous(const SiftPoint &p) { return Eigen::Vector3d(p.x, p.y, 1.0); }


// the least-squares E of x^T E x* = 0 over the correspondences \p use keeps (all when empty), from the normal
// equations; throws when the points leave it undetermined
Eigen::Matrix3d leastSquaresEssential(const Correspondences &correspondences, const std::vector<char> &use)
{
  Matrix9 normal = Matrix9::Zero();
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    if (!use.empty() && !use[k]) {
      continue;
    }
    const Eigen::Vector3d x = homogeneous(correspondences[k].current), xd = homogeneous(correspondences[k].desired);
    Eigen::Matrix<double, 9, 1> row;
    for (int i = 0; i < 3; ++i) {
      row.segment<3>(3 * i) = x[i] * xd;
    }
    normal.noalias() += row * row.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Matrix9> eigen(normal); // eigenvalues ascending = squared singular values
  const Eigen::Matrix<double, 9, 1> &s2 = eigen.eigenvalues();
  if (!(s2[1] > kMinSingularGap * kMinSingularGap * std::max(s2[0], 0.0) &&
        s2[1] > kMinRelativeSingular * kMinRelativeSingular * s2[8])) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    "EssentialMatrixController: the points do not determine E (coplanar, or no parallax)");
  }
  const Eigen::Matrix<double, 9, 1> e = eigen.eigenvectors().col(0);
  Eigen::Matrix3d E;
  E << e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8];
  return E;
}


// the first-order (Sampson) distance of a correspondence to x^T E x* = 0
double sampson(const Eigen::Matrix3d &E, const Correspondence &c)
{
  const Eigen::Vector3d x = homogeneous(c.current), xd = homogeneous(c.desired);
  const Eigen::Vector3d Exd = E * xd, Etx = E.transpose() * x;
  const double r = x.dot(Exd);
  const double d = Exd[0] * Exd[0] + Exd[1] * Exd[1] + Etx[0] * Etx[0] + Etx[1] * Etx[1];
  return d > 0.0 ? std::abs(r) / std::sqrt(d) : std::numeric_limits<double>::infinity();
}


// the rotation that best maps the desired bearings on the current ones (Kabsch), and the median angle it leaves
Eigen::Matrix3d bestRotation(const Correspondences &correspondences, std::vector<double> &scratch, double &residual)
{
  Eigen::Matrix3d H = Eigen::Matrix3d::Zero();
  for (const Correspondence &c : correspondences) {
    H.noalias() += homogeneous(c.current).normalized() * homogeneous(c.desired).normalized().transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d D = Eigen::Matrix3d::Identity();
  D(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  const Eigen::Matrix3d R = svd.matrixU() * D * svd.matrixV().transpose();
  scratch.clear();
  for (const Correspondence &c : correspondences) {
    const Eigen::Vector3d b = homogeneous(c.current).normalized(), a = R * homogeneous(c.desired).normalized();
    scratch.push_back(std::atan2(b.cross(a).norm(), b.dot(a)));
  }
  std::nth_element(scratch.begin(), scratch.begin() + static_cast<long>(scratch.size() / 2), scratch.end());
  residual = scratch[scratch.size() / 2];
  return R;
}


// the depths (Z*, Z) of one correspondence for the motion (R, t): Z x = R Z* x* + t, least squares; false for
// parallel rays
bool triangulate(const Eigen::Matrix3d &R, const Eigen::Vector3d &t, const Eigen::Vector3d &xd,
                 const Eigen::Vector3d &x, double &zd, double &z)
{
  const Eigen::Vector3d a = R * xd;
  const double aa = a.dot(a), bb = x.dot(x), ab = a.dot(x);
  const double det = aa * bb - ab * ab;
  if (!(det > 1e-12 * aa * bb)) {
    return false;
  }
  // [a, -x] (Z*, Z) = -t
  const double ra = -a.dot(t), rb = x.dot(t);
  zd = (bb * ra + ab * rb) / det;
  z = (ab * ra + aa * rb) / det;
  return true;
}


// the number of correspondences in front of both cameras for (R, t)
std::size_t inFront(const Eigen::Matrix3d &R, const Eigen::Vector3d &t, const Correspondences &correspondences)
{
  std::size_t count = 0;
  for (const Correspondence &c : correspondences) {
    double zd = 0.0, z = 0.0;
    if (triangulate(R, t, homogeneous(c.desired), homogeneous(c.current), zd, z) && zd > 0.0 && z > 0.0) {
      ++count;
    }
  }
  return count;
}


// the plane, once it and the gains are checked (the errors name this controller)
PlaneDepth checked(const PlaneDepth &plane, double gain, double maxLinear, double maxAngular)
{
  if (!(std::isfinite(plane.A) && std::isfinite(plane.B) && std::isfinite(plane.C) && plane.C > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "EssentialMatrixController: the desired plane must be finite and in front of the camera (C > 0)");
  }
  if (!(positiveFinite(gain) && positiveFinite(maxLinear) && positiveFinite(maxAngular))) {
    throw Exception(Exception::Code::InvalidArgument,
                    "EssentialMatrixController: the gain and the speed limits must be finite and > 0");
  }
  return plane;
}

} // namespace


// the plane checked as the homography controller checks it
EssentialMatrixController::EssentialMatrixController(const PlaneDepth &desiredPlane, double gain, double maxLinear,
                                                     double maxAngular)
  : m_plane(checked(desiredPlane, gain, maxLinear, maxAngular)), // before m_planar, which would name itself
    m_gain(gain),
    m_maxLinear(maxLinear),
    m_maxAngular(maxAngular),
    m_planar(desiredPlane, gain, maxLinear, maxAngular)
{}


// E, its decomposition by the points in front, the scale from the plane, the PBVS twist within the limits
const vpColVector &EssentialMatrixController::computeControlLaw(const Correspondences &correspondences)
{
  const auto t0 = Clock::now();
  if (correspondences.size() < kMinCorrespondences) {
    throw Exception(Exception::Code::TooFewCorrespondences,
                    "EssentialMatrixController: " + std::to_string(correspondences.size()) +
                        " correspondences, need >= " + std::to_string(kMinCorrespondences));
  }
  for (const Correspondence &c : correspondences) {
    if (!(std::isfinite(c.current.x) && std::isfinite(c.current.y) && std::isfinite(c.desired.x) &&
          std::isfinite(c.desired.y))) {
      throw Exception(Exception::Code::InvalidValue, "EssentialMatrixController: a correspondence is not finite");
    }
  }
  // too little parallax for a translation: the pure rotation, t = 0 (at the view itself E is undetermined)
  double parallax = 0.0;
  const Eigen::Matrix3d pureRotation = bestRotation(correspondences, m_ratios, parallax);
  if (parallax < kMinParallax) {
    return lawOn(pureRotation, Eigen::Vector3d::Zero(), 0.0, t0);
  }
  // E by least squares, then again without the correspondences far off it (verification lets some through);
  // points on one plane leave E undetermined but give that plane's homography
  Eigen::Matrix3d first;
  try {
    first = leastSquaresEssential(correspondences, {});
  }
  catch (const Exception &e) {
    if (e.code() != Exception::Code::DegeneratePointSet) {
      throw;
    }
    return planarLaw(correspondences);
  }
  m_ratios.clear();
  for (const Correspondence &c : correspondences) {
    m_ratios.push_back(sampson(first, c));
  }
  std::nth_element(m_ratios.begin(), m_ratios.begin() + static_cast<long>(m_ratios.size() / 2), m_ratios.end());
  const double limit = kOutlierResidualFactor * m_ratios[m_ratios.size() / 2];
  m_use.assign(correspondences.size(), 0);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < correspondences.size(); ++k) {
    m_use[k] = sampson(first, correspondences[k]) <= limit ? 1 : 0;
    kept += m_use[k];
  }
  Eigen::Matrix3d refit = first;
  if (kept >= kMinCorrespondences) {
    try {
      refit = leastSquaresEssential(correspondences, m_use);
    }
    catch (const Exception &e) { // the kept points alone too flat: the first fit stands
      if (e.code() != Exception::Code::DegeneratePointSet) {
        throw;
      }
    }
  }
  // E = U diag(1, 1, 0) V^T, U and V rotations; R = U W V^T or U W^T V^T, t = +-u3
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(refit, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d U = svd.matrixU(), V = svd.matrixV();
  if (U.determinant() < 0.0) {
    U.col(2) = -U.col(2);
  }
  if (V.determinant() < 0.0) {
    V.col(2) = -V.col(2);
  }
  Eigen::Matrix3d W;
  W << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const std::array<Eigen::Matrix3d, 2> rotations{U * W * V.transpose(), U * W.transpose() * V.transpose()};
  Eigen::Matrix3d R = rotations[0];
  Eigen::Vector3d t = U.col(2);
  std::size_t best = 0;
  for (const Eigen::Matrix3d &candidateR : rotations) {
    for (const double sign : {1.0, -1.0}) {
      const Eigen::Vector3d candidateT = sign * U.col(2);
      const std::size_t count = inFront(candidateR, candidateT, correspondences);
      if (count > best) {
        best = count;
        R = candidateR;
        t = candidateT;
      }
    }
  }
  if (2 * best < correspondences.size()) { // an E of nearly coplanar points, fitted to their noise
    return planarLaw(correspondences);
  }
  // the translation's length: the plane's depth over the unit-baseline depth, median over the points in front
  m_ratios.clear();
  for (const Correspondence &c : correspondences) {
    double zd = 0.0, z = 0.0;
    const double inversePlaneDepth = m_plane.A * c.desired.x + m_plane.B * c.desired.y + m_plane.C;
    if (inversePlaneDepth > 0.0 && triangulate(R, t, homogeneous(c.desired), homogeneous(c.current), zd, z) &&
        zd > 0.0 && z > 0.0) {
      m_ratios.push_back(1.0 / (inversePlaneDepth * zd));
    }
  }
  if (m_ratios.empty()) {
    throw Exception(Exception::Code::DegeneratePointSet, "EssentialMatrixController: no point meets the plane");
  }
  std::nth_element(m_ratios.begin(), m_ratios.begin() + static_cast<long>(m_ratios.size() / 2), m_ratios.end());
  return lawOn(R, t, m_ratios[m_ratios.size() / 2], t0);
}


// the plane's homography's twist, for points that leave E undetermined
const vpColVector &EssentialMatrixController::planarLaw(const Correspondences &correspondences)
{
  m_twist = m_planar.computeControlLaw(correspondences);
  m_error = m_planar.error();
  m_timings = m_planar.lastTimings();
  return m_twist;
}


// the pose's twist within the limits, timed
const vpColVector &EssentialMatrixController::lawOn(const Eigen::Matrix3d &R, const Eigen::Vector3d &t, double metres,
                                                    std::chrono::steady_clock::time_point t0)
{
  vpRotationMatrix cRd;
  vpTranslationVector ctd;
  for (unsigned int i = 0; i < 3; ++i) {
    ctd[i] = t[static_cast<int>(i)];
    for (unsigned int j = 0; j < 3; ++j) {
      cRd[i][j] = R(static_cast<int>(i), static_cast<int>(j));
    }
  }
  m_timings.features = msSince(t0);
  const auto t1 = Clock::now();
  if (!poseTwist(cRd, ctd, metres, m_gain, m_maxLinear, m_maxAngular, m_twist, m_error)) {
    throw Exception(Exception::Code::DegeneratePointSet, "EssentialMatrixController: the pose is not finite");
  }
  m_timings.control = msSince(t1);
  return m_twist;
}


// the rows of error()
std::vector<std::string> EssentialMatrixController::featureNames() const { return poseErrorNames(); }

} // namespace siftvs::control
