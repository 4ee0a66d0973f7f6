#include <siftvs/AlignedCorrespondences.h>

#include <algorithm>
#include <cmath>
#include <string>

#include <siftvs/Exception.h>

#include "CorrespondenceChecks.h"
#include "KeypointKinematics.h"

namespace siftvs
{
namespace
{

// The first pass's sums: the circular means of the orientation differences and of the desired
// orientations, and the moments of the current points (for their spread)
struct InputSums
{
  double sinDiff = 0.0, cosDiff = 0.0, sinDes = 0.0, cosDes = 0.0;
  double sx = 0.0, sy = 0.0, sxx = 0.0, syy = 0.0, sxy = 0.0;
};


// throws TooFewCorrespondences (none) or InvalidValue (a NaN or infinite plane coefficient)
void checkInputs(std::size_t n, const PlaneDepth &depth, const char *who)
{
  if (n == 0) {
    throw Exception(Exception::Code::TooFewCorrespondences, std::string(who) + ": no correspondences");
  }
  if (!std::isfinite(depth.A) || !std::isfinite(depth.B) || !std::isfinite(depth.C)) {
    throw Exception(Exception::Code::InvalidValue,
                    std::string(who) + ": depth plane has a NaN or infinite coefficient");
  }
}


// throws InvalidValue unless the plane's depth at correspondence i is positive and at least 1 um
void checkDepthAt(const Correspondence &c, std::size_t i, const PlaneDepth &depth, const char *who)
{
  const double inverseDepth = depth.inverseDepth(c.current.x, c.current.y);
  if (!(inverseDepth > 0.0)) {
    throw Exception(Exception::Code::InvalidValue, std::string(who) +
                                                       ": depth plane gives a non-positive depth at correspondence " +
                                                       std::to_string(i));
  }
  if (!(inverseDepth <= kMaxInverseDepth)) { // also catches an overflow of A x + B y + C
    throw Exception(Exception::Code::InvalidValue,
                    std::string(who) + ": depth plane gives a depth below 1 micrometre at correspondence " +
                        std::to_string(i));
  }
}


// validation, circular means (they make the arithmetic mean immune to the +-pi cut) and the
// moments of the current points for the spread (eigenvalues do not change with the de-rotation)
InputSums scanCorrespondences(const Correspondences &correspondences, const PlaneDepth &depth, const char *who)
{
  InputSums s;
  for (std::size_t i = 0; i < correspondences.size(); ++i) {
    const Correspondence &c = correspondences[i];
    checkCorrespondence(c, i, who);
    checkDepthAt(c, i, depth, who);
    const double d = c.current.angle - c.desired.angle;
    s.sinDiff += std::sin(d);
    s.cosDiff += std::cos(d);
    s.sinDes += std::sin(c.desired.angle);
    s.cosDes += std::cos(c.desired.angle);
    s.sx += c.current.x;
    s.sy += c.current.y;
    s.sxx += c.current.x * c.current.x;
    s.syy += c.current.y * c.current.y;
    s.sxy += c.current.x * c.current.y;
  }
  return s;
}


// eigenvalues (largest, smallest) of the current points' covariance from their moments
std::pair<double, double> spreadOf(const InputSums &s, double invN)
{
  const double mx = s.sx * invN, my = s.sy * invN;
  const double cxx = std::max(0.0, s.sxx * invN - mx * mx), cyy = std::max(0.0, s.syy * invN - my * my);
  const double cxy = s.sxy * invN - mx * my;
  const double mean = 0.5 * (cxx + cyy);
  const double dev = std::sqrt(0.25 * (cxx - cyy) * (cxx - cyy) + cxy * cxy);
  return {mean + dev, std::max(0.0, mean - dev)};
}

} // namespace


// the keypoints and inverse depths kept, and the orientation error (the circular mean plus the mean
// wrapped offset from it) with its interaction row
void AlignedCorrespondences::storeKeypoints(const Correspondences &correspondences, const PlaneDepth &depth,
                                            double circularDiff, double invN)
{
  double meanOffset = 0.0;
  m_orientationErrorL.setZero();
  for (std::size_t i = 0; i < correspondences.size(); ++i) {
    const Correspondence &c = correspondences[i];
    meanOffset += wrapAngle(c.current.angle - c.desired.angle - circularDiff);
    m_orientationErrorL += orientationInteraction(c.current.x, c.current.y, c.current.angle, depth);
    m_current[i] = c.current;
    m_desiredKeypoints[i] = c.desired;
    m_desired[i] = Eigen::Vector2d(c.desired.x, c.desired.y);
    m_inverseDepth[i] = depth.inverseDepth(c.current.x, c.current.y);
  }
  m_orientationError = wrapAngle(circularDiff + meanOffset * invN);
  m_orientationErrorL *= invN;
}


// p' = R(-Delta) p;  L' = R(-Delta) L_p + (y', -x')^T L_Delta
void AlignedCorrespondences::derotate()
{
  const double cd = std::cos(m_orientationError);
  const double sd = std::sin(m_orientationError);
  Eigen::Matrix2d R;
  R << cd, sd, -sd, cd;
  for (std::size_t i = 0; i < m_current.size(); ++i) {
    const SiftPoint &p = m_current[i];
    const Eigen::Vector2d q = R * Eigen::Vector2d(p.x, p.y);
    m_derotated[i] = q;
    m_derotatedL[i].noalias() = R * pointInteraction(p.x, p.y, m_inverseDepth[i]);
    m_derotatedL[i].row(0) += q.y() * m_orientationErrorL;
    m_derotatedL[i].row(1) -= q.x() * m_orientationErrorL;
  }
}


// orientation error, de-rotation and per-point interaction matrices; each correspondence is
// validated once, in the first pass that reads it, before anything is written
void AlignedCorrespondences::build(const Correspondences &correspondences, const PlaneDepth &depth)
{
  const char *who = "AlignedCorrespondences";
  const std::size_t n = correspondences.size();
  checkInputs(n, depth, who);
  const InputSums sums = scanCorrespondences(correspondences, depth, who);
  const double invN = 1.0 / static_cast<double>(n);
  const double circularDiff = std::atan2(sums.sinDiff, sums.cosDiff);
  m_desiredMeanOrientation = std::atan2(sums.sinDes, sums.cosDes);
  m_spread = spreadOf(sums, invN);

  m_derotated.resize(n);
  m_derotatedL.resize(n);
  m_desired.resize(n);
  m_current.resize(n);
  m_desiredKeypoints.resize(n);
  m_inverseDepth.resize(n);
  m_depth = depth;
  storeKeypoints(correspondences, depth, circularDiff, invN);
  derotate();
}

} // namespace siftvs
