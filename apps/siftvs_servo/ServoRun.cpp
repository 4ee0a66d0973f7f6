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

// the settings echoed into summary.json: the programs' shared layout, then this run's own keys (read by
// scripts/siftvs_plotting.py)
nlohmann::json configJson(const RunConfig &c, double Zstar)
{
  const control::Method &m = c.controller.method;
  const std::string method = m.name();
  const sim::Displacement &i = c.initial;
  nlohmann::json config = experiments::settingsJson(c.servo, c.controller, c.loop);
  config.update({{"initial", {i.dx_mm, i.dy_mm, i.dz_mm, i.rx_deg, i.ry_deg, i.rz_deg}},
                 {"method", method},
                 {"scheme", method.substr(0, method.find(':'))},
                 {"controller", m.oneToOne ? "one-to-one" : "full"},
                 {"desired_depth_m", Zstar},
                 {"seed", c.seed}});
  return config;
}

} // namespace


// set up, run with the listeners, write the summary, plot
control::RunScore runServo(const RunConfig &config)
{
  std::filesystem::create_directories(config.outDirectory);
  experiments::SimulatedServo servo(config.servo);
  sim::requireServoableDof(servo.scene().robotKind(), config.controller.dof);
  control::ControllerConfig controllerConfig = config.controller; // a baseline given SIFT-moment settings is refused
  if (controllerConfig.method.servoesOnImage()) {
    controllerConfig.gain = control::configFor(controllerConfig.method, controllerConfig).gain; // ViSP's lambda
  }
  const std::unique_ptr<control::TwistController> controller = servo.makeController(controllerConfig);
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
