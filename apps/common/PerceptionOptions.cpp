#include "PerceptionOptions.h"

namespace siftvs::apps
{

// the SIFT accuracy/compute trade-off and the matching floor
void addPerceptionOptions(CLI::App &app, perception::SiftOptions &sift, perception::MatchOptions &match)
{
  app.add_option("--octave-layers", sift.octaveLayers, "SIFT layers per octave")->check(between(1, 10));
  app.add_option("--max-features", sift.maxFeatures, "keep the N strongest keypoints (0: all)")->check(atLeast(0.0));
  app.add_option("--downscale", sift.downscale, "detect on an image scaled by this factor, (0, 1]")
      ->check(between(0.05, 1.0));
  app.add_option("--sparse-keypoints", sift.sparseKeypoints,
                 "a reference with fewer keypoints than this at --downscale is detected at full resolution, and "
                 "so are the current images (0: never)")
      ->check(atLeast(0.0));
  app.add_option("--min-matches", match.minMatches, "fewest verified matches to go on")->check(between(5, 100000));
  app.add_option("--geometry", match.geometry, "outlier model: homography (planar target) | fundamental | none")
      ->transform(choices<perception::Geometry>());
  app.add_option("--full-matcher", match.fullMatcher, "search when a frame is not tracked: kd-tree | exhaustive")
      ->transform(choices<perception::FullMatcher>());
  app.add_option("--estimator", match.estimator, "robust estimator: usac-fast | usac-default | usac-accurate | ransac")
      ->transform(choices<perception::Estimator>());
  app.add_flag("!--no-tracking", match.tracking.enabled, "match every frame in full (no guided matching)");
  app.add_flag("!--no-follow", match.follow.enabled,
               "detect SIFT on every frame (by default a frame after a verified one is followed: the reference "
               "patches aligned at their predicted positions, without detection)");
  app.add_flag("!--no-refine", match.refine.enabled,
               "keep SIFT's own positions (by default every verified correspondence is refined by aligning the "
               "reference keypoint's patch into the current image: affine, gain and bias)");
}

} // namespace siftvs::apps
