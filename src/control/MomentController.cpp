#include "MomentController.h"

namespace siftvs::control
{

// an owned servo
MomentController::MomentController(Scheme scheme, Controller controller)
  : m_owned(std::in_place, scheme, controller), m_servo(&*m_owned)
{}


// the caller's servo
MomentController::MomentController(MomentServo &servo) : m_servo(&servo) {}


// the servo's twist
const vpColVector &MomentController::computeControlLaw(const Correspondences &correspondences)
{
  return m_servo->computeControlLaw(correspondences);
}


// the servo's split of its time
ControllerTimings MomentController::lastTimings() const
{
  const auto [features, control] = m_servo->lastTimings();
  return {features, control};
}

} // namespace siftvs::control
