/*!
  \file SyntheticServoLoop.h
  \brief A closed loop on ideal (optionally noisy) keypoints in one call: SyntheticObserver +
  a controller + SimulatorCameraRobot through control::ServoLoop, with the full history.
*/
#ifndef SIFTVS_SYNTHETIC_SYNTHETICSERVOLOOP_H
#define SIFTVS_SYNTHETIC_SYNTHETICSERVOLOOP_H

#include <string>
#include <vector>

#include <visp3/core/vpHomogeneousMatrix.h>

#include <siftvs/MomentServo.h>
#include <siftvs/control/RunScore.h>
#include <siftvs/control/ServoLoop.h>
#include <siftvs/control/TwistController.h>
#include <siftvs/synthetic/SyntheticScene.h>

namespace siftvs::synthetic
{

//! Parameters of a synthetic closed loop.
struct SyntheticLoopOptions
{
  int maxIterations = 300;                                         //!< twists applied at most
  double samplingTime = 0.04;                                      //!< control period (s)
  double convergedTranslation = 0.5e-3;                            //!< scoring: reached when |t| below this (m) ...
  double convergedRotation = 0.5 * 3.14159265358979323846 / 180.0; //!< ... and |theta u| below this (rad)
  control::SettleCriterion settle;                                 //!< when the loop itself stops (from its twists)
  KeypointNoise noise;           //!< perturbations of the current keypoints, drawn afresh each iteration
  unsigned int seed = 1;         //!< noise generator seed
  double fieldOfViewHalfX = 0.0; //!< visibility limit (normalized); 0 = none
  double fieldOfViewHalfY = 0.0; //!< visibility limit (normalized); 0 = none
  std::size_t minMatches = 8;    //!< fewer visible correspondences end the run (StopReason::TooFewMatches)
};

//! One iteration of the loop, before the twist is applied (the last one: the final state).
struct SyntheticLoopSample
{
  int iteration = 0;       //!< 0-based
  std::size_t matches = 0; //!< correspondences used
  vpColVector error;       //!< feature error (empty when none was computed)
  vpColVector velocity;    //!< camera twist (6), camera frame (empty when none was computed)
  vpColVector translation; //!< camera position in the desired camera frame (3, m)
  vpColVector thetaU;      //!< camera orientation in the desired camera frame (3, rad)
};

//! Outcome of a synthetic closed loop.
struct SyntheticLoopResult
{
  bool converged = false; //!< the final pose meets the scoring criterion of the options
  std::string stopReason; //!< why the loop stopped: control::toString(reason) and its message
  control::StopReason reason = control::StopReason::IterationLimit; //!< the same, as a code
  int iterations = 0;                                               //!< twists applied
  int iterationsToConverge = -1; //!< first iteration from which the criterion holds to the end; -1 if not at the end
  std::vector<SyntheticLoopSample> history; //!< every iteration, and the final state last
  double pathLength = 0.0;                  //!< camera path length (m)
  double straightDistance = 0.0;            //!< distance start to desired (m)
  control::RunScore score;                  //!< the full score (strict criterion: the options' thresholds)
};

/*!
  \brief Runs \p controller from \f$ {}^c\mathbf M_o \f$ = \p cMoStart towards \p cdMo on \p scene.

  The loop stops on what it sees and does only (it settles, hits the iteration limit, loses the
  view or the controller fails); ground truth is only recorded and scored.
*/
SyntheticLoopResult runSyntheticServo(const SyntheticScene &scene, control::TwistController &controller,
                                      const vpHomogeneousMatrix &cdMo, const vpHomogeneousMatrix &cMoStart,
                                      const SyntheticLoopOptions &options);

//! As above with a MomentServo, run as it is configured (through control::makeController(MomentServo &)).
SyntheticLoopResult runSyntheticServo(const SyntheticScene &scene, MomentServo &servo, const vpHomogeneousMatrix &cdMo,
                                      const vpHomogeneousMatrix &cMoStart, const SyntheticLoopOptions &options);

} // namespace siftvs::synthetic

#endif
