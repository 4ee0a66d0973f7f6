/*!
  \file PhotometricController.h
  \brief The other one-image method ViSP ships: photometric visual servoing (Collewet and Marchand,
  "Photometric visual servoing", IEEE T-RO 2011) with vpFeatureLuminance, as ViSP's own example runs it.

  Internal to siftvs::control (src/control/, not installed; tests reach it through siftvs_control_internal).
*/
#ifndef SIFTVS_CONTROL_PHOTOMETRICCONTROLLER_H
#define SIFTVS_CONTROL_PHOTOMETRICCONTROLLER_H

#include <array>
#include <chrono>

#include <Eigen/Core>
#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpMatrix.h>
#include <visp3/visual_features/vpFeatureLuminance.h>

#include <siftvs/control/TwistController.h>

#include "VispTaskController.h"

namespace siftvs::control
{

/*!
  \brief Photometric visual servoing: the features are the intensities of the (half-resolution) image,
  \f$ \mathbf e = I - I^* \f$, each pixel's interaction matrix built at the reference image with depth Z*
  (ViSP's vpFeatureLuminance, its 10-pixel border left out), and the Levenberg–Marquardt-like law of ViSP
  3.5's example photometricVisualServoingWithoutVpServo.cpp:
  \f[ \mathbf v = -\lambda \left(\mu\,\mathrm{diag}(H^*) + H^*\right)^{-1} L^{*\top} (I - I^*),
      \qquad H^* = L^{*\top} L^*, \f]
  with \f$ \mu = 0.01 \f$ for the first kLevenbergMarquardtIterations calls of a run and
  \f$ \mu = 10^{-4} \f$ after (the example's Gauss–Newton stage). In 4DOF only the columns of
  \f$ (v_x, v_y, v_z, \omega_z) \f$ enter \f$ L^* \f$; the other two rates stay 0. The twist is in the current
  camera frame, m/s and rad/s, scaled down to the speed limits.

  Images are averaged over 2×2 blocks before use (ViSP's example servoes at 320×240; a 640×480 camera gives
  that), the intrinsics halved to match. Its own stop rules, on the sum of squared intensity errors: when it
  stays above kDivergenceFactor times its lowest of the run for kDivergenceIterations calls in a row
  (diverging: the target leaving the view, an occluder), or when it has not fallen below kProgress times its
  lowest for kStallIterations calls (the error stopped decreasing: a local minimum outside the basin, another
  light), computeImageControlLaw() throws InvalidValue and the loop stops the robot. Near the goal the loop's
  own settle rule ends the run first: the twist falls with the error. Far outside the basin the twist is small
  too (the image's gradients no longer explain its error), so maySettle() holds only once the squared error has
  fallen below kSettleErrorFraction of the run's first. It reads no correspondences: computeControlLaw() throws.
*/
class PhotometricController : public TwistController
{
public:
  static constexpr double kMuLevenbergMarquardt = 0.01;    //!< \f$ \mu \f$ of the first stage (ViSP's example)
  static constexpr double kMuGaussNewton = 1e-4;           //!< \f$ \mu \f$ after it (ViSP's example)
  static constexpr int kLevenbergMarquardtIterations = 90; //!< calls of a run in the first stage (ViSP's example)
  static constexpr double kDivergenceFactor = 4.0;         //!< error / lowest error that counts as diverging
  static constexpr int kDivergenceIterations = 10;         //!< diverging calls in a row that end the run
  static constexpr double kProgress = 0.99;                //!< a new lowest error must be below this times the last one
  static constexpr int kStallIterations = 40;              //!< calls without a new lowest error that end the run
  //! the error must have fallen below this fraction of the run's first before a small twist may settle the loop
  static constexpr double kSettleErrorFraction = 0.01;
  static constexpr double kMinConditioning = 1e-9; //!< smallest / largest eigenvalue of H* a reference must give
  static constexpr unsigned int kDownsample = 2;   //!< image side divided by this (block average)

  /*!
    \brief A controller servoing to \p reference (grey, taken with \p camera at the desired pose; copied).
    \throw siftvs::Exception InvalidArgument for bad settings (as the ViSP baselines) or a reference smaller than
    kDownsample × 48 pixels a side or intrinsics that are not finite (focal lengths > 0); DegeneratePointSet for a
    reference with too little texture (H* on the servoed axes near singular: kMinConditioning).
  */
  PhotometricController(const BaselineSettings &settings, const vpImage<unsigned char> &reference,
                        const vpCameraParameters &camera);

  //! \throw siftvs::Exception InvalidArgument always: this controller reads the image.
  const vpColVector &computeControlLaw(const Correspondences &correspondences) override;
  bool servoesOnImage() const override { return true; }
  /*!
    \brief The twist for \p image, the same size as the reference.
    \throw siftvs::Exception InvalidArgument for another size; InvalidValue when diverging (see the class comment).
  */
  const vpColVector &computeImageControlLaw(const vpImage<unsigned char> &image) override;
  void startRun() override;
  //! True once the error has fallen below kSettleErrorFraction of the run's first: a small twist is then the goal.
  bool maySettle() const override { return m_calls > 0 && m_sse <= kSettleErrorFraction * m_firstSse; }

  //! \f$ I - I^* \f$ over the pixels used (intensity levels, 0..255 scale), of the last call that got an image.
  const vpColVector &error() const override { return m_error; }
  std::vector<std::string> featureNames() const override { return {}; }
  ControllerTimings lastTimings() const override { return m_timings; }
  double gain() const override { return m_settings.gain; }

  //! \f$ \sum (I - I^*)^2 \f$ of the last successful call (intensity levels squared).
  double sumOfSquaredErrors() const { return m_sse; }
  //! \f$ L^* \f$: one row per pixel used (row-major over the half image inside its border), 6 columns.
  const vpMatrix &interactionMatrix() const { return m_Lstar; }
  //! The half-resolution intrinsics the features use.
  const vpCameraParameters &featureCamera() const { return m_camera; }

private:
  using Clock = std::chrono::steady_clock;
  using Hessian = Eigen::Matrix<double, 6, 6>;

  //! Averages \p full over kDownsample × kDownsample blocks into \p half (sized already).
  static void downsample(const vpImage<unsigned char> &full, vpImage<unsigned char> &half);
  //! Throws DegeneratePointSet when H* on the servoed axes is near singular (a blank reference).
  void requireTexture() const;
  //! Counts \p sse against the run's lowest; throws InvalidValue when diverging or stalled.
  void checkProgress(double sse);
  //! Solves the law's system on the servoed axes for gradient \p g; writes m_twist.
  void solveTwist(const Eigen::Matrix<double, 6, 1> &g, double mu);

  BaselineSettings m_settings;
  unsigned int m_fullRows = 0, m_fullCols = 0;
  vpCameraParameters m_camera;      // halved intrinsics
  vpImage<unsigned char> m_halfRef; // I* at half resolution
  vpImage<unsigned char> m_half;    // the current image at half resolution
  vpFeatureLuminance m_desired, m_current;
  vpMatrix m_Lstar; // L* (rows: pixels, 6 columns)
  Hessian m_H = Hessian::Zero();
  vpColVector m_error;
  vpColVector m_twist = vpColVector(6, 0.0);
  ControllerTimings m_timings;
  double m_sse = 0.0;
  double m_lowestSse = 0.0;
  double m_firstSse = 0.0;
  int m_calls = 0;       // successful calls of this run
  int m_diverging = 0;   // calls in a row above kDivergenceFactor × the lowest
  int m_sinceLowest = 0; // calls since the last new lowest error
};

} // namespace siftvs::control

#endif
