/*!
  \file SiftMatcherInternals.h
  \brief The tests' access to what a SiftMatcher keeps of its internal stages (the patches of the last
  refinement), which its public interface does not return.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_SIFTMATCHERINTERNALS_H
#define SIFTVS_PERCEPTION_SIFTMATCHERINTERNALS_H

#include <vector>

#include <siftvs/perception/SiftMatcher.h>

#include "PatchRefiner.h"

namespace siftvs::perception
{

//! \brief Reads a SiftMatcher's private state (a friend of SiftMatcher); defined in SiftMatcher.cpp.
struct SiftMatcherInternals
{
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
