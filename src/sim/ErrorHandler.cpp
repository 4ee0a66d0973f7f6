#include "ErrorHandler.h"

#include <mujoco/mujoco.h>

#include <atomic>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <deque>
#include <mutex>

namespace siftvs::sim
{
namespace
{

constexpr std::size_t kMaxKeptWarnings = 32;
constexpr std::size_t kMessageSize = 1024;

// The innermost active guard of this thread, and the message of the error that ended it.
thread_local std::jmp_buf *t_guard = nullptr;
thread_local char t_errorMessage[kMessageSize];

std::mutex g_mutex;                 // protects the two members below
std::deque<std::string> g_warnings; // most recent warnings
std::string g_unguardedError;       // last mju_error raised outside a guard
std::atomic<std::size_t> g_warningCount{0};
std::atomic<bool> g_echo{true};

// Handler for mju_error: jumps back to the active guard, or records the message when there is none.
void onMujocoError(const char *msg)
{
  if (t_guard != nullptr) {
    std::snprintf(t_errorMessage, kMessageSize, "%s", msg);
    std::longjmp(*t_guard, 1);
  }
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_unguardedError = msg;
  }
  std::fprintf(stderr, "MuJoCo error (outside a siftvs guard): %s\n", msg);
}

// Handler for mju_warning: counts and keeps the message, never blocks.
void onMujocoWarning(const char *msg)
{
  g_warningCount.fetch_add(1);
  {
    std::lock_guard<std::mutex> lock(g_mutex);
    g_warnings.emplace_back(msg);
    if (g_warnings.size() > kMaxKeptWarnings) {
      g_warnings.pop_front();
    }
  }
  if (g_echo.load()) {
    std::fprintf(stderr, "MuJoCo warning: %s\n", msg);
  }
}

} // namespace

// Sets the handlers once per process.
void installErrorHandlers()
{
  static std::once_flag once;
  std::call_once(once, [] {
    mju_user_error = onMujocoError;
    mju_user_warning = onMujocoWarning;
  });
}

// Counter of warnings since the last clear.
std::size_t warningCount() { return g_warningCount.load(); }

// Copy of the kept warnings.
std::vector<std::string> recentWarnings()
{
  std::lock_guard<std::mutex> lock(g_mutex);
  return {g_warnings.begin(), g_warnings.end()};
}

// Forgets all recorded warnings.
void clearWarnings()
{
  std::lock_guard<std::mutex> lock(g_mutex);
  g_warnings.clear();
  g_warningCount.store(0);
}

// Enables or disables printing warnings to stderr.
void setWarningEcho(bool echo) { g_echo.store(echo); }

// Last error MuJoCo raised with no guard active.
std::string lastUnguardedError()
{
  std::lock_guard<std::mutex> lock(g_mutex);
  return g_unguardedError;
}

// setjmp-based guard; the only locals live across setjmp are not modified after it.
void runGuarded(void (*fn)(void *), void *context, Exception::Code code, const char *what)
{
  installErrorHandlers();
  std::jmp_buf env;
  std::jmp_buf *const previous = t_guard;
  // Restores the previous guard however this call ends (return, or the throw below after MuJoCo
  // longjmps back, or a C++ exception from fn), so t_guard never points at a dead jmp_buf. It lives
  // at function scope, before setjmp: the longjmp returns into its scope and skips no destructor.
  struct Restore
  {
    std::jmp_buf *previous;
    ~Restore() { t_guard = previous; }
  };
  const Restore restore{previous};
  if (setjmp(env) == 0) {
    t_guard = &env;
    fn(context);
    return;
  }
  throw Exception(code, std::string(what) + ": " + t_errorMessage);
}

} // namespace siftvs::sim
