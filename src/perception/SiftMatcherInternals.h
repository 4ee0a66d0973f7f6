/*!
  \file SiftMatcherInternals.h
  \brief What the library's other parts and its tests reach of a SiftMatcher beyond its public interface:
  matching an image whose features were extracted already, and the patches of the last refinement.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_SIFTMATCHERINTERNALS_H
#define SIFTVS_PERCEPTION_SIFTMATCHERINTERNALS_H

#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <siftvs/perception/SiftMatcher.h>

#include "PatchRefiner.h"

namespace siftvs::perception
{

/*!
  \brief The SIFT keypoints (full-resolution px, OpenCV's convention) and descriptors (CV_32F, one 128-row per
  keypoint) of one image, extracted with a matcher's SiftOptions by SiftExtractor (as Reference does). Both are
  referenced, not owned.
*/
struct ExtractedFeatures
{
  const std::vector<cv::KeyPoint> &keypoints; //!< the image's keypoints
  const cv::Mat &descriptors;                 //!< their descriptors, same order
};

//! \brief Reaches a SiftMatcher's private state (a friend of SiftMatcher); defined in SiftMatcher.cpp.
struct SiftMatcherInternals
{
  /*!
    \brief As SiftMatcher::match(I, out) with the image's features given rather than extracted: the same
    correspondences and statistics when \p features are what the matcher would extract from \p I
    (MatchStats::extractMs is then the time of their copy). One image matched against many references is extracted once.
    \throw siftvs::Exception as match(), and InvalidArgument when \p features are not one descriptor per keypoint.
  */
  static void matchExtracted(SiftMatcher &matcher, const vpImage<unsigned char> &I, const ExtractedFeatures &features,
                             Correspondences &out);

  //! One refined patch per SiftMatcher::lastMatches() entry when the last correspondences were refined; empty
  //! otherwise (refinement off, MatchStats::refineFallback, or the last match() threw). Valid until the next match().
  static const std::vector<RefinedPatch> &lastRefinedPatches(const SiftMatcher &matcher);
};

//! SiftMatcherInternals::lastRefinedPatches(): the patches (RefinedPatch::c is the returned current position, px).
inline const std::vector<RefinedPatch> &lastRefinedPatches(const SiftMatcher &matcher)
{
  return SiftMatcherInternals::lastRefinedPatches(matcher);
}

} // namespace siftvs::perception

#endif
