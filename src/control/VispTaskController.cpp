#include "VispTaskController.h"

#include <cmath>
#include <string>

#include <siftvs/Exception.h>
#include <siftvs/TwistLimits.h>

#include "Numeric.h"

namespace siftvs::control
{
namespace
{

// ms between two time points
double milliseconds(std::chrono::steady_clock::time_point a, std::chrono::steady_clock::time_point b)
{
  return std::chrono::duration<double, std::milli>(b - a).count();
}

} // namespace


// the baselines' one check of their settings
const BaselineSettings &checkedBaselineSettings(const BaselineSettings &settings, const char *who)
{
  if (settings.dof != 4 && settings.dof != 6) {
    throw Exception(Exception::Code::InvalidArgument, std::string(who) + ": dof must be 4 or 6");
  }
  for (double value : {settings.gain, settings.desiredDepth, settings.maxLinear, settings.maxAngular}) {
    if (!detail::isPositiveFinite(value)) {
      throw Exception(Exception::Code::InvalidArgument,
                      std::string(who) + ": gain, desired depth and speed limits must be finite and > 0");
    }
  }
  return settings;
}


// checks the settings once
VispTaskController::VispTaskController(const BaselineSettings &settings)
  : m_settings(checkedBaselineSettings(settings, "ViSP baseline"))
{}


// at least n correspondences
void VispTaskController::requireAtLeast(const Correspondences &c, std::size_t n, const char *who)
{
  if (c.size() < n) {
    throw Exception(Exception::Code::TooFewCorrespondences, std::string(who) + ": " + std::to_string(c.size()) +
                                                                " correspondences, at least " + std::to_string(n) +
                                                                " needed");
  }
}


// eye-in-hand task; in 4DOF only (vx, vy, vz, wz)
void VispTaskController::configure(vpServo &task, vpServo::vpServoIteractionMatrixType type) const
{
  task.setServo(vpServo::EYEINHAND_CAMERA);
  task.setInteractionMatrixType(type);
  task.setLambda(m_settings.gain);
  if (m_settings.dof == 4) {
    vpColVector mask(6, 1.0);
    mask[3] = 0.0;
    mask[4] = 0.0;
    task.setCameraDoF(mask);
  }
}


// the task's twist within the limits (a NaN throws InvalidValue); error and timings kept
const vpColVector &VispTaskController::finish(vpServo &task, Clock::time_point start, Clock::time_point built)
{
  vpColVector v = task.computeControlLaw();
  saturateTwist(v, m_settings.maxLinear, m_settings.maxAngular);
  m_twist = v;
  m_error = task.getError();
  m_timings = {milliseconds(start, built), milliseconds(built, Clock::now())};
  return m_twist;
}

} // namespace siftvs::control
