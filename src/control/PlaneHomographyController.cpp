#include <siftvs/control/PlaneHomographyController.h>

#include <chrono>
#include <cmath>

#include <visp3/vision/vpHomography.h>

#include <siftvs/Exception.h>

#include "PoseTwist.h"

namespace siftvs::control
{
namespace
{

using Clock = std::chrono::steady_clock;

// ms since t
double msSince(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }


// all finite and > 0
bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

} // namespace


// n* and d* from the inverse-depth plane: (A, B, C) = n / d
PlaneHomographyController::PlaneHomographyController(const PlaneDepth &desiredPlane, double gain, double maxLinear,
                                                     double maxAngular)
  : m_gain(gain), m_maxLinear(maxLinear), m_maxAngular(maxAngular)
{
  const double norm =
      std::sqrt(desiredPlane.A * desiredPlane.A + desiredPlane.B * desiredPlane.B + desiredPlane.C * desiredPlane.C);
  if (!(std::isfinite(norm) && desiredPlane.C > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "PlaneHomographyController: the desired plane must be finite and in front of the camera (C > 0)");
  }
  if (!(positiveFinite(gain) && positiveFinite(maxLinear) && positiveFinite(maxAngular))) {
    throw Exception(Exception::Code::InvalidArgument,
                    "PlaneHomographyController: the gain and the speed limits must be finite and > 0");
  }
  m_normal[0] = desiredPlane.A / norm;
  m_normal[1] = desiredPlane.B / norm;
  m_normal[2] = desiredPlane.C / norm;
  m_distance = 1.0 / norm;
}


// the homography, its decomposition with the known normal, the PBVS twist within the limits
const vpColVector &PlaneHomographyController::computeControlLaw(const Correspondences &correspondences)
{
  const auto t0 = Clock::now();
  if (correspondences.size() < kMinCorrespondences) {
    throw Exception(Exception::Code::TooFewCorrespondences,
                    "PlaneHomographyController: " + std::to_string(correspondences.size()) +
                        " correspondences, need >= " + std::to_string(kMinCorrespondences));
  }
  m_xd.clear();
  m_yd.clear();
  m_xc.clear();
  m_yc.clear();
  for (const Correspondence &c : correspondences) {
    if (!(std::isfinite(c.current.x) && std::isfinite(c.current.y) && std::isfinite(c.desired.x) &&
          std::isfinite(c.desired.y))) {
      throw Exception(Exception::Code::InvalidValue, "PlaneHomographyController: a correspondence is not finite");
    }
    m_xd.push_back(c.desired.x);
    m_yd.push_back(c.desired.y);
    m_xc.push_back(c.current.x);
    m_yc.push_back(c.current.y);
  }
  vpRotationMatrix cRd;
  vpTranslationVector ctd; // over d*
  try {
    vpHomography cHd;
    vpHomography::DLT(m_xd, m_yd, m_xc, m_yc, cHd, true);
    vpColVector n;
    cHd.computeDisplacement(m_normal, cRd, ctd, n);
  }
  catch (const vpException &e) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    std::string("PlaneHomographyController: no homography: ") + e.getStringMessage());
  }
  m_timings.features = msSince(t0);
  const auto t1 = Clock::now();
  if (!poseTwist(cRd, ctd, m_distance, m_gain, m_maxLinear, m_maxAngular, m_twist, m_error)) {
    throw Exception(Exception::Code::DegeneratePointSet, "PlaneHomographyController: the decomposition is not finite");
  }
  m_timings.control = msSince(t1);
  return m_twist;
}


// the rows of error()
std::vector<std::string> PlaneHomographyController::featureNames() const { return poseErrorNames(); }

} // namespace siftvs::control
