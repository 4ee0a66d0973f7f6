/*!
  \file SimulatedServo.h
  \brief A simulated eye-in-hand servo ready to run many times: scene, robot, rendered observer,
  reference view and its SIFT keypoints.
*/
#ifndef SIFTVS_EXPERIMENTS_SIMULATEDSERVO_H
#define SIFTVS_EXPERIMENTS_SIMULATEDSERVO_H

#include <memory>
#include <utility>
#include <vector>

#include <siftvs/control/ControllerFactory.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/control/TwistController.h>
#include <siftvs/experiments/Perturbations.h>
#include <siftvs/experiments/RenderedObserver.h>
#include <siftvs/perception/Options.h>
#include <siftvs/perception/SiftMatcher.h>
#include <siftvs/sim/PoseDisplacement.h>
#include <siftvs/sim/SceneSetup.h>

namespace siftvs::experiments
{

//! How to set up a SimulatedServo.
struct SimulatedServoSpec
{
  sim::SceneSpec scene;           //!< scene, texture, camera, image size
  sim::Displacement reference;    //!< the reference (desired) pose moved from the scene's (mm, deg)
  perception::SiftOptions sift;   //!< extraction settings
  perception::MatchOptions match; //!< matching settings
  Perturbations perturbations;    //!< what a real camera and robot add, unknown to the controller
  /*!
    The reference view's keypoints when another SimulatedServo of the same spec already extracted
    them (SimulatedServo::reference()): shared, not extracted again. Empty: extract them.
  */
  std::shared_ptr<const perception::Reference> sharedReference;
};

/*!
  \brief Everything a closed loop in the simulator needs except the controller, built once: the
  scene (model, texture, renderer), the robot, the reference pose and its depth Z*, the reference
  image's SIFT keypoints and the rendered observer. run() servoes from any start; a worker thread
  makes one and runs thousands of starts through it.
*/
class SimulatedServo
{
public:
  /*!
    \throw siftvs::Exception for what prevents servoing at all: bad scene or texture, an
    unreachable reference pose, a reference image without enough keypoints.
  */
  explicit SimulatedServo(const SimulatedServoSpec &spec);

  /*!
    \brief Moves the robot to \p start (displacement from the reference pose, its frame), seeds
    OpenCV's random generator (RANSAC) and the perturbations (noise, occluder, wrong matches, the
    target's texture) with
    \p seed, so that a run depends on its start and seed only, not on the runs before it; runs \p controller in a ServoLoop with the
    ground truth recorded and \p listeners attached; \p observer replaces the rendered one when
    given (e.g. ideal keypoints seen from the simulated camera).
    \return the outcome; RobotLimit with the robot's message when the start cannot be reached.
  */
  control::LoopOutcome run(const sim::Displacement &start, control::TwistController &controller,
                           const control::LoopOptions &options, const std::vector<control::LoopListener *> &listeners,
                           unsigned int seed = 1, control::Observer *observer = nullptr);

  //! Moves the robot to \p start; false (and the robot's message in \p why) when it cannot.
  bool moveToStart(const sim::Displacement &start, std::string *why = nullptr);

  //! wMc of the reference (desired) pose: where the robot reached, and the reference image was taken.
  const vpHomogeneousMatrix &referencePose() const { return m_wMcRef; }
  //! Z* as the controller is given it: the target's depth at the reference pose along the optical
  //! axis, m, times (1 + depth error).
  double desiredDepth() const { return m_Zstar; }
  /*!
    \brief The controller of \p config for this scene: control::makeController(\p config) with Z* =
    desiredDepth() (m), whatever \p config.desiredDepth says; for the photometric method also the reference
    image (referenceImage()) and controllerIntrinsics().
    \throw siftvs::Exception (InvalidArgument) as makeController(), e.g. for a setting \p config's method
    does not take (control::configFor() gives the configuration it takes).
  */
  std::unique_ptr<control::TwistController> makeController(const control::ControllerConfig &config) const;
  //! The reference image, grey, as the matcher got it (the photometric method's \f$ I^* \f$).
  const std::shared_ptr<const vpImage<unsigned char>> &referenceImage() const { return m_referenceImage; }
  //! The intrinsics the controller and the matcher use (perturbed by the intrinsics error).
  const vpCameraParameters &controllerIntrinsics() const { return m_controllerCam; }
  //! The true camera pose in the reference camera frame, cdMc (ground truth).
  vpHomogeneousMatrix groundTruth() const;

  //! The scene.
  sim::SceneSetup &scene() { return m_scene; }
  //! The robot.
  control::Robot &robot() { return *m_robot; }
  //! The observer.
  RenderedObserver &observer() { return m_observer; }
  //! The matcher (its reference set from the reference view).
  perception::SiftMatcher &matcher() { return m_matcher; }
  //! The perturbations of the spec.
  const Perturbations &perturbations() const { return m_perturbations; }
  //! What the last run's texture perturbation drew (all neutral without Perturbations::texture).
  const TexturePerturbationDraw &textureDraw() const { return m_textureDraw; }
  //! The reference view's keypoints, shareable with other servos of the same spec (any thread).
  std::shared_ptr<const perception::Reference> reference() const { return m_matcher.reference(); }

private:
  sim::SceneSetup m_scene;
  vpCameraParameters m_controllerCam;
  std::unique_ptr<control::Robot> m_robot;
  perception::SiftMatcher m_matcher;
  RenderedObserver m_observer;
  //! Perturbations::texture: every object's texture for the run of \p seed (kept when it is already that one).
  void perturbTexture(unsigned int seed);

  Perturbations m_perturbations;
  vpHomogeneousMatrix m_wMcRef;
  double m_Zstar = 0.0;
  std::shared_ptr<const vpImage<unsigned char>> m_referenceImage;
  //! the reference image's textures of the objects (SceneSetup::objectTextureIds(), the target's first; with
  //! Perturbations::texture only)
  std::vector<std::pair<int, cv::Mat>> m_cleanTextures;
  cv::Mat m_perturbedTexture;   // scratch for the run's
  long long m_textureSeed = -1; // the run seed of the texture now in the model, -1 for the clean one
  TexturePerturbationDraw m_textureDraw;
};

} // namespace siftvs::experiments

#endif
