/*!
  \file IdealObserver.h
  \brief Ideal keypoints on a simulated servo's target: what perception would give if it were exact.
*/
#ifndef SIFTVS_EXPERIMENTS_IDEALOBSERVER_H
#define SIFTVS_EXPERIMENTS_IDEALOBSERVER_H

#include <cstddef>
#include <memory>

#include <siftvs/control/Observer.h>
#include <siftvs/experiments/Perturbations.h>

namespace siftvs::synthetic
{
class SyntheticObserver;
}

namespace siftvs::experiments
{

class SimulatedServo;

/*!
  \brief An Observer of exact keypoints lined up with a SimulatedServo's scene: random points on its
  target plane (object frame, metres), seen from the desired camera pose (the reference image) and from
  the scene's current camera pose at every observe(), cut to the camera's field of view, with the
  servo's perturbations that do not need an image (intrinsics error, wrong matches; PerturbedObserver).
  Used to tell perception's errors from the features' and the controller's.
*/
class IdealObserver : public control::Observer
{
public:
  /*!
    \p servo must outlive this; \p keypoints points drawn from \p sceneSeed; fewer than the servo's
    MatchOptions::minMatches in view ends a run with TooFewCorrespondences, as perception would.
    \throw siftvs::Exception InvalidArgument for keypoints = 0.
  */
  IdealObserver(SimulatedServo &servo, std::size_t keypoints, unsigned int sceneSeed);
  ~IdealObserver() override;

  void observe(Correspondences &out) override;
  const control::ObservationStats &lastStats() const override;
  //! Restarts the wrong matches for a new run (PerturbedObserver::reseed).
  void reseed(unsigned int runSeed);

private:
  std::unique_ptr<synthetic::SyntheticObserver> m_ideal;
  std::unique_ptr<PerturbedObserver> m_perturbed;
};

} // namespace siftvs::experiments

#endif
