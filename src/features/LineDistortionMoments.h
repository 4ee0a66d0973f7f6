/*!
  \file LineDistortionMoments.h
  \brief The line-distortion moments f_alpha, f_beta (paper eq. 5-6) and their exact interaction rows.

  Internal to siftvs::features: beside its sources in src/features, not installed.
*/
#ifndef SIFTVS_SRC_FEATURES_LINEDISTORTIONMOMENTS_H
#define SIFTVS_SRC_FEATURES_LINEDISTORTIONMOMENTS_H

#include <cstddef>

#include <Eigen/Core>

#include <siftvs/AlignedCorrespondences.h>

#include "KeypointKinematics.h"
#include "LineDistortionPairSelection.h"
#include "LineDistortionPairs.h"

namespace siftvs
{

/*!
  \brief Computes, over the pairs \f$ P \f$ of a LineDistortionPairSelection,
  \f[ f_\alpha = \frac{\sum_{(i,j)\in P} -(\hat y_i + \hat y_j)\,\ell_{ij}}{\sum_{(i,j)\in P} \ell_{ij}},\qquad
      f_\beta  = \frac{\sum_{(i,j)\in P} -(\hat x_i + \hat x_j)\,\ell_{ij}}{\sum_{(i,j)\in P} \ell_{ij}}, \f]
  with \f$ \ell_{ij} = \|\mathbf p'_j - \mathbf p'_i\| \f$ on the de-rotated current points and the
  pair weights from the desired points (docs/features.md, "Line distortion"). The desired values use \f$ \hat\ell_{ij} \f$ over the
  same \f$ P \f$. Rows follow ViSP's y-down frame: a line below the principal point (y > 0) has a
  negative weight.

  \f$ P \f$ holds about \f$ n k \f$ pairs, \f$ k \f$ = pairsPerKeypoint() (default
  kDefaultPairsPerKeypoint), chosen from the desired keypoints only; all \f$ n(n-1)/2 \f$ pairs (the
  paper's moments) when \f$ n \le 2k+1 \f$ or with kAllPairs. Cost O(n k) (the selection is O(n)).

  Interaction: \f$ P \f$ depends on the desired keypoints only, which do not move with the camera, so it
  is constant along any motion and, with \f$ \mathbf u_{ij} = (\mathbf p'_j - \mathbf p'_i)/\ell_{ij} \f$,
  \f[ L_{f_\alpha} = \frac{1}{\sum_P \ell} \sum_{(i,j)\in P} (c_{ij} - f_\alpha)\,
      \mathbf u_{ij}^\top (L_{\mathbf p'_j} - L_{\mathbf p'_i}) \f]
  is exact, accumulated per point so that the pair loop does scalar work only (no allocation once warm).
  The desired values are constant, so these rows are also those of the errors.
*/
class LineDistortionMoments
{
public:
  //! pairsPerKeypoint value meaning all n(n-1)/2 pairs (the paper's moments, O(n^2)).
  static constexpr std::size_t kAllPairs = LineDistortionPairSelection::kAllPairs;
  /*!
    \brief Default k: 16 pairs per keypoint. Measured (docs/features.md, n = 300 and 1000): the noise of
    \f$ f_\alpha, f_\beta \f$ is at most 7 % above all pairs' under keypoint noise and 12 % above under
    a changing match set (k = 8: 10 % and 22 %), the 6DOF loops take the same iterations; at n = 1000
    it uses 3.2 % of the pairs.
  */
  static constexpr std::size_t kDefaultPairsPerKeypoint = 16;

  /*!
    \brief Number of pairs per keypoint k (dimensionless): the sums run over about \f$ n k \f$ pairs,
    each keypoint paired with its k successors on the hash ring of LineDistortionPairSelection (so
    it appears in 2k pairs). All pairs when \f$ n \le 2k+1 \f$.
    \param k >= 1, or kAllPairs.
  */
  void setPairsPerKeypoint(std::size_t k) { m_pairsPerKeypoint = k; }
  //! k, see setPairsPerKeypoint().
  std::size_t pairsPerKeypoint() const { return m_pairsPerKeypoint; }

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
  //! The pairs of the last successful compute() (input indices of its correspondences).
  const LineDistortionPairSelection &pairs() const { return m_pairs; }

private:
  //! Input index of the point at position \p r of the pair loop's arrays.
  static std::size_t sourceIndex(const LineDistortionPairSelection &pairs, Eigen::Index r, Eigen::Index n);
  //! Fills the point arrays (\p padded entries: n and the ring's wrapped copies) and zeroes the gradients.
  void layOutPoints(const AlignedCorrespondences &aligned, const LineDistortionPairSelection &pairs,
                    Eigen::Index padded);
  //! The pair sums and gradients over the pairs of \p pairs (\p wrap: the ring's k, else 0).
  detail::PairSums accumulateSelected(const LineDistortionPairSelection &pairs, Eigen::Index n, Eigen::Index wrap);

  std::size_t m_pairsPerKeypoint = kDefaultPairsPerKeypoint;
  LineDistortionPairSelection m_pairs;        // committed with the values
  LineDistortionPairSelection m_pairsScratch; // selected into, swapped in on success
  // structure-of-arrays copies of the points so the pair loop vectorizes (Eigen packets); in ring
  // order, extended by k wrapped copies, for a ring selection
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
