/*!
  \file AlignedCorrespondences.h
  \brief One iteration's correspondences, prepared once for every feature: the orientation error,
  the current points de-rotated by it (paper eq. 3) and their interaction matrices.
*/
#ifndef SIFTVS_ALIGNEDCORRESPONDENCES_H
#define SIFTVS_ALIGNEDCORRESPONDENCES_H

#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include <siftvs/PlaneDepth.h>
#include <siftvs/SiftPoint.h>
#include <siftvs/Types.h>

namespace siftvs
{

/*!
  \brief The shared first stage of all siftvs features.

  Given correspondences \f$ (F_i, \hat F_i) \f$ and a depth plane for the current view it computes
  - the orientation error \f$ \Delta = \frac1n \sum_i \mathrm{wrap}(\varphi_i - \hat\varphi_i - \bar\Delta)
    + \bar\Delta \f$ (rad, in (-pi, pi]), where \f$ \bar\Delta \f$ is the circular mean of the
    differences. This equals the plain mean of the wrapped differences whenever they do not straddle
    the +-pi cut, and stays right when they do (a rotation near 180 deg). Its interaction row is
    \f$ L_\Delta = \frac1n \sum_i L_{\varphi_i} \f$. Note \f$ \Delta = -\Delta f_\gamma \f$ of the paper;
  - the de-rotated current points \f$ \mathbf p'_i = R(-\Delta)\,\mathbf p_i \f$ (paper eq. 3 with
    \f$ \Delta f_\gamma = -\Delta \f$), aligned with the reference camera's orientation;
  - their interaction matrices, derotation included:
    \f$ L_{\mathbf p'_i} = R(-\Delta) L_{\mathbf p_i} + (y'_i, -x'_i)^\top L_\Delta \f$.

  build() validates every correspondence once (finite fields, positive scales, positive depth), in
  the pass that reads it, and keeps the spread of the current points (the eigenvalues of their 2x2
  covariance) so that checkSpread() costs nothing. Buffers keep their capacity between calls: after
  the first iteration, build() does not allocate unless the number of correspondences grows.
*/
class AlignedCorrespondences
{
public:
  /*!
    \brief Prepares the correspondences.
    \param correspondences current/desired keypoint pairs (normalized units, rad).
    \param depth inverse-depth plane of the current view (camera frame).
    \throw siftvs::Exception TooFewCorrespondences (empty), InvalidValue (NaN, scale <= 0, depth <= 0).
    On a throw the previous content is kept.
  */
  void build(const Correspondences &correspondences, const PlaneDepth &depth);

  //! Number of correspondences n.
  std::size_t size() const { return m_derotated.size(); }
  //! True once build() has succeeded.
  bool empty() const { return m_derotated.empty(); }

  //! Orientation error \f$ \Delta \f$ (rad, (-pi, pi]); positive when keypoints turned clockwise on screen.
  double orientationError() const { return m_orientationError; }
  //! Interaction row of \f$ \Delta \f$ (1x6, camera twist).
  const Row6 &orientationErrorInteraction() const { return m_orientationErrorL; }
  //! Circular mean of the desired orientations (rad).
  double desiredMeanOrientation() const { return m_desiredMeanOrientation; }

  //! De-rotated current point \f$ \mathbf p'_i \f$ (normalized).
  const Eigen::Vector2d &derotated(std::size_t i) const { return m_derotated[i]; }
  //! Interaction matrix of \f$ \mathbf p'_i \f$ (2x6).
  const Matrix26 &derotatedInteraction(std::size_t i) const { return m_derotatedL[i]; }
  //! Desired point \f$ \hat{\mathbf p}_i \f$ (normalized).
  const Eigen::Vector2d &desired(std::size_t i) const { return m_desired[i]; }
  //! Current keypoint as measured (not de-rotated).
  const SiftPoint &current(std::size_t i) const { return m_current[i]; }
  //! Desired keypoint as measured.
  const SiftPoint &desiredKeypoint(std::size_t i) const { return m_desiredKeypoints[i]; }
  //! Inverse depth of the current point i (1/m) from the plane.
  double inverseDepth(std::size_t i) const { return m_inverseDepth[i]; }
  //! Depth plane used.
  const PlaneDepth &depth() const { return m_depth; }
  //! Eigenvalues (largest, smallest) of the covariance of the current points (normalized units squared).
  const std::pair<double, double> &spread() const { return m_spread; }

private:
  //! build()'s second pass: the keypoints and inverse depths, the orientation error and its row.
  void storeKeypoints(const Correspondences &correspondences, const PlaneDepth &depth, double circularDiff,
                      double invN);
  //! build()'s third pass: the de-rotated points and their interaction matrices.
  void derotate();

  std::vector<Eigen::Vector2d> m_derotated;
  std::vector<Matrix26> m_derotatedL;
  std::vector<Eigen::Vector2d> m_desired;
  std::vector<SiftPoint> m_current;
  std::vector<SiftPoint> m_desiredKeypoints;
  std::vector<double> m_inverseDepth;
  PlaneDepth m_depth;
  std::pair<double, double> m_spread{0.0, 0.0};
  double m_orientationError = 0.0;
  Row6 m_orientationErrorL = Row6::Zero();
  double m_desiredMeanOrientation = 0.0;
};

} // namespace siftvs

#endif
