// --robot none: a robot that takes every twist and moves nowhere, for a dry run before the arm is enabled.
#ifndef SIFTVS_APPS_LIVE_DRYRUNROBOT_H
#define SIFTVS_APPS_LIVE_DRYRUNROBOT_H

#include <siftvs/control/Robot.h>

namespace siftvs::live
{

//! Accepts every finite twist and stays where it is; its pose is the identity (it reports none).
class DryRunRobot : public control::Robot
{
public:
  //! Checks the twist (a NaN is a Fault, as on a real robot's driver) and does nothing with it.
  control::RobotStatus applyTwist(const vpColVector &v_c, double period) override;
  //! The identity: a dry run has no pose.
  vpHomogeneousMatrix pose() const override { return {}; }
  //! Refused: nothing moves in a dry run.
  control::RobotStatus moveTo(const vpHomogeneousMatrix &wMc) override;
  //! Nothing to stop.
  void stop() override {}
};

} // namespace siftvs::live

#endif
