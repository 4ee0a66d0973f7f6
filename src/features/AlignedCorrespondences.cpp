#include <siftvs/AlignedCorrespondences.h>

#include <cmath>

#include <siftvs/CorrespondenceChecks.h>

namespace siftvs
{

// orientation error, de-rotation and per-point interaction matrices
void AlignedCorrespondences::build(const Correspondences &correspondences, const PlaneDepth &depth)
{
  const char *who = "AlignedCorrespondences";
  checkCorrespondences(correspondences, 1, who);
  checkDepth(correspondences, depth, who);
  const std::size_t n = correspondences.size();

  // circular means first: they make the arithmetic mean immune to the +-pi cut
  double sinDiff = 0.0, cosDiff = 0.0, sinDes = 0.0, cosDes = 0.0;
  for (const auto &c : correspondences) {
    const double d = c.current.angle - c.desired.angle;
    sinDiff += std::sin(d);
    cosDiff += std::cos(d);
    sinDes += std::sin(c.desired.angle);
    cosDes += std::cos(c.desired.angle);
  }
  const double circularDiff = std::atan2(sinDiff, cosDiff);
  m_desiredMeanOrientation = std::atan2(sinDes, cosDes);

  m_derotated.resize(n);
  m_derotatedL.resize(n);
  m_desired.resize(n);
  m_current.resize(n);
  m_desiredKeypoints.resize(n);
  m_inverseDepth.resize(n);
  m_depth = depth;

  double meanOffset = 0.0;
  m_orientationErrorL.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const Correspondence &c = correspondences[i];
    meanOffset += wrapAngle(c.current.angle - c.desired.angle - circularDiff);
    m_orientationErrorL += orientationInteraction(c.current.x, c.current.y, c.current.angle, depth);
    m_current[i] = c.current;
    m_desiredKeypoints[i] = c.desired;
    m_desired[i] = Eigen::Vector2d(c.desired.x, c.desired.y);
    m_inverseDepth[i] = depth.inverseDepth(c.current.x, c.current.y);
  }
  const double invN = 1.0 / static_cast<double>(n);
  m_orientationError = wrapAngle(circularDiff + meanOffset * invN);
  m_orientationErrorL *= invN;

  // p' = R(-Delta) p;  L' = R(-Delta) L_p + (y', -x')^T L_Delta
  const double cd = std::cos(m_orientationError);
  const double sd = std::sin(m_orientationError);
  Eigen::Matrix2d R;
  R << cd, sd, -sd, cd;
  for (std::size_t i = 0; i < n; ++i) {
    const SiftPoint &p = m_current[i];
    const Eigen::Vector2d q = R * Eigen::Vector2d(p.x, p.y);
    m_derotated[i] = q;
    m_derotatedL[i].noalias() = R * pointInteraction(p.x, p.y, m_inverseDepth[i]);
    m_derotatedL[i].row(0) += q.y() * m_orientationErrorL;
    m_derotatedL[i].row(1) -= q.x() * m_orientationErrorL;
  }
}

} // namespace siftvs
