// Option groups shared by siftvs_servo and siftvs_benchmark, so both spell and check every flag
// the same way: the scene, the reference, the controller, the loop and the perception settings.
#ifndef SIFTVS_APPS_COMMON_COMMANDLINE_H
#define SIFTVS_APPS_COMMON_COMMANDLINE_H

#include <string>

#include <CLI/CLI.hpp>

#include "PerceptionOptions.h"

#include <siftvs/EnumNames.h>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/experiments/SimulatedServo.h>

namespace siftvs::apps
{

//! Options converted after parsing: displacement text, thresholds in the command line's units.
struct DeferredOptions
{
  std::string reference = "0 0 0 0 0 0"; //!< --reference
  double settleMm = 0.1;                 //!< --settle-mm
  double settleDeg = 0.1;                //!< --settle-deg
  double intrinsicsErrorPct = 0.0;       //!< --intrinsics-error
  double depthErrorPct = 0.0;            //!< --depth-error
  std::string handEye = "0 0 0 0 0 0";   //!< --hand-eye
};

//! --image-noise, --blur, --distortion, --occluder, --light-*, --intrinsics-error, --depth-error,
//! --hand-eye (into \p deferred), --perturbation, --wrong-matches: what a real camera adds, unknown to the controller.
void addPerturbationOptions(CLI::App &app, experiments::Perturbations &p, DeferredOptions &deferred);

//! --scene, --texture, --width, --height, --reference (into \p deferred).
void addSceneOptions(CLI::App &app, experiments::SimulatedServoSpec &spec, DeferredOptions &deferred);
//! --dof, --gain, --feature-gains, --robust, --depth and --depth-feature (the method is the program's own option).
void addControllerOptions(CLI::App &app, control::ControllerConfig &config);
//! --max-iterations, --period, --settle-mm, --settle-deg (into \p deferred).
void addLoopOptions(CLI::App &app, control::LoopOptions &options, DeferredOptions &deferred);
//! --octave-layers, --max-features, --downscale, --min-matches, --geometry, --full-matcher, --estimator,
//! --no-tracking, --no-follow, --no-refine.
void addPerceptionOptions(CLI::App &app, experiments::SimulatedServoSpec &spec);
//! Parses and converts the deferred options. \throw siftvs::Exception InvalidArgument.
void applyDeferred(const DeferredOptions &deferred, experiments::SimulatedServoSpec &spec, control::LoopOptions &loop);

} // namespace siftvs::apps

#endif
