/*!
  \file CorrespondenceChecks.h
  \brief Input validation shared by every feature: counts, finite values, positive scales, spread.

  Internal to siftvs::features: beside its sources in src/features, not installed.
*/
#ifndef SIFTVS_SRC_FEATURES_CORRESPONDENCECHECKS_H
#define SIFTVS_SRC_FEATURES_CORRESPONDENCECHECKS_H

#include <cstddef>

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/PlaneDepth.h>
#include <siftvs/SiftPoint.h>

namespace siftvs
{

/*!
  \brief Largest accepted |x|, |y| and scale of a keypoint, and |angle| in rad. A point 1000 focal
  lengths off the axis is 89.94 deg from it, beyond any camera's view; past this, products in the
  interaction matrices could overflow to infinity.
*/
constexpr double kMaxKeypointMagnitude = 1e3;
/*!
  \brief Smallest accepted keypoint scale (normalized units): a thousandth of a pixel at a focal length
  of 1000 px, far below any SIFT keypoint. Smaller scales made the features' scale ratios overflow to
  infinity (fuzz_features: a desired scale of 1.5e-154).
*/
constexpr double kMinKeypointScale = 1e-6;
//! Largest accepted inverse depth (1/m) at a keypoint: a depth of at least 1 micrometre.
constexpr double kMaxInverseDepth = 1e6;

/*!
  \brief Throws unless every field of \p c is finite, both scales are > 0, and every field is within
  kMaxKeypointMagnitude and both scales at least kMinKeypointScale.
  \param c the correspondence; \param index its position in its set, for the message;
  \param who name of the caller.
  \throw siftvs::Exception InvalidValue.
*/
void checkCorrespondence(const Correspondence &c, std::size_t index, const char *who);

/*!
  \brief Throws unless \p c has at least \p minCount entries.
  \throw siftvs::Exception TooFewCorrespondences.
*/
void checkCount(const Correspondences &c, std::size_t minCount, const char *who);

/*!
  \brief Throws unless \p c has at least \p minCount entries, every field finite and every scale > 0.
  \param c the correspondences; \param minCount fewest accepted;
  \param who name of the caller, put at the start of the message.
  \throw siftvs::Exception TooFewCorrespondences or InvalidValue.
*/
void checkCorrespondences(const Correspondences &c, std::size_t minCount, const char *who);

/*!
  \brief Throws when the current points are coincident or collinear.

  The 2x2 covariance of the current points (kept by AlignedCorrespondences::build(); the de-rotation
  does not change its eigenvalues), normalized units, must have a largest eigenvalue above
  \f$ (10^{-6})^2 \f$ and a ratio smallest/largest above \p minEigenRatio. O(1).
  \throw siftvs::Exception DegeneratePointSet.
*/
void checkSpread(const AlignedCorrespondences &aligned, double minEigenRatio, const char *who);

} // namespace siftvs

#endif
