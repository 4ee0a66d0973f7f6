/*!
  \file TwistLimits.h
  \brief Speed limits for a camera twist (siftvs::Twist, Types.h) that keep its direction.
*/
#ifndef SIFTVS_TWISTLIMITS_H
#define SIFTVS_TWISTLIMITS_H

#include <visp3/core/vpColVector.h>

#include <siftvs/Types.h>

namespace siftvs
{

/*!
  \brief Scales the whole twist \p v (m/s, rad/s) by one factor so that |(vx, vy, vz)| <=
  \p maxLinear and |(wx, wy, wz)| <= \p maxAngular.
  \return the factor applied (1 when within limits).
  \throw siftvs::Exception InvalidValue if \p v has a NaN or infinite entry, InvalidArgument for
  non-positive limits.
*/
double saturateTwist(Twist &v, double maxLinear, double maxAngular);

//! As saturateTwist(Twist &, ...) on a vpColVector. \throw siftvs::Exception InvalidArgument for a size other than 6.
double saturateTwist(vpColVector &v, double maxLinear, double maxAngular);

} // namespace siftvs

#endif
