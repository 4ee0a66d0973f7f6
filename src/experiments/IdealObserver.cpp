#include <siftvs/experiments/IdealObserver.h>

#include <siftvs/Exception.h>
#include <siftvs/experiments/SimulatedServo.h>
#include <siftvs/synthetic/SyntheticObserver.h>

namespace siftvs::experiments
{

// the synthetic scene on the simulated target, seen from the simulated camera
IdealObserver::IdealObserver(SimulatedServo &servo, std::size_t keypoints, unsigned int sceneSeed)
{
  if (keypoints == 0) {
    throw Exception(Exception::Code::InvalidArgument, "IdealObserver: needs at least one keypoint");
  }
  const sim::TargetGeometry target = servo.scene().target();
  synthetic::SceneOptions options;
  options.count = keypoints;
  options.halfWidth = target.halfWidth;
  options.halfHeight = target.halfHeight;
  options.seed = sceneSeed;
  const vpHomogeneousMatrix wMo = target.wMo;
  const vpHomogeneousMatrix cdMo = servo.referencePose().inverse() * wMo;
  m_ideal = std::make_unique<synthetic::SyntheticObserver>(
      synthetic::SyntheticScene(options), cdMo, [&servo, wMo] { return servo.scene().cameraPose().inverse() * wMo; },
      synthetic::KeypointNoise{}, 1, static_cast<std::size_t>(servo.matcher().matchOptions().minMatches));
  const vpCameraParameters cam = servo.scene().cameraParameters();
  m_ideal->scene().setFieldOfView(cam.get_u0() / cam.get_px(), cam.get_v0() / cam.get_py());
  m_perturbed = std::make_unique<PerturbedObserver>(*m_ideal, servo.perturbations(), cam);
}


// out of line: SyntheticObserver is complete here
IdealObserver::~IdealObserver() = default;


// the perturbed exact keypoints
void IdealObserver::observe(Correspondences &out) { m_perturbed->observe(out); }


// the synthetic observer's counts
const control::ObservationStats &IdealObserver::lastStats() const { return m_perturbed->lastStats(); }


// a new run's wrong matches
void IdealObserver::reseed(unsigned int runSeed) { m_perturbed->reseed(runSeed); }

} // namespace siftvs::experiments
