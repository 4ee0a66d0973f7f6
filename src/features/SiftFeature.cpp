#include <siftvs/SiftFeature.h>

#include <atomic>
#include <iostream>

#include <siftvs/Exception.h>

#include "KeypointKinematics.h"

namespace siftvs
{

// depth the desired side uses for its own interaction matrix
void SiftFeature::setDesiredDepth(const PlaneDepth &depth)
{
  m_desiredDepth = depth;
  m_desiredDepthSet = true;
  m_desiredViewValid = false;
}


// s - s* over the selected rows, angles wrapped; s* must be this feature's pair
vpColVector SiftFeature::error(const vpBasicFeature &s_star, unsigned int select)
{
  const auto *star = dynamic_cast<const SiftFeature *>(&s_star);
  if (star == nullptr || !m_isBuilt || m_isDesired || !star->m_isDesired || star->m_pairId != m_pairId ||
      star->dim_s != dim_s) {
    throw Exception(Exception::Code::InvalidArgument,
                    "siftvs feature error(): s* must be the desired feature filled by the same "
                    "buildFrom(..., s_star) as s; add them to vpServo as addFeature(s, s_star)");
  }
  const unsigned int wrapMask = angularRows();
  vpColVector e(getDimension(select));
  unsigned int k = 0;
  for (unsigned int i = 0; i < dim_s; ++i) {
    if (FEATURE_LINE[i] & select) {
      const double d = s[i] - s_star[i];
      e[k++] = (wrapMask & (1u << i)) ? wrapAngle(d) : d;
    }
  }
  return e;
}


// dimension and a zero state (the zero state is also what vpServo uses as a default s*)
void SiftFeature::initDimension(unsigned int dimension)
{
  dim_s = dimension;
  nbParameters = 0;
  s.resize(dimension);
  s = 0.0;
}


// records the pairing and hands the desired side its keypoints
void SiftFeature::pairWith(const AlignedCorrespondences &current, SiftFeature &desired)
{
  static std::atomic<std::uint64_t> pairs{0};
  m_pairId = ++pairs;
  desired.m_pairId = m_pairId;
  m_isDesired = false;
  m_isBuilt = true;
  desired.m_isDesired = true;
  desired.m_isBuilt = true;
  desired.m_desiredViewValid = false;
  if (!desired.m_desiredDepthSet) {
    desired.m_desiredDepth = current.depth();
  }
  const std::size_t n = current.size();
  desired.m_desiredSide.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    desired.m_desiredSide[i].current = current.desiredKeypoint(i);
    desired.m_desiredSide[i].desired = current.desiredKeypoint(i);
  }
}


// the desired keypoints seen as a current view, built on first use after a pairing
const AlignedCorrespondences &SiftFeature::desiredView()
{
  if (!m_desiredViewValid) {
    m_desiredView.build(m_desiredSide, m_desiredDepth);
    m_desiredViewValid = true;
  }
  return m_desiredView;
}


// the convenience overloads' preparation, in a reused buffer
const AlignedCorrespondences &SiftFeature::prepare(const Correspondences &correspondences, const PlaneDepth &depth)
{
  m_prepared.build(correspondences, depth);
  return m_prepared;
}


// one line with the selected values
void SiftFeature::printValues(const char *name, std::initializer_list<const char *> labels, unsigned int select) const
{
  std::cout << name << ':';
  unsigned int i = 0;
  for (const char *label : labels) {
    if (i < dim_s && (FEATURE_LINE[i] & select)) {
      std::cout << ' ' << label << " = " << s[i];
    }
    ++i;
  }
  std::cout << std::endl;
}


// selected rows into a ViSP matrix
vpMatrix SiftFeature::selectRows(const Row6 *rows, unsigned int select) const
{
  vpMatrix L(getDimension(select), 6);
  unsigned int k = 0;
  for (unsigned int i = 0; i < dim_s; ++i) {
    if (FEATURE_LINE[i] & select) {
      for (unsigned int j = 0; j < 6; ++j) {
        L[k][j] = rows[i][j];
      }
      ++k;
    }
  }
  return L;
}


// guard for methods that need a built feature
void SiftFeature::checkBuilt(const char *who) const
{
  if (!m_isBuilt) {
    throw Exception(Exception::Code::NotInitialized, std::string(who) + ": call buildFrom() first");
  }
}

} // namespace siftvs
