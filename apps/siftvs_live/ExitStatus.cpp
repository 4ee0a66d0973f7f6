#include "ExitStatus.h"

namespace siftvs::live
{

// one status per kind of end; every failure shares 1
ExitStatus exitStatusOf(const control::LoopOutcome &outcome)
{
  using control::StopReason;
  switch (outcome.reason) {
  case StopReason::Settled:
    return ExitStatus::Settled;
  case StopReason::InputEnded:
    return ExitStatus::InputEnded;
  case StopReason::IterationLimit:
    return ExitStatus::IterationLimit;
  case StopReason::Interrupted:
    return ExitStatus::Interrupted;
  case StopReason::TooFewMatches:
  case StopReason::PerceptionError:
  case StopReason::ControllerError:
  case StopReason::RobotLimit:
    break;
  }
  return ExitStatus::Failed;
}


// the reason's name, the iterations, and the loop's message when it says more
std::string endOfRun(const control::LoopOutcome &outcome)
{
  using control::StopReason;
  const std::string iterations = std::to_string(outcome.iterations) + " iterations";
  switch (outcome.reason) {
  case StopReason::InputEnded:
    return "the input ended after " + iterations + " (" + outcome.message + ")";
  case StopReason::IterationLimit:
    return "the iteration limit: " + iterations + " without settling";
  case StopReason::Interrupted:
    return "interrupted after " + iterations + "; the robot was stopped";
  default:
    break;
  }
  return control::toString(outcome.reason) + " after " + iterations + ": " + outcome.message;
}

} // namespace siftvs::live
