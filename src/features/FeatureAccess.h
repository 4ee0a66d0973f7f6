/*!
  \file FeatureAccess.h
  \brief What siftvs's own tests and benchmarks read of the features' internals, which the public
  headers keep behind a pointer (the pairs of the last line-distortion build).

  Internal to siftvs::features: beside its sources in src/features, not installed.
*/
#ifndef SIFTVS_SRC_FEATURES_FEATUREACCESS_H
#define SIFTVS_SRC_FEATURES_FEATUREACCESS_H

#include <siftvs/FeatureLineDistortion.h>

#include "LineDistortionMoments.h"
#include "LineDistortionPairSelection.h"

namespace siftvs
{
namespace detail
{

//! The friend of the public features that hands out their internal state (read only).
struct FeatureAccess
{
  //! The moments of \p feature's last build (its values, rows and pairs).
  static const LineDistortionMoments &moments(const FeatureLineDistortion &feature);
};

} // namespace detail

//! The pairs of \p feature's last build (input indices of its correspondences), for the tests.
const LineDistortionPairSelection &lineDistortionPairs(const FeatureLineDistortion &feature);

} // namespace siftvs

#endif
