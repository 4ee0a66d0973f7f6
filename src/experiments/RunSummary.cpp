#include <siftvs/experiments/RunSummary.h>

#include <fstream>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::experiments
{
namespace
{

constexpr double kRadToDeg = detail::kDegPerRad;

// a translation in mm
std::array<double, 3> mm(const std::array<double, 3> &t) { return {1e3 * t[0], 1e3 * t[1], 1e3 * t[2]}; }

// angles in degrees
std::array<double, 3> deg(const std::array<double, 3> &a)
{
  return {a[0] * kRadToDeg, a[1] * kRadToDeg, a[2] * kRadToDeg};
}

} // namespace


// every perturbation, in the command line's units
nlohmann::json perturbationsJson(const Perturbations &p)
{
  const sim::Displacement &h = p.handEye;
  return {{"image_noise", p.imageNoise},
          {"blur", p.blur},
          {"distortion", p.distortion},
          {"occluder", p.occluder},
          {"light_intensity", p.lightIntensity},
          {"light_azimuth_deg", p.lightAzimuthDeg},
          {"intrinsics_error_pct", 100.0 * p.intrinsicsError},
          {"depth_error_pct", 100.0 * p.depthError},
          {"hand_eye", {h.dx_mm, h.dy_mm, h.dz_mm, h.rx_deg, h.ry_deg, h.rz_deg}},
          {"wrong_matches", p.wrongMatches},
          {"texture", toString(p.texture)},
          {"seed", p.seed}};
}


// one layout for the settings of siftvs_servo and siftvs_benchmark
nlohmann::json settingsJson(const SimulatedServoSpec &servo, const control::ControllerConfig &controller,
                            const control::LoopOptions &loop)
{
  const sim::Displacement &r = servo.reference;
  const perception::MatchOptions &match = servo.match;
  return {{"scene", servo.scene.scene},
          {"camera", servo.scene.camera},
          {"texture", servo.scene.texture},
          {"width", servo.scene.render.width},
          {"height", servo.scene.render.height},
          {"render_quality", servo.scene.render.quality},
          {"perturbations", perturbationsJson(servo.perturbations)},
          {"reference", {r.dx_mm, r.dy_mm, r.dz_mm, r.rx_deg, r.ry_deg, r.rz_deg}},
          {"sift",
           {{"octave_layers", servo.sift.octaveLayers},
            {"max_features", servo.sift.maxFeatures},
            {"downscale", servo.sift.downscale},
            {"sparse_keypoints", servo.sift.sparseKeypoints}}},
          {"min_matches", match.minMatches},
          {"geometry", nameOf(match.geometry)},
          {"full_matcher", nameOf(match.fullMatcher)},
          {"estimator", nameOf(match.estimator)},
          {"tracking", match.tracking.enabled},
          {"refine", match.refine.enabled},
          {"follow", match.follow.enabled},
          {"dof", controller.dof},
          {"gain", controller.gain},
          {"feature_gains", controller.featureGains},
          {"depth", nameOf(controller.depth)},
          {"robust", controller.robust},
          {"depth_feature", nameOf(controller.depthFeature)},
          {"final_stage", nameOf(controller.finalStage)},
          {"final_stage_error", controller.finalStageError},
          {"max_linear_m_s", controller.maxLinear},
          {"max_angular_rad_s", controller.maxAngular},
          {"max_iterations", loop.maxIterations},
          {"period_s", loop.period},
          {"settle_mm", 1e3 * loop.settle.translation},
          {"settle_deg", loop.settle.rotation * kRadToDeg},
          {"settle_window", loop.settle.iterations},
          {"settle_spread", loop.settle.spread},
          {"safety_max_linear_m_s", loop.safetyMaxLinear},
          {"safety_max_angular_rad_s", loop.safetyMaxAngular}};
}


// the score in the units of the logs (mm, deg, ms)
nlohmann::json scoreJson(const control::RunScore &s)
{
  return {{"converged", s.strictSuccess},
          {"stop_reason", control::toString(s.stopReason)},
          {"stop_message", s.stopMessage},
          {"iterations", s.iterations},
          {"iterations_to_converge", s.iterationsToConverge},
          {"strict_success", s.strictSuccess},
          {"cns_success", s.cnsSuccess},
          {"vitvs_success", s.vitvsSuccess},
          {"has_ground_truth", s.hasGroundTruth},
          {"initial_task_error", {{"t_mm", 1e3 * s.initialTranslation}, {"thetau_deg", s.initialRotation * kRadToDeg}}},
          {"final_task_error", {{"t_mm", mm(s.finalT)}, {"thetau_deg", deg(s.finalThetaU)}}},
          {"final_norm", {{"t_mm", 1e3 * s.finalTranslation}, {"thetau_deg", s.finalRotation * kRadToDeg}}},
          {"max_abs_task_error", {{"t_mm", mm(s.maxAbsT)}, {"thetau_deg", deg(s.maxAbsThetaU)}}},
          {"path_length_mm", 1e3 * s.pathLength},
          {"path_length_ratio", s.pathRatio},
          {"max_deviation_mm", 1e3 * s.maxDeviation},
          {"max_distance_mm", 1e3 * s.maxDistance},
          {"mean_matches", s.meanInliers},
          {"median_times_ms", stageTimesJson(s.medianTimes)}};
}


// one layout for every log that writes stage times
nlohmann::json stageTimesJson(const control::StageTimes &t)
{
  return {{"render", t.render}, {"extract", t.extract},   {"match", t.match},
          {"verify", t.verify}, {"features", t.features}, {"control", t.control}};
}


// score, settings and feature names
void writeSummary(const std::string &directory, const control::RunScore &score,
                  const std::vector<std::string> &featureNames, const nlohmann::json &config)
{
  nlohmann::json s = scoreJson(score);
  s["config"] = config;
  s["feature_names"] = featureNames;
  std::ofstream out(directory + "/summary.json");
  if (!out) {
    throw Exception(Exception::Code::IoError, "cannot write " + directory + "/summary.json");
  }
  out << s.dump(2) << '\n';
}

} // namespace siftvs::experiments
