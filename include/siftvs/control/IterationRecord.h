/*!
  \file IterationRecord.h
  \brief What the servo loop hands to its listeners at every iteration, and the listener interface.
*/
#ifndef SIFTVS_CONTROL_ITERATIONRECORD_H
#define SIFTVS_CONTROL_ITERATIONRECORD_H

#include <array>
#include <string>
#include <vector>

#include <visp3/core/vpColVector.h>

#include <siftvs/TwistLimits.h>
#include <siftvs/control/LoopOutcome.h>
#include <siftvs/control/Observer.h>

namespace siftvs::control
{

/*!
  \brief One iteration: the camera's state when it started, what was observed and commanded.

  The ground-truth pose (translation, thetaU) is the camera in the desired camera frame,
  \f$ {}^{c^*}\mathbf M_c \f$, from the simulator: it is there to be logged and scored, and the loop
  never uses it to decide anything.
*/
struct IterationRecord
{
  int iteration = 0;                   //!< 0-based
  double time = 0.0;                   //!< iteration * period, s
  bool observed = false;               //!< the observer returned correspondences
  bool commanded = false;              //!< a twist was computed and sent to the robot
  ObservationStats observation;        //!< counts and times of the observation
  const vpColVector *error = nullptr;  //!< the controller's error when commanded (valid during the callback), else null
  Twist twist = Twist::Zero();         //!< twist sent to the robot (m/s, rad/s, camera frame); zero when none
  bool hasGroundTruth = false;         //!< translation and thetaU are set
  std::array<double, 3> translation{}; //!< camera position in the desired camera frame, m (ground truth)
  std::array<double, 3> thetaU{};      //!< camera rotation in the desired camera frame, theta u, rad (ground truth)
  StageTimes times;                    //!< the observer's stages and the loop's features and control
};

//! What a listener learns when a run starts.
struct LoopStart
{
  int maxIterations = 0;                 //!< iteration limit
  double period = 0.0;                   //!< control period, s
  std::vector<std::string> featureNames; //!< names of the controller's error rows (may be empty)
};

/*!
  \brief Receives every iteration of a ServoLoop: a CSV log, a video, a progress display, a
  scorer. Callbacks run on the loop's thread, in order; they must not throw (an exception from a
  listener ends the run with the robot stopped and propagates to the caller of run()).
*/
class LoopListener
{
public:
  virtual ~LoopListener() = default;
  //! Before the first iteration.
  virtual void onStart(const LoopStart &start) { (void)start; }
  //! After iteration \p record was carried out (its twist applied).
  virtual void onIteration(const IterationRecord &record) = 0;
  //! Once, when the loop ends: \p finalState holds the pose after the last command (no observation).
  virtual void onStop(const LoopOutcome &outcome, const IterationRecord &finalState)
  {
    (void)outcome;
    (void)finalState;
  }
};

} // namespace siftvs::control

#endif
