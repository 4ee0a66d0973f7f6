/*!
  \file RenderedObserver.h
  \brief The simulated camera: render the servo camera, match it with SIFT against the reference (or give
  the image itself, for the photometric method).
*/
#ifndef SIFTVS_EXPERIMENTS_RENDEREDOBSERVER_H
#define SIFTVS_EXPERIMENTS_RENDEREDOBSERVER_H

#include <memory>

#include <opencv2/core/mat.hpp>

#include <siftvs/control/Observer.h>
#include <siftvs/experiments/Perturbations.h>
#include <siftvs/perception/SiftMatcher.h>
#include <siftvs/sim/SceneSetup.h>

namespace siftvs::experiments
{

/*!
  \brief An Observer that renders the scene's servo camera (MuJoCo + OSMesa) and matches the
  image with a SiftMatcher against its reference. It sees what a camera would: a view whose target
  left the image gives too few matches and the loop stops on that, never on ground truth.
*/
class RenderedObserver : public control::Observer
{
public:
  //! Renders \p scene's servo camera and matches with \p matcher (its reference set); both must outlive this.
  RenderedObserver(sim::SceneSetup &scene, perception::SiftMatcher &matcher);

  //! Perturbs the images (and the verified correspondences) from now on, with the true intrinsics \p cam.
  void setPerturbations(const Perturbations &p, const vpCameraParameters &cam);
  /*!
    \brief A new run: noise, occluder and wrong matches restart from runPerturbationSeed(the
    perturbations' seed, \p runSeed), so that the same run seed gives the same perturbations.
  */
  void reseedPerturbations(unsigned int runSeed);

  //! Renders, converts to grey, matches. \throw siftvs::Exception TooFewCorrespondences (see SiftMatcher::match).
  void observe(Correspondences &out) override;
  //! Renders and converts to grey (perturbed as set), without matching: for the photometric method.
  void observeImage(vpImage<unsigned char> &out) override;
  const control::ObservationStats &lastStats() const override { return m_stats; }

  /*!
    \brief Renders the current view into a grey image (BGR -> grey as for every frame), perturbed as
    set; \p current adds what only current frames have (the occluder). For the reference: false.
  */
  const cv::Mat &renderGray(bool current = false);
  //! The colour image of the last observe() or renderGray(), BGR.
  const cv::Mat &lastFrame() const { return m_bgr; }
  //! The matcher.
  perception::SiftMatcher &matcher() { return m_matcher; }

private:
  sim::SceneSetup &m_scene;
  perception::SiftMatcher &m_matcher;
  cv::Mat m_bgr;
  cv::Mat m_gray;
  control::ObservationStats m_stats;
  std::unique_ptr<ImagePerturber> m_perturber;
  std::unique_ptr<WrongMatchInjector> m_wrong;
  unsigned int m_perturbationSeed = 1;
};

} // namespace siftvs::experiments

#endif
