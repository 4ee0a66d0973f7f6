/*!
  \file WeightedCentroidAxis.h
  \brief One coordinate of the weighted centroid with dynamic weights (paper eq. 4, 12, 14-16),
  its desired value and the exact interaction row of its error; FeatureWeightedCentroid holds four
  (the x and y axes and their scratch copies). Its settings (Weighting, WeightNormalization,
  CentroidSettings) are public, in FeatureWeightedCentroid.h.

  Internal to siftvs::features: beside its sources in src/features, not installed.
*/
#ifndef SIFTVS_SRC_FEATURES_WEIGHTEDCENTROIDAXIS_H
#define SIFTVS_SRC_FEATURES_WEIGHTEDCENTROIDAXIS_H

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include <siftvs/AlignedCorrespondences.h>
#include <siftvs/FeatureWeightedCentroid.h>

#include "KeypointKinematics.h"

namespace siftvs
{

//! Which de-rotated coordinate a centroid axis aggregates.
enum class CentroidAxis
{
  X, //!< f_x from x'_i
  Y  //!< f_y from y'_i
};

/*!
  \brief Computes one coordinate \f$ f = \sum_i w_i q'_i \f$ of the weighted centroid, with
  \f$ q' \f$ = x' or y' the de-rotated current points, its desired value
  \f$ \hat f = \sum_i w_i \hat q_i \f$ (same weights: the role reversal of the paper) and the
  interaction row of the error \f$ e = f - \hat f = \sum_i w_i (q'_i - \hat q_i) \f$.

  Weights: \f$ w^0 = k - A\lambda \f$ with \f$ k = \mathbf 1/n \f$, the constraint matrix A (n x m,
  columns q' and, for 6DOF, x'y'), \f$ \lambda = (A^\top A)^{-1} A^\top k \f$ (eq. 16), then the
  normalization. The exact derivative, with \f$ \dot A \f$ from the de-rotated point rates, is
  \f[ \dot e = \sum_i w_i \dot q'_i - (c - A\mu)^\top \dot A\,\lambda - {w^0}^\top \dot A\,\mu,
      \qquad \mu = (A^\top A)^{-1} A^\top c, \f]
  where c is the sensitivity of e to the raw weights (\f$ c = (d - e\mathbf 1)/S \f$ for UnitSum,
  \f$ d_i = q'_i - \hat q_i \f$). At the desired pose d = 0 and only the first term remains.
  Cost O(n); buffers are reused between calls.
*/
class WeightedCentroidAxis
{
public:
  /*!
    \brief Computes weights, values and the error's interaction row.
    \param aligned prepared correspondences (n >= 1 for Uniform, >= 2 for 4DOF, >= 3 for 6DOF).
    \param axis the coordinate (x' or y'); \param settings weighting, normalization and hand-over.
    \throw siftvs::Exception TooFewCorrespondences, InvalidArgument (bad hand-over), DegeneratePointSet
    (only without UnitSum: ill-conditioned weights). On a throw the outputs do not change.
  */
  void compute(const AlignedCorrespondences &aligned, CentroidAxis axis, const CentroidSettings &settings);

  //! Current value \f$ f \f$ (normalized; 0 up to rounding for decoupled weightings).
  double value() const { return m_value; }
  //! Desired value \f$ \hat f \f$ (normalized).
  double desiredValue() const { return m_desiredValue; }
  //! Interaction row of \f$ e = f - \hat f \f$ (1x6, camera twist).
  const Row6 &errorInteraction() const { return m_errorL; }
  //! Final weights \f$ w_i \f$.
  const std::vector<double> &weights() const { return m_weights; }
  //! Sum S of the raw weights before normalization (1 for Uniform).
  double rawWeightSum() const { return m_rawWeightSum; }
  //! Hand-over fraction beta: 0 decoupled, 1 the plain centroid (CentroidSettings).
  double handOverFraction() const { return m_handOverFraction; }

private:
  //! The plain centroid of the last compute(): value, desired value, error row.
  struct Uniform
  {
    double value = 0.0;
    double desiredValue = 0.0;
    Row6 L = Row6::Zero();
  };

  //! Fills m_uniform.
  void computeUniform(const AlignedCorrespondences &aligned, int axis);
  //! Interaction row of c^T w0 through the dependence of the raw weights w0 on the points.
  Row6 weightRate(const AlignedCorrespondences &aligned, int axis, int m, const std::vector<double> &c,
                  const Eigen::Matrix2d &Ginv, const Eigen::Vector2d &lambda) const;

  //! The decoupled centroid before any hand-over: value, desired value, error row, and
  //! sum_i w0_i (q'_i - q^_i) for the sensitivity.
  struct Weighted
  {
    double value = 0.0;
    double desiredValue = 0.0;
    double rawDotD = 0.0;
    Row6 L = Row6::Zero();
  };

  //! Fills m_rawWeights and m_weights (scale times raw); the values and the direct term of the row.
  Weighted weightedValues(const AlignedCorrespondences &aligned, int axis, int m, double k, double scale,
                          const Eigen::Vector2d &lambda);
  //! Fills m_sensitivity: the sensitivity of the error e to the raw weights, for the normalization.
  void errorSensitivity(const AlignedCorrespondences &aligned, int axis, WeightNormalization normalization, double e,
                        double S, double scale, double k, double rawDotD);
  //! Blends \p w and the weights with the plain centroid by the hand-over fraction beta (rate dBetaDS).
  void blendHandOver(const AlignedCorrespondences &aligned, int axis, int m, double k, double beta, double dBetaDS,
                     const Eigen::Matrix2d &Ginv, const Eigen::Vector2d &lambda, Weighted &w);
  //! The outputs of the plain centroid alone (beta = 1).
  void commitPlain(const AlignedCorrespondences &aligned, int axis, int m, double k, bool singular,
                   const Eigen::Vector2d &lambda);

  Uniform m_uniform;
  double m_handOverFraction = 0.0;
  std::vector<double> m_rawWeights;
  std::vector<double> m_weights;
  std::vector<double> m_sensitivity;
  double m_value = 0.0;
  double m_desiredValue = 0.0;
  double m_rawWeightSum = 1.0;
  Row6 m_errorL = Row6::Zero();
};

} // namespace siftvs

#endif
