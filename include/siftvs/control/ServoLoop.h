/*!
  \file ServoLoop.h
  \brief The closed loop every siftvs program runs: observer -> controller -> robot, with listeners.
*/
#ifndef SIFTVS_CONTROL_SERVOLOOP_H
#define SIFTVS_CONTROL_SERVOLOOP_H

#include <array>
#include <atomic>
#include <functional>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <siftvs/SiftPoint.h>
#include <siftvs/control/IterationRecord.h>
#include <siftvs/control/LoopOutcome.h>
#include <siftvs/control/Observer.h>
#include <siftvs/control/Robot.h>
#include <siftvs/control/TwistController.h>

namespace siftvs::control
{

/*!
  \brief When the servo counts as done, from its own commands only.

  For a proportional law \f$ \mathbf v = -\lambda \widehat{L^+}\mathbf e \f$, \f$ \|\mathbf v\|/\lambda
  \f$ estimates the remaining displacement. The loop settles when, over the last #iterations
  iterations, the translational and rotational parts of the mean of \f$ \mathbf v/\lambda \f$ are
  below #translation and #rotation, and those of every single \f$ \mathbf v/\lambda \f$ below
  #spread times them: image noise makes the twist jitter about zero, which the mean averages out,
  while a servo still moving does not pass, nor one oscillating by more than #spread thresholds
  (a smaller oscillation about the goal is, like noise, within 10 x 0.1 mm of it by default).
*/
struct SettleCriterion
{
  //! Longest window #iterations may ask for.
  static constexpr int kMaxWindow = 32;

  double translation = 0.1e-3;                          //!< m
  double rotation = 0.1 * 3.14159265358979323846 / 180; //!< rad
  int iterations = 5;                                   //!< window, at most kMaxWindow; 0 never settles
  double spread = 10.0;                                 //!< bound on each twist of the window, in thresholds
};

//! Settings of a run.
struct LoopOptions
{
  int maxIterations = 150; //!< twists applied at most
  double period = 0.04;    //!< control period, s: the robot holds each twist this long (unless it imposes its own)
  /*!
    Safety net, m/s: a faster twist (from a user's controller; the built-in ones limit themselves to
    ControllerConfig::maxLinear, 0.2 m/s) is scaled down, its direction kept.
  */
  double safetyMaxLinear = 0.5;
  double safetyMaxAngular = 2.0; //!< safety net, rad/s: likewise (ControllerConfig::maxAngular is 1.0 rad/s)
  SettleCriterion settle;        //!< when the servo is done
  const std::atomic<bool> *interrupt = nullptr; //!< raised (e.g. by a SIGINT handler): stop at the next iteration
};

/*!
  \brief Runs observer -> controller -> robot until the servo settles, the iteration limit, or a
  failure of perception, controller or robot; whatever ends it, the robot is stopped.

  A run begins with TwistController::startRun(). Each iteration k: the observer takes the view, as
  correspondences (a TooFewCorrespondences exception ends the run with StopReason::TooFewMatches) or, for a
  controller that servoes on the image (TwistController::servoesOnImage()), as the image itself, the controller computes the twist (a TooFewCorrespondences
  exception, e.g. after it dropped outliers, also ends it with TooFewMatches; any other with
  ControllerError), the loop checks it is finite and scales it down to LoopOptions::safetyMaxLinear and
  safetyMaxAngular if needed (a safety net for a user's controller), the robot applies it for one period
  (a refusal ends it with RobotLimit), then every listener gets the IterationRecord. When the loop ends, the
  listeners get the LoopOutcome and the final state (the pose after the last command).

  Ground truth (setGroundTruth) is only recorded, for logs and scores: nothing the loop decides
  depends on it. The loop allocates nothing per iteration beyond what observer, controller and
  robot do. One ServoLoop can run() several times (e.g. from several starts).

  \code
  siftvs::control::ServoLoop loop(observer, *controller, robot, options);
  siftvs::control::RunScorer scorer;
  loop.addListener(scorer);
  loop.setGroundTruth([&] { return wMc_desired.inverse() * robot.pose(); }); // simulation only
  const siftvs::control::LoopOutcome outcome = loop.run();
  \endcode
*/
class ServoLoop
{
public:
  //! A pose of the camera in the desired camera frame, \f$ {}^{c^*}\mathbf M_c \f$ (metres).
  using GroundTruth = std::function<vpHomogeneousMatrix()>;

  //! A loop over these parts, which must outlive it. \throw siftvs::Exception InvalidArgument for bad options.
  ServoLoop(Observer &observer, TwistController &controller, Robot &robot, const LoopOptions &options = {});

  //! Adds a listener (it must outlive the runs); listeners are called in the order added.
  void addListener(LoopListener &listener);
  //! Sets the ground truth recorded in every IterationRecord (empty function: none).
  void setGroundTruth(GroundTruth groundTruth) { m_groundTruth = std::move(groundTruth); }
  //! The options.
  const LoopOptions &options() const { return m_options; }

  /*!
    \brief Runs from the robot's current pose, with the robot's imposed period (Robot::imposedPeriod()) or
    LoopOptions::period. \return why it ended. \throw siftvs::Exception InvalidArgument for an imposed period ≤ 0.
  */
  LoopOutcome run();

private:
  //! Fills the ground-truth fields of \p record.
  void recordGroundTruth(IterationRecord &record) const;
  //! One iteration; returns true and fills \p outcome when it ends the run.
  bool iterate(IterationRecord &record, LoopOutcome &outcome);
  //! True when the twist of this iteration is small enough, for long enough.
  bool settled(const vpColVector &v);

  Observer &m_observer;
  TwistController &m_controller;
  Robot &m_robot;
  LoopOptions m_options;
  std::vector<LoopListener *> m_listeners;
  GroundTruth m_groundTruth;
  Correspondences m_correspondences;
  vpImage<unsigned char> m_image;                            // the current image, for a controller that servoes on it
  vpColVector m_twist = vpColVector(6, 0.0);                 // the applied twist
  std::array<Twist, SettleCriterion::kMaxWindow> m_window{}; // the last twists / lambda
  int m_windowCount = 0;                                     // twists seen in this run
  double m_period = 0.04;                                    // this run's period: the robot's, or the options'
};

} // namespace siftvs::control

#endif
