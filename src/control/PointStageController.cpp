#include "PointStageController.h"

#include <algorithm>
#include <cmath>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::control
{

// both stages and the threshold, checked
PointStageController::PointStageController(std::unique_ptr<TwistController> moments, double handOverError,
                                           std::unique_ptr<TwistController> points)
  : m_moments(std::move(moments)), m_points(std::move(points)), m_handOverError(handOverError)
{
  if (!m_moments || !m_points) {
    throw Exception(Exception::Code::InvalidArgument, "PointStageController: both stages must be given");
  }
  if (!detail::isPositiveFinite(handOverError)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "PointStageController: the hand-over distance must be finite and > 0");
  }
}


// the moment servo's twist until the points are near, point IBVS's from then on
const vpColVector &PointStageController::computeControlLaw(const Correspondences &c)
{
  // the moment features at every iteration: error() and the logs stay theirs, and the call checks the input
  const vpColVector &momentTwist = m_moments->computeControlLaw(c);
  if (!m_onPoints) {
    m_distances.resize(c.size());
    for (std::size_t i = 0; i < c.size(); ++i) {
      m_distances[i] = std::hypot(c[i].current.x - c[i].desired.x, c[i].current.y - c[i].desired.y);
    }
    const auto middle = m_distances.begin() + static_cast<std::ptrdiff_t>(m_distances.size() / 2);
    std::nth_element(m_distances.begin(), middle, m_distances.end());
    m_onPoints = !m_distances.empty() && *middle < m_handOverError;
  }
  if (!m_onPoints) {
    m_timings = m_moments->lastTimings();
    return momentTwist;
  }
  const vpColVector &pointTwist = m_points->computeControlLaw(c);
  const ControllerTimings moments = m_moments->lastTimings(), points = m_points->lastTimings();
  m_timings = {moments.features + points.features, moments.control + points.control};
  return pointTwist;
}


// a new run starts on the moment features
void PointStageController::startRun()
{
  m_onPoints = false;
  m_moments->startRun();
  m_points->startRun();
}

} // namespace siftvs::control
