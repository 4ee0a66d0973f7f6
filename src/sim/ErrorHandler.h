/*!
  \file ErrorHandler.h
  \brief Replaces MuJoCo's default error and warning handlers, which wait on stdin, exit the process
  and append to MUJOCO_LOG.TXT.

  How errors reach the caller:
  - Model compilation (mj_loadXML) reports errors through its error buffer, which siftvs::sim::Model
    turns into an exception; MuJoCo's compiler installs its own handlers while it runs.
  - Any other mju_error (e.g. in mjr_makeContext or mj_step) is raised inside a guard set up by
    guardMujoco(): the handler copies the message and longjmp()s back to the guard, which then throws
    siftvs::Exception. C++ exceptions never travel through MuJoCo's C frames (that would be undefined
    behaviour); longjmp only skips MuJoCo's C frames and the guarded callable, which therefore must
    not own objects with non-trivial destructors.
  - An mju_error outside any guard (a direct MuJoCo call by user code) is recorded, printed to
    stderr and returned from, as MuJoCo does with a user handler that returns.
  - Warnings (mju_warning) are counted, the last few kept, and echoed to stderr unless silenced.
  Nothing is written to MUJOCO_LOG.TXT, nothing reads stdin, nothing calls exit().

  Internal to siftvs::sim (src/sim/, not installed; tests reach it through siftvs_sim_internal).
*/
#ifndef SIFTVS_SIM_ERRORHANDLER_H
#define SIFTVS_SIM_ERRORHANDLER_H

#include <siftvs/Exception.h>

#include <cstddef>
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

namespace siftvs::sim
{

//! Installs the siftvs MuJoCo error and warning handlers; idempotent and thread-safe.
void installErrorHandlers();

//! Number of MuJoCo warnings (mju_warning) reported in this process since the last clearWarnings().
std::size_t warningCount();

//! The most recent warning messages (at most 32), oldest first.
std::vector<std::string> recentWarnings();

//! Forgets the recorded warnings and resets warningCount() to 0.
void clearWarnings();

//! Turns the echo of MuJoCo warnings to stderr on (default) or off.
void setWarningEcho(bool echo);

//! Message of the last mju_error raised outside a guard ("" if none), for direct MuJoCo users.
std::string lastUnguardedError();

/*!
  \brief Runs fn(context) so that an mju_error inside it becomes a siftvs::Exception.

  \param fn      plain function calling MuJoCo C functions only; it must not own objects with
                 non-trivial destructors (they would be skipped by longjmp)
  \param context passed to fn
  \param code    exception code used if MuJoCo raises an error
  \param what    prefix of the exception message, e.g. "mj_step"
  \throws siftvs::Exception(code, what + ": " + MuJoCo's message)
*/
void runGuarded(void (*fn)(void *), void *context, Exception::Code code, const char *what);

//! Runs a callable under runGuarded(); the same restrictions on what it may own apply.
template <class F>
void guardMujoco(Exception::Code code, const char *what, F &&f)
{
  runGuarded([](void *p) { (*static_cast<std::remove_reference_t<F> *>(p))(); },
             const_cast<void *>(static_cast<const void *>(std::addressof(f))), code, what);
}

} // namespace siftvs::sim

#endif
