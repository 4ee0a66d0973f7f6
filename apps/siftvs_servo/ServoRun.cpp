#include "ServoRun.h"

#include <filesystem>

#include <nlohmann/json.hpp>

#include <siftvs/Exception.h>
#include <siftvs/experiments/CsvLog.h>
#include <siftvs/experiments/RunSummary.h>
#include <siftvs/experiments/VideoRecorder.h>

#include "PlotScript.h"

namespace siftvs::servo
{
namespace
{

// "dx dy dz rx ry rz" of a displacement
std::string text(const sim::Displacement &d)
{
  return std::to_string(d.dx_mm) + " " + std::to_string(d.dy_mm) + " " + std::to_string(d.dz_mm) + " " +
         std::to_string(d.rx_deg) + " " + std::to_string(d.ry_deg) + " " + std::to_string(d.rz_deg);
}


// the settings echoed into summary.json (keys read by scripts/siftvs_plotting.py)
nlohmann::json configJson(const RunConfig &c, double Zstar)
{
  const control::Method &m = c.controller.method;
  const std::string method = m.name();
  return {{"scene", c.servo.scene.scene},
          {"camera", c.servo.scene.camera},
          {"perturbations", experiments::perturbationsJson(c.servo.perturbations)},
          {"reference", text(c.servo.reference)},
          {"initial", text(c.initial)},
          {"dof", c.controller.dof},
          {"method", method},
          {"scheme", method.substr(0, method.find(':'))},
          {"controller", m.oneToOne ? "one-to-one" : "full"},
          {"gain", c.controller.gain},
          {"feature_gains", c.controller.featureGains},
          {"depth", nameOf(c.controller.depth)},
          {"robust", c.controller.robust},
          {"depth_feature", nameOf(c.controller.depthFeature)},
          {"period_s", c.loop.period},
          {"max_iterations", c.loop.maxIterations},
          {"settle_mm", 1e3 * c.loop.settle.translation},
          {"settle_deg", c.loop.settle.rotation * 180.0 / M_PI},
          {"desired_depth_m", Zstar},
          {"width", c.servo.scene.render.width},
          {"height", c.servo.scene.render.height},
          {"seed", c.seed},
          {"texture", c.servo.scene.texture},
          {"sift",
           {{"octave_layers", c.servo.sift.octaveLayers},
            {"max_features", c.servo.sift.maxFeatures},
            {"downscale", c.servo.sift.downscale}}},
          {"matching",
           {{"geometry", perception::toString(c.servo.match.geometry)},
            {"full_matcher", perception::toString(c.servo.match.fullMatcher)},
            {"estimator", perception::toString(c.servo.match.estimator)},
            {"tracking", c.servo.match.tracking.enabled},
            {"refine", c.servo.match.refine.enabled}}}};
}

} // namespace


// set up, run with the listeners, write the summary, plot
control::RunScore runServo(const RunConfig &config)
{
  std::filesystem::create_directories(config.outDirectory);
  experiments::SimulatedServo servo(config.servo);
  sim::requireServoableDof(servo.scene().robotKind(), config.controller.dof);
  const std::unique_ptr<control::TwistController> controller = servo.makeController(config.controller);
  std::string why;
  if (!servo.moveToStart(config.initial, &why)) {
    throw Exception(Exception::Code::InvalidArgument, "the start pose: " + why + "; choose a smaller --initial");
  }

  experiments::CsvLog log(config.outDirectory);
  control::RunScorer scorer;
  std::vector<control::LoopListener *> listeners = {&log, &scorer};
  std::unique_ptr<experiments::VideoRecorder> video;
  if (config.video) {
    const std::string label = config.servo.scene.scene + " " + std::to_string(config.controller.dof) + "DOF " +
                              config.controller.method.name();
    video = std::make_unique<experiments::VideoRecorder>(servo.observer(), config.outDirectory, label);
    listeners.push_back(video.get());
  }
  servo.run(config.initial, *controller, config.loop, listeners, config.seed);

  experiments::writeSummary(config.outDirectory, scorer.score(), controller->featureNames(),
                            configJson(config, servo.desiredDepth()));
  if (!config.plotScript.empty()) {
    apps::runPlotScript(config.python, config.plotScript, config.outDirectory);
  }
  return scorer.score();
}

} // namespace siftvs::servo
