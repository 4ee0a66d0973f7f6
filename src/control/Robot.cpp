#include <siftvs/control/Robot.h>

namespace siftvs::control
{

// from the name table
std::string toString(RobotStop stop) { return nameOf(stop); }

} // namespace siftvs::control
