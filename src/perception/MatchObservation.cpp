#include <siftvs/perception/SiftMatcher.h>

namespace siftvs::perception
{
namespace
{

// why a frame was fully matched, as static text
const char *noteOf(FallbackReason reason)
{
  switch (reason) {
  case FallbackReason::None:
    return "";
  case FallbackReason::Disabled:
    return "tracking off";
  case FallbackReason::NoPrediction:
    return "no prediction";
  case FallbackReason::TooFewTracked:
    return "too few tracked";
  case FallbackReason::InlierDrop:
    return "inlier drop";
  case FallbackReason::LowInlierRatio:
    break;
  }
  return "low inlier ratio";
}

// the path's name from its table, whose names are static text
const char *pathName(FramePath path)
{
  for (const auto &entry : EnumNames<FramePath>::table) {
    if (entry.value == path) {
      return entry.name;
    }
  }
  return "";
}

} // namespace


// the loop's view of the matcher's counts and times
control::ObservationStats observationStats(const MatchStats &m)
{
  control::ObservationStats s;
  s.keypoints = m.keypoints;
  const bool followed = m.path == FramePath::Followed;
  s.matches = followed ? m.followAligned : m.tracked ? m.trackedMatches : m.mutualMatches;
  // what is returned: the refined matches when the refinement ran and did not fall back
  s.inliers = m.refined > 0 && !m.refineFallback ? m.refined : m.inliers;
  s.tracked = followed || m.tracked;
  s.note = followed ? "" : noteOf(m.fallback);
  s.path = pathName(m.path);
  s.times.extract = m.extractMs;
  s.times.match = m.matchMs + m.followMs;   // the followed attempt's alignment finds the matches
  s.times.verify = m.verifyMs + m.refineMs; // both post-process the matches
  return s;
}

} // namespace siftvs::perception
