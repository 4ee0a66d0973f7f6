/*!
  \file LoopOutcome.h
  \brief Why a servo loop stopped.
*/
#ifndef SIFTVS_CONTROL_LOOPOUTCOME_H
#define SIFTVS_CONTROL_LOOPOUTCOME_H

#include <string>

#include <siftvs/EnumNames.h>
#include <siftvs/control/Robot.h>

namespace siftvs::control
{

/*!
  \brief Why a run ended. Each comes from what the camera sees or what the robot does, never from
  ground truth: whether the camera really reached the goal is scored afterwards (RunScore).
*/
enum class StopReason
{
  Settled,         //!< the commanded motion stayed below the settle thresholds: the servo is done
  IterationLimit,  //!< LoopOptions::maxIterations iterations ran
  TooFewMatches,   //!< the observer found too few verified correspondences (target out of view, blank image)
  PerceptionError, //!< the observer failed otherwise
  ControllerError, //!< no sound twist: degenerate correspondences, singular interaction matrix, NaN
  RobotLimit,      //!< the robot stopped: joint or workspace limit, unreachable, fault
  Interrupted,     //!< LoopOptions::interrupt was raised (Ctrl-C)
  InputEnded       //!< the observer's source had no frame left (Exception::Code::EndOfInput: a video's end)
};

} // namespace siftvs::control

//! The names of StopReason in logs and tables.
template <>
struct siftvs::EnumNames<siftvs::control::StopReason>
{
  using E = siftvs::control::StopReason;             //!< the enum named
  static constexpr const char *what = "stop reason"; //!< for error messages
  //! one name each
  static constexpr std::array<EnumName<E>, 8> table = {{{E::Settled, "settled"},
                                                        {E::IterationLimit, "iteration limit"},
                                                        {E::TooFewMatches, "too few matches"},
                                                        {E::PerceptionError, "perception error"},
                                                        {E::ControllerError, "controller error"},
                                                        {E::RobotLimit, "robot limit"},
                                                        {E::Interrupted, "interrupted"},
                                                        {E::InputEnded, "input ended"}}};
};

namespace siftvs::control
{

//! The name used in logs and tables (EnumNames<StopReason>: "settled", "iteration limit", ...).
std::string toString(StopReason reason);

//! How a run ended.
struct LoopOutcome
{
  StopReason reason = StopReason::IterationLimit; //!< why
  std::string message; //!< details: the exception's or the robot's message, or the thresholds for Settled
  int iterations = 0;  //!< twists applied
  RobotStop robotStop = RobotStop::None; //!< with StopReason::RobotLimit, what the robot reported
};

} // namespace siftvs::control

#endif
