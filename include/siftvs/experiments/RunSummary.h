/*!
  \file RunSummary.h
  \brief summary.json of a run: its outcome, score and settings.
*/
#ifndef SIFTVS_EXPERIMENTS_RUNSUMMARY_H
#define SIFTVS_EXPERIMENTS_RUNSUMMARY_H

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include <siftvs/control/RunScore.h>
#include <siftvs/experiments/Perturbations.h>

namespace siftvs::experiments
{

//! The perturbations as JSON (the command line's units: %, mm, deg).
nlohmann::json perturbationsJson(const Perturbations &p);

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
