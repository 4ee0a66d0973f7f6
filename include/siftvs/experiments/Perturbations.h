/*!
  \file Perturbations.h
  \brief What a real camera and robot add to the ideal simulator, each unknown to the controller:
  image noise and blur, lens distortion, a moving occluder, a light that changes after the
  reference, intrinsics and desired depth given wrong, a wrong hand-eye calibration, wrong
  correspondences injected after verification, and a target that no longer looks like its
  reference (TexturePerturbation.h).
*/
#ifndef SIFTVS_EXPERIMENTS_PERTURBATIONS_H
#define SIFTVS_EXPERIMENTS_PERTURBATIONS_H

#include <random>

#include <opencv2/core.hpp>
#include <visp3/core/vpCameraParameters.h>

#include <siftvs/SiftPoint.h>
#include <siftvs/control/Observer.h>
#include <siftvs/experiments/TexturePerturbation.h>
#include <siftvs/sim/PoseDisplacement.h>

namespace siftvs::experiments
{

//! The perturbations of a run; all zero (or one for the light) is the ideal simulator.
struct Perturbations
{
  double imageNoise = 0.0;      //!< std of additive Gaussian noise, grey levels (0..255), on every image
  double blur = 0.0;            //!< std of a Gaussian blur, px, on every image
  double distortion = 0.0;      //!< radial lens distortion k1 (normalized units): x_d = x (1 + k1 r^2), every image
  double occluder = 0.0;        //!< width of a dark bar sweeping across the current images, fraction of the width
  double lightIntensity = 1.0;  //!< diffuse light of the current frames, times the reference's
  double lightAzimuthDeg = 0.0; //!< the lights' direction of the current frames, turned about the vertical, deg
  double intrinsicsError = 0.0; //!< the controller's focal lengths and principal point off by this fraction
  double depthError = 0.0;      //!< the controller's Z* off by this fraction
  sim::Displacement
      handEye; //!< the Katana's belief of its camera mount, off by this (mm, deg; KatanaOptions::cMcBelieved; a free camera has no hand-eye transform and ignores it)
  double wrongMatches = 0.0; //!< fraction of the verified correspondences made wrong
  /*!
    The objects' textures as the current frames see them (the target's and every other textured object's,
    sim::SceneSetup::objectTextureIds()), each drawn anew for each run from its clean one (the reference
    image's) by perturbTexture() with a seed of its own from the run's perturbation seed (TexturePerturbation.h)
  */
  TexturePerturbation texture = TexturePerturbation::None;
  unsigned int seed = 1; //!< of the noise, the wrong matches and the texture

  //! True when an image is changed (noise, blur, distortion or occluder).
  bool touchesImages() const { return imageNoise > 0.0 || blur > 0.0 || distortion != 0.0 || occluder > 0.0; }
  //! Checks the ranges. \throw siftvs::Exception InvalidArgument naming the bad one.
  void validate() const;
};

//! The intrinsics the controller is given: focal lengths times (1 + e), principal point times (1 + e).
vpCameraParameters perturbedIntrinsics(const vpCameraParameters &cam, double error);

/*!
  \brief The seed of one run's noise, occluder and wrong matches: a hash of the perturbations' seed
  and the run's, distinct from \p base itself (which draws the reference image's noise), so that
  every method run from the same start sees the same perturbations, whatever ran before it.
*/
unsigned int runPerturbationSeed(unsigned int base, unsigned int run);

/*!
  \brief Changes grey images as a real camera would: radial distortion (remapped with maps made
  once per size), blur, noise, and for current frames a dark vertical bar sweeping across the image
  and back every kOccluderPeriod frames.
*/
class ImagePerturber
{
public:
  //! Frames for the occluder to cross the image and come back.
  static constexpr int kOccluderPeriod = 60;

  //! For \p p, with the true intrinsics \p cam (for the distortion).
  ImagePerturber(const Perturbations &p, const vpCameraParameters &cam);

  /*!
    \brief Perturbs \p gray (CV_8UC1) in place; \p currentFrame adds the occluder and advances it.
    \throw siftvs::Exception InvalidArgument when a barrel distortion is too strong for the image
    size (the image would fold over itself: k1 below -(2/(3 r_corner))^2/3).
  */
  void apply(cv::Mat &gray, bool currentFrame);
  //! Restarts the noise from \p seed and the occluder from the image's left edge (a new run).
  void reseed(unsigned int seed);

private:
  //! The remap tables of the distortion for images of \p size.
  void buildDistortionMaps(const cv::Size &size);

  Perturbations m_p;
  vpCameraParameters m_cam;
  cv::Mat m_mapX, m_mapY, m_undistorted, m_sum, m_noise;
  cv::RNG m_rng;
  int m_frame = 0;
};

/*!
  \brief Makes a fraction of the correspondences wrong, after geometric verification, as matching
  errors that survive it would: the current keypoint of another correspondence (seeded).
*/
class WrongMatchInjector
{
public:
  //! \p fraction in [0, 1).
  WrongMatchInjector(double fraction, unsigned int seed);
  //! Replaces about fraction x size of \p c's current keypoints.
  void apply(Correspondences &c);
  //! Restarts the choice of wrong matches from \p seed (a new run).
  void reseed(unsigned int seed) { m_rng.seed(seed); }

private:
  double m_fraction;
  std::mt19937 m_rng;
  Correspondences m_clean;
};

/*!
  \brief An Observer that perturbs another's correspondences (for observers without images, e.g.
  ideal keypoints): the intrinsics error (normalized coordinates re-expressed with the wrong
  intrinsics, scales likewise) and the wrong matches.
*/
class PerturbedObserver : public control::Observer
{
public:
  //! Perturbs \p inner's output (it must outlive this); \p cam: the true intrinsics.
  PerturbedObserver(control::Observer &inner, const Perturbations &p, const vpCameraParameters &cam);

  void observe(Correspondences &out) override;
  const control::ObservationStats &lastStats() const override { return m_inner.lastStats(); }
  //! Restarts the wrong matches from runPerturbationSeed(perturbations' seed, \p runSeed) (a new run).
  void reseed(unsigned int runSeed) { m_wrongMatches.reseed(runPerturbationSeed(m_seed, runSeed)); }

private:
  //! A normalized keypoint seen with the true intrinsics, expressed with the wrong ones.
  SiftPoint reexpress(const SiftPoint &p) const;

  control::Observer &m_inner;
  vpCameraParameters m_true, m_wrong;
  bool m_intrinsics;
  unsigned int m_seed;
  WrongMatchInjector m_wrongMatches;
};

} // namespace siftvs::experiments

#endif
