/*!
  \file ScaleDepth.h
  \brief The current depth of the target from the SIFT scale ratios, robustly: a constant or a plane.

  Internal to siftvs::features: beside its sources in src/features, not installed.
*/
#ifndef SIFTVS_SRC_FEATURES_SCALEDEPTH_H
#define SIFTVS_SRC_FEATURES_SCALEDEPTH_H

#include <vector>

#include <Eigen/Core>

#include <siftvs/PlaneDepth.h>
#include <siftvs/SiftPoint.h>

namespace siftvs
{

/*!
  \brief Depth from scale. A keypoint's scale is inversely proportional to its depth (blob model
  \f$ \sigma = S/Z \f$), so its current inverse depth is \f$ \rho_i = \sigma_i / (\hat\sigma_i\, \hat Z_i)
  \f$, \f$ \hat Z_i \f$ its depth at the desired pose, taken as Z* (a desired view facing the target).

  - constant(): \f$ 1/Z = \exp(\mathrm{median}_i \log(\sigma_i/\hat\sigma_i)) / Z^* \f$ (robust to
    wrong matches by the median);
  - plane(): the plane \f$ 1/Z = A x + B y + C \f$ (current camera frame, normalized x, y) fitted to the
    \f$ (x_i, y_i, \rho_i) \f$ by iteratively reweighted least squares with Tukey's biweight on the
    relative residuals (scale: 1.4826 MAD, at least kMinRelativeScale), started from constant(). It
    falls back to constant() when the fit is ill-conditioned (less than kMinPlaneWeight of weight, or a
    weighted spread thinner than kMinPlaneSpreadRatio: points nearly collinear) or gives a depth
    outside [Z* / kMaxDepthRatio, kMaxDepthRatio Z*] at a keypoint.

  Buffers are reused: no allocation once warm. The estimate is a function of the measured scales:
  the features' interaction matrices are exact for the plane returned (they take it as their depth model).
*/
class ScaleDepthEstimator
{
public:
  //! Tukey's biweight constant (in units of the residual scale): 95 % efficiency for Gaussian noise.
  static constexpr double kTukey = 4.685;
  //! Smallest relative residual scale (SIFT scales vary by a few % even when ideal).
  static constexpr double kMinRelativeScale = 0.01;
  //! Reweighting iterations.
  static constexpr int kIterations = 6;
  //! A plane giving depths beyond Z* times or divided by this at a keypoint is refused.
  static constexpr double kMaxDepthRatio = 5.0;
  //! Fewest keypoints' worth of biweight weight a plane is fitted from.
  static constexpr double kMinPlaneWeight = 6.0;
  //! Smallest ratio of the weighted image spread's eigenvalues (across / along) a plane is fitted from.
  static constexpr double kMinPlaneSpreadRatio = 1e-4;

  //! Constant inverse depth from the median log scale ratio. \p Zstar in m (> 0); c non-empty, scales > 0.
  PlaneDepth constant(const Correspondences &c, double Zstar);
  //! Robust plane (see the class comment); \p usedPlane is set false when it fell back to constant().
  PlaneDepth plane(const Correspondences &c, double Zstar, bool *usedPlane = nullptr);

private:
  //! One IRLS step: the residuals of the plane \p p and the weighted normal equations N p' = r of the next.
  void weightedNormalEquations(const Correspondences &c, double Zstar, const Eigen::Vector3d &p, Eigen::Matrix3d &N,
                               Eigen::Vector3d &r);

  std::vector<double> m_logRatios;
  std::vector<double> m_residuals;
};

} // namespace siftvs

#endif
