#include <siftvs/experiments/SimulatedServo.h>

#include <opencv2/core.hpp>
#include <visp3/core/vpImageConvert.h>

#include <siftvs/Exception.h>
#include <siftvs/sim/KatanaArm.h>

namespace siftvs::experiments
{
namespace
{

// the perturbations, checked before anything is built from them
const Perturbations &checked(const Perturbations &p)
{
  p.validate();
  return p;
}


// the Katana's options with the perturbations' hand-eye error (a free camera has no hand: it ignores them)
sim::KatanaOptions katanaOptions(const Perturbations &p)
{
  sim::KatanaOptions options;
  options.cMcBelieved = sim::displacementToPose(p.handEye);
  return options;
}

} // namespace


// scene, robot at the reference pose, its image and keypoints
SimulatedServo::SimulatedServo(const SimulatedServoSpec &spec)
  : m_scene(spec.scene),
    m_controllerCam(perturbedIntrinsics(m_scene.cameraParameters(), checked(spec.perturbations).intrinsicsError)),
    m_robot(m_scene.makeRobot(katanaOptions(spec.perturbations))),
    m_matcher(m_controllerCam, spec.sift, spec.match),
    m_observer(m_scene, m_matcher),
    m_perturbations(spec.perturbations)
{
  const Perturbations &p = spec.perturbations;
  m_observer.setPerturbations(p, m_scene.cameraParameters());
  const control::RobotStatus status = m_robot->moveTo(m_scene.referencePose(spec.reference));
  if (!status.ok()) {
    throw Exception(Exception::Code::InvalidArgument,
                    "SimulatedServoSpec::reference: the robot cannot reach the reference pose (" + status.message +
                        ")");
  }
  m_scene.model().forward();
  m_wMcRef = m_scene.cameraPose(); // where the robot got (within its reach tolerance): the image's pose
  m_Zstar = m_scene.targetDepth(m_wMcRef) * (1.0 + p.depthError);
  const cv::Mat &referenceGray = m_observer.renderGray();
  auto referenceImage = std::make_shared<vpImage<unsigned char>>();
  vpImageConvert::convert(referenceGray, *referenceImage); // the photometric method's I*
  m_referenceImage = std::move(referenceImage);
  if (spec.sharedReference) {
    m_matcher.setReference(spec.sharedReference); // checks that it was made with the same camera and SIFT
  }
  else {
    m_matcher.setReference(referenceGray);
  }
  if (p.lightIntensity != 1.0 || p.lightAzimuthDeg != 0.0) {
    m_scene.setLightChange(p.lightIntensity, p.lightAzimuthDeg); // the current frames only
  }
  if (p.texture != TexturePerturbation::None) {
    if (m_scene.target().textureId < 0) {
      throw Exception(Exception::Code::InvalidArgument,
                      "the texture perturbation: the scene's target has no texture to perturb");
    }
    for (const int id : m_scene.objectTextureIds()) { // the target's first; after the reference image
      m_cleanTextures.emplace_back(id, m_scene.texture(id));
    }
  }
}


// the run's texture from the clean one, uploaded to the renderer
void SimulatedServo::perturbTexture(unsigned int seed)
{
  if (m_perturbations.texture == TexturePerturbation::None || m_textureSeed == static_cast<long long>(seed)) {
    return;
  }
  // every object's texture drawn anew, each from its own seed; the target's draw is the one logged
  const unsigned int textureSeed = runPerturbationSeed(m_perturbations.seed, seed);
  for (std::size_t k = 0; k < m_cleanTextures.size(); ++k) {
    const auto &[id, clean] = m_cleanTextures[k];
    const TexturePerturbationDraw draw = experiments::perturbTexture(
        clean, m_perturbations.texture, textureSeed + 7919U * static_cast<unsigned int>(k), m_perturbedTexture);
    if (k == 0) {
      m_textureDraw = draw;
    }
    m_scene.setTexture(id, m_perturbedTexture); // the model's and the renderer's
  }
  m_textureSeed = static_cast<long long>(seed);
}


// the robot at a displacement from the reference pose
bool SimulatedServo::moveToStart(const sim::Displacement &start, std::string *why)
{
  const control::RobotStatus status = m_robot->moveTo(m_wMcRef * sim::displacementToPose(start));
  m_scene.model().forward();
  if (!status.ok() && why != nullptr) {
    *why = status.message;
  }
  return status.ok();
}


// the true camera in the reference camera frame
vpHomogeneousMatrix SimulatedServo::groundTruth() const { return m_wMcRef.inverse() * m_scene.cameraPose(); }


// one run from a start
control::LoopOutcome SimulatedServo::run(const sim::Displacement &start, control::TwistController &controller,
                                         const control::LoopOptions &options,
                                         const std::vector<control::LoopListener *> &listeners, unsigned int seed,
                                         control::Observer *observer)
{
  std::string why;
  if (!moveToStart(start, &why)) {
    return control::LoopOutcome{control::StopReason::RobotLimit, "the start pose: " + why, 0};
  }
  cv::setRNGSeed(static_cast<int>(seed)); // RANSAC draws from OpenCV's (per-thread) generator
  m_matcher.resetTracking();              // a new start is a jump: no prediction from the last run
  m_observer.reseedPerturbations(seed);   // the same noise, occluder and wrong matches for every method
  perturbTexture(seed);                   // and the same target texture
  control::ServoLoop loop(observer != nullptr ? *observer : m_observer, controller, *m_robot, options);
  loop.setGroundTruth([this] { return groundTruth(); });
  for (control::LoopListener *listener : listeners) {
    loop.addListener(*listener);
  }
  return loop.run();
}

// the scene knows Z*: no program copies it by hand
std::unique_ptr<control::TwistController> SimulatedServo::makeController(const control::ControllerConfig &config) const
{
  control::ControllerConfig c = config;
  c.desiredDepth = m_Zstar;
  if (c.method.servoesOnImage()) { // the reference image and the intrinsics the matcher has too
    c.referenceImage = m_referenceImage;
    c.camera = m_controllerCam;
  }
  return control::makeController(c);
}

} // namespace siftvs::experiments
