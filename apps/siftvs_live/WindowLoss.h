// A closed window ends an X program (Xlib exits when its connection goes); this stops the robot first.
#ifndef SIFTVS_APPS_LIVE_WINDOWLOSS_H
#define SIFTVS_APPS_LIVE_WINDOWLOSS_H

namespace siftvs::control
{
class Robot;
}

namespace siftvs::live
{

//! From now on, losing the X display (a window closed) stops \p robot, says so and exits with status 1.
void stopOnWindowLoss(control::Robot &robot);

} // namespace siftvs::live

#endif
