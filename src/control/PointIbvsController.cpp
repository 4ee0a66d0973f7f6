#include "PointIbvsController.h"

namespace siftvs::control
{

// one point feature per correspondence, all at depth Z*
const vpColVector &PointIbvsController::computeControlLaw(const Correspondences &c)
{
  requireAtLeast(c, 4, "point IBVS");
  const auto start = Clock::now();
  const double Z = settings().desiredDepth;
  m_current.resize(c.size());
  m_desired.resize(c.size());
  vpServo task;
  configure(task, vpServo::CURRENT);
  for (std::size_t i = 0; i < c.size(); ++i) {
    m_current[i].buildFrom(c[i].current.x, c[i].current.y, Z);
    m_desired[i].buildFrom(c[i].desired.x, c[i].desired.y, Z);
    task.addFeature(m_current[i], m_desired[i]);
  }
  return finish(task, start, Clock::now());
}

} // namespace siftvs::control
