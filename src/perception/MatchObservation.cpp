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

} // namespace


// the loop's view of the matcher's counts and times
control::ObservationStats observationStats(const MatchStats &m)
{
  control::ObservationStats s;
  s.keypoints = m.keypoints;
  s.matches = m.tracked ? m.trackedMatches : m.mutualMatches;
  // what is returned: the refined matches when the refinement ran and did not fall back
  s.inliers = m.refined > 0 && !m.refineFallback ? m.refined : m.inliers;
  s.tracked = m.tracked;
  s.note = noteOf(m.fallback);
  s.times.extract = m.extractMs;
  s.times.match = m.matchMs;
  s.times.verify = m.verifyMs + m.refineMs; // both post-process the matches
  return s;
}

} // namespace siftvs::perception
