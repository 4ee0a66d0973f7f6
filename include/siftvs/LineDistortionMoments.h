/*!
  \file LineDistortionMoments.h
  \brief The line-distortion moments f_alpha, f_beta (paper eq. 5-6) and their exact interaction rows.
*/
#ifndef SIFTVS_LINEDISTORTIONMOMENTS_H
#define SIFTVS_LINEDISTORTIONMOMENTS_H

#include <Eigen/Core>

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/KeypointKinematics.h>

namespace siftvs
{

/*!
  \brief Computes, over all pairs i < j,
  \f[ f_\alpha = \frac{\sum_{i<j} -(\hat y_i + \hat y_j)\,\ell_{ij}}{\sum_{i<j} \ell_{ij}},\qquad
      f_\beta  = \frac{\sum_{i<j} -(\hat x_i + \hat x_j)\,\ell_{ij}}{\sum_{i<j} \ell_{ij}}, \f]
  with \f$ \ell_{ij} = \|\mathbf p'_j - \mathbf p'_i\| \f$ on the de-rotated current points and the
  pair weights from the desired points (NOTES §5). The desired values use \f$ \hat\ell_{ij} \f$.
  Rows follow ViSP's y-down frame: a line below the principal point (y > 0) has a negative weight.

  Interaction: with \f$ \mathbf u_{ij} = (\mathbf p'_j - \mathbf p'_i)/\ell_{ij} \f$,
  \f[ L_{f_\alpha} = \frac{1}{\sum \ell} \sum_{i<j} (c_{ij} - f_\alpha)\,
      \mathbf u_{ij}^\top (L_{\mathbf p'_j} - L_{\mathbf p'_i}) , \f]
  accumulated per point so that the O(n^2) pair loop does scalar work only (no allocation).
  The desired values are constant, so these rows are also those of the errors.
*/
class LineDistortionMoments
{
public:
  /*!
    \brief Computes values and rows.
    \throw siftvs::Exception TooFewCorrespondences (n < 2), DegeneratePointSet (all current or all
    desired points coincident). On a throw nothing changes.
  */
  void compute(const AlignedCorrespondences &aligned);

  //! \f$ f_\alpha \f$ (normalized).
  double alpha() const { return m_alpha; }
  //! \f$ f_\beta \f$ (normalized).
  double beta() const { return m_beta; }
  //! \f$ \hat f_\alpha \f$ from the desired points.
  double desiredAlpha() const { return m_desiredAlpha; }
  //! \f$ \hat f_\beta \f$ from the desired points.
  double desiredBeta() const { return m_desiredBeta; }
  //! Interaction row of \f$ f_\alpha \f$ (1x6).
  const Row6 &alphaInteraction() const { return m_alphaL; }
  //! Interaction row of \f$ f_\beta \f$ (1x6).
  const Row6 &betaInteraction() const { return m_betaL; }

private:
  // structure-of-arrays copies of the points so the pair loop vectorizes (Eigen packets)
  Eigen::ArrayXd m_px, m_py, m_qx, m_qy;
  // per-point accumulated gradients of the three pair sums with respect to p'_i, by component
  Eigen::ArrayXd m_gAx, m_gAy, m_gBx, m_gBy, m_gLx, m_gLy;
  double m_alpha = 0.0;
  double m_beta = 0.0;
  double m_desiredAlpha = 0.0;
  double m_desiredBeta = 0.0;
  Row6 m_alphaL = Row6::Zero();
  Row6 m_betaL = Row6::Zero();
};

} // namespace siftvs

#endif
