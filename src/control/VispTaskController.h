/*!
  \file VispTaskController.h
  \brief What the two ViSP baselines (point IBVS, image moments) share: a vpServo task per call,
  the gain, the 4DOF camera-axis mask, speed limits, error and timings.

  Internal to siftvs::control (src/control/, not installed; tests reach it through siftvs_control_internal).
*/
#ifndef SIFTVS_CONTROL_VISPTASKCONTROLLER_H
#define SIFTVS_CONTROL_VISPTASKCONTROLLER_H

#include <chrono>
#include <cstddef>

#include <visp3/vs/vpServo.h>

#include <siftvs/control/TwistController.h>

namespace siftvs::control
{

//! Settings shared by the ViSP baselines.
struct BaselineSettings
{
  int dof = 4;                //!< 4: (v_x, v_y, v_z, omega_z) through vpServo::setCameraDoF; 6: all axes
  double gain = 7.5;          //!< \f$ \lambda \f$, 1/s
  double desiredDepth = 0.25; //!< depth Z* used in every interaction matrix, m (> 0)
  double maxLinear = 0.2;     //!< twist limit, m/s (the whole twist is scaled down, direction kept)
  double maxAngular = 1.0;    //!< twist limit, rad/s
};

/*!
  \brief \p settings, checked: \throw siftvs::Exception InvalidArgument, the message starting with \p who, for a
  dof other than 4 or 6 or a gain, depth or limit that is not finite and > 0.
*/
const BaselineSettings &checkedBaselineSettings(const BaselineSettings &settings, const char *who);

/*!
  \brief Base of PointIbvsController and ImageMomentsController.

  vpServo in ViSP 3.5 cannot remove a feature, and the number of correspondences changes every
  iteration, so a derived class builds a new vpServo task in each call (configure()), adds its
  features and calls finish().
*/
class VispTaskController : public TwistController
{
public:
  //! \throw siftvs::Exception InvalidArgument for a dof other than 4 or 6 or a non-positive gain, depth or limit.
  explicit VispTaskController(const BaselineSettings &settings);

  const vpColVector &error() const override { return m_error; }
  ControllerTimings lastTimings() const override { return m_timings; }
  double gain() const override { return m_settings.gain; }
  //! The settings.
  const BaselineSettings &settings() const { return m_settings; }

protected:
  using Clock = std::chrono::steady_clock; //!< the clock of the timings

  //! Throws TooFewCorrespondences unless there are at least \p n correspondences.
  static void requireAtLeast(const Correspondences &c, std::size_t n, const char *who);
  //! An eye-in-hand task with the gain, the interaction-matrix type and the 4DOF mask.
  void configure(vpServo &task, vpServo::vpServoIteractionMatrixType type) const;
  //! The limited twist of a task whose features are in; records error and timings.
  const vpColVector &finish(vpServo &task, Clock::time_point start, Clock::time_point built);

private:
  BaselineSettings m_settings;
  vpColVector m_error;
  vpColVector m_twist = vpColVector(6, 0.0);
  ControllerTimings m_timings;
};

} // namespace siftvs::control

#endif
