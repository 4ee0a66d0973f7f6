/*!
  \file MomentController.h
  \brief The paper's SIFT-moment schemes (siftvs::MomentServo) behind the TwistController interface.

  Internal to siftvs::control (src/control/, not installed; tests reach it through siftvs_control_internal).
*/
#ifndef SIFTVS_CONTROL_MOMENTCONTROLLER_H
#define SIFTVS_CONTROL_MOMENTCONTROLLER_H

#include <optional>

#include <siftvs/MomentServo.h>
#include <siftvs/control/TwistController.h>

namespace siftvs::control
{

/*!
  \brief A TwistController that runs a MomentServo: coupled or decoupled, 4DOF or 6DOF, full-L or
  one-to-one, as configured on the servo (servo() gives access to every setting).
*/
class MomentController : public TwistController
{
public:
  //! Owns a servo for \p scheme and \p controller (MomentServo's defaults otherwise).
  explicit MomentController(Scheme scheme, Controller controller = Controller::FullInteraction);
  //! Runs \p servo, owned by the caller, which must outlive this object.
  explicit MomentController(MomentServo &servo);

  MomentController(const MomentController &) = delete;
  MomentController &operator=(const MomentController &) = delete;

  const vpColVector &computeControlLaw(const Correspondences &correspondences) override;
  const vpColVector &error() const override { return m_servo->error(); }
  std::vector<std::string> featureNames() const override { return m_servo->featureNames(); }
  ControllerTimings lastTimings() const override;
  //! \f$ \lambda \f$ times the smallest feature gain: the slowest row's rate, so that |v|/gain() does not
  //! underestimate what remains along it.
  double gain() const override { return m_servo->lambda() * m_servo->minFeatureGain(); }

  //! The servo, for its settings (gain, depth, limits, weights).
  MomentServo &servo() { return *m_servo; }
  //! The servo.
  const MomentServo &servo() const { return *m_servo; }

private:
  std::optional<MomentServo> m_owned;
  MomentServo *m_servo;
};

} // namespace siftvs::control

#endif
