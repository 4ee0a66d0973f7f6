// siftvs_live's exit statuses: each way a run ends has its own, and its own words on stdout, so that a
// script tells a settled servo from a video that simply ran out or a run the user stopped.
#ifndef SIFTVS_APPS_LIVE_EXITSTATUS_H
#define SIFTVS_APPS_LIVE_EXITSTATUS_H

#include <string>

#include <siftvs/control/LoopOutcome.h>

namespace siftvs::live
{

//! The program's exit statuses (docs/on-your-robot.md, "What each stop means").
enum class ExitStatus : int
{
  Settled = 0,        //!< the servo settled
  Failed = 1,         //!< too few matches, a perception or controller error, a robot limit, the window lost
  Refused = 2,        //!< the command line or the inputs were refused before anything moved
  InputEnded = 3,     //!< the video (or image sequence) had no frame left: a dry run's normal end
  IterationLimit = 4, //!< --max-iterations frames were servoed without settling
  Interrupted = 130   //!< Ctrl-C, q, Escape or a click (128 + SIGINT, as shells report it)
};

//! The exit status of a run that ended with \p outcome.
ExitStatus exitStatusOf(const control::LoopOutcome &outcome);

//! The run's end in a person's words, e.g. "the input ended after 218 frames: 218 iterations".
std::string endOfRun(const control::LoopOutcome &outcome);

} // namespace siftvs::live

#endif
