// The perception options every program spells the same way (siftvs_servo, siftvs_benchmark, siftvs_live):
// the SIFT accuracy/compute trade-off, the matching floor, the outlier model, following and refinement.
#ifndef SIFTVS_APPS_COMMON_PERCEPTIONOPTIONS_H
#define SIFTVS_APPS_COMMON_PERCEPTIONOPTIONS_H

#include <CLI/CLI.hpp>

#include <siftvs/EnumNames.h>
#include <siftvs/perception/Options.h>

#include "Usage.h"

namespace siftvs::apps
{

//! The choices of an enum option, from its name table (EnumNames): exactly the names the logs write.
template <typename Enum>
CLI::Validator choices()
{
  return namedChoice(nameMap<Enum>());
}

//! --octave-layers, --max-features, --downscale, --sparse-keypoints, --min-matches, --geometry, --full-matcher, --estimator,
//! --no-tracking, --no-follow, --no-refine, into \p sift and \p match.
void addPerceptionOptions(CLI::App &app, perception::SiftOptions &sift, perception::MatchOptions &match);

} // namespace siftvs::apps

#endif
