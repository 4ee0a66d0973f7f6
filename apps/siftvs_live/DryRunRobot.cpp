#include "DryRunRobot.h"

#include <cmath>

namespace siftvs::live
{

// the twist checked, not applied
control::RobotStatus DryRunRobot::applyTwist(const vpColVector &v_c, double period)
{
  if (v_c.size() != 6 || !(period > 0.0)) {
    return {control::RobotStop::Fault, "dry run: needs a 6-vector twist and a positive period"};
  }
  for (unsigned int i = 0; i < 6; ++i) {
    if (!std::isfinite(v_c[i])) {
      return {control::RobotStop::Fault, "dry run: the twist has a NaN or infinite component"};
    }
  }
  return {};
}


// a dry run never moves
control::RobotStatus DryRunRobot::moveTo(const vpHomogeneousMatrix &)
{
  return {control::RobotStop::Unreachable, "dry run: --robot none does not move"};
}

} // namespace siftvs::live
