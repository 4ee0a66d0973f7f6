/*!
  \file RunSummary.h
  \brief summary.json of a run: its outcome, score and settings.
*/
#ifndef SIFTVS_EXPERIMENTS_RUNSUMMARY_H
#define SIFTVS_EXPERIMENTS_RUNSUMMARY_H

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/experiments/Perturbations.h>
#include <siftvs/experiments/SimulatedServo.h>

namespace siftvs::experiments
{

//! The perturbations as JSON (the command line's units: %, mm, deg).
nlohmann::json perturbationsJson(const Perturbations &p);

/*!
  \brief The settings of a simulated servo as every program logs them (summary.json's "config", protocol.json):
  scene, camera, texture, width, height, render_quality, perturbations, reference (the reference pose moved
  from the scene's: [dx, dy, dz] mm, [rx, ry, rz] deg), sift {octave_layers, max_features, downscale},
  min_matches, geometry, full_matcher, estimator, tracking, refine; the controller's dof, gain, feature_gains,
  depth, robust, depth_feature, final_stage, final_stage_error, max_linear_m_s, max_angular_rad_s; the loop's
  max_iterations, period_s, settle_mm, settle_deg, settle_window, settle_spread, safety_max_linear_m_s,
  safety_max_angular_rad_s. Enum values are their names (EnumNames.h), which the programs' flags accept back. The
  method is not included: a program adds "method" or "methods".
*/
nlohmann::json settingsJson(const SimulatedServoSpec &servo, const control::ControllerConfig &controller,
                            const control::LoopOptions &loop);

/*!
  \brief The JSON of a score (docs/figures.md): converged (strict success), stop_reason,
  stop_message, iterations, iterations_to_converge, strict_success, cns_success,
  initial/final/max task errors (mm, deg), path_length_mm, path_length_ratio, max_deviation_mm,
  mean_matches, median_times_ms per stage.
*/
nlohmann::json scoreJson(const control::RunScore &score);

//! The stage times as summary.json and results.json write them: {"render", "extract", "match", "verify",
//! "features", "control"}, ms.
nlohmann::json stageTimesJson(const control::StageTimes &times);

/*!
  \brief Writes DIR/summary.json: scoreJson(score), "config": \p config, "feature_names".
  \throw siftvs::Exception IoError.
*/
void writeSummary(const std::string &directory, const control::RunScore &score,
                  const std::vector<std::string> &featureNames, const nlohmann::json &config);

} // namespace siftvs::experiments

#endif
