#include "WindowLoss.h"

#include <cstdio>
#include <cstdlib>

#include <siftvs/control/Robot.h>

// last, and in a file of its own: X.h defines None and Success, names siftvs and Eigen use
#include <X11/Xlib.h>

namespace siftvs::live
{
namespace
{

control::Robot *g_robot = nullptr; // the robot to stop

// Xlib's handler for a lost connection: it must not return (Xlib would exit without stopping the robot)
int onDisplayLost(Display *)
{
  if (g_robot != nullptr) {
    g_robot->stop();
  }
  std::fputs("siftvs_live: the window was closed; the robot was stopped\n", stderr);
  std::_Exit(EXIT_FAILURE);
}

} // namespace


// the handler installed for the process
void stopOnWindowLoss(control::Robot &robot)
{
  g_robot = &robot;
  XSetIOErrorHandler(onDisplayLost);
}

} // namespace siftvs::live
