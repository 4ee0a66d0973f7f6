/*!
  \file UnrefinedMatching.h
  \brief Test helper: matching options that return SIFT's own detections.
*/
#ifndef SIFTVS_TEST_PERCEPTION_UNREFINEDMATCHING_H
#define SIFTVS_TEST_PERCEPTION_UNREFINEDMATCHING_H

#include <siftvs/perception/Options.h>

namespace siftvs::perception::test
{

/*!
  \p options with the photometric refinement off, so the returned current points are the detected keypoints:
  for the tests of detection, matching, tracking and verification, which compare them with the keypoints (or
  count every verified match). The defaults refine (RefineOptions::enabled).
*/
inline MatchOptions unrefinedMatching(MatchOptions options = MatchOptions())
{
  options.refine.enabled = false;
  return options;
}

} // namespace siftvs::perception::test

#endif
