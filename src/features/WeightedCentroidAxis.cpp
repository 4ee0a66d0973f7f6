#include "WeightedCentroidAxis.h"

#include <cmath>
#include <string>

#include <Eigen/Dense>

#include <siftvs/Exception.h>

namespace siftvs
{
namespace
{

// number of linear constraints on the weights for a weighting
int constraintCount(Weighting weighting)
{
  switch (weighting) {
  case Weighting::Uniform:
    return 0;
  case Weighting::Decoupled4Dof:
    return 1;
  case Weighting::Decoupled6Dof:
    return 2;
  }
  return 0;
}


// constraint values (q', x'y') of point i
Eigen::Vector2d constraintValues(const AlignedCorrespondences &a, std::size_t i, int axis)
{
  const Eigen::Vector2d &p = a.derotated(i);
  return Eigen::Vector2d(p[axis], p.x() * p.y());
}


// rate rows of the constraint values of point i: d(q')/dv and d(x'y')/dv, stacked 2x6
Matrix26 constraintRates(const AlignedCorrespondences &a, std::size_t i, int axis)
{
  const Eigen::Vector2d &p = a.derotated(i);
  const Matrix26 &L = a.derotatedInteraction(i);
  Matrix26 rates;
  rates.row(0) = L.row(axis);
  rates.row(1) = p.y() * L.row(0) + p.x() * L.row(1);
  return rates;
}


// smoothstep hand-over fraction beta(S) and its derivative: 0 above start, 1 below end
std::pair<double, double> handOver(double S, double start, double end)
{
  if (!(start > end)) {
    return {S < end ? 1.0 : 0.0, 0.0};
  }
  const double t = (start - S) / (start - end);
  if (t <= 0.0) {
    return {0.0, 0.0};
  }
  if (t >= 1.0) {
    return {1.0, 0.0};
  }
  return {t * t * (3.0 - 2.0 * t), -6.0 * t * (1.0 - t) / (start - end)};
}

} // namespace


// the plain centroid: value, desired value, error and its interaction row
void WeightedCentroidAxis::computeUniform(const AlignedCorrespondences &aligned, int axis)
{
  const std::size_t n = aligned.size();
  const double k = 1.0 / static_cast<double>(n);
  double value = 0.0, desiredValue = 0.0;
  Row6 L = Row6::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    value += aligned.derotated(i)[axis];
    desiredValue += aligned.desired(i)[axis];
    L += aligned.derotatedInteraction(i).row(axis);
  }
  m_uniform = {k * value, k * desiredValue, k * L};
}


// -(c - A mu)^T Adot lambda - w0^T Adot mu with mu = G^-1 A^T c: the rate of c^T w0 through the
// weights' dependence on the points
Row6 WeightedCentroidAxis::weightRate(const AlignedCorrespondences &aligned, int axis, int m,
                                      const std::vector<double> &c, const Eigen::Matrix2d &Ginv,
                                      const Eigen::Vector2d &lambda) const
{
  const std::size_t n = aligned.size();
  Eigen::Vector2d Atc = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    Atc += c[i] * constraintValues(aligned, i, axis);
  }
  const Eigen::Vector2d mu = Ginv * Atc; // Ginv is zero outside its m x m block
  Row6 L = Row6::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d a = constraintValues(aligned, i, axis);
    const double r = c[i] - a.dot(mu);
    const Matrix26 rates = constraintRates(aligned, i, axis);
    for (int j = 0; j < m; ++j) {
      L -= (r * lambda[j] + m_rawWeights[i] * mu[j]) * rates.row(j);
    }
  }
  return L;
}


// weights, values and exact error interaction of one centroid coordinate
void WeightedCentroidAxis::compute(const AlignedCorrespondences &aligned, CentroidAxis axisName,
                                   const CentroidSettings &settings)
{
  const std::size_t n = aligned.size();
  const int m = constraintCount(settings.weighting);
  const int axis = axisName == CentroidAxis::X ? 0 : 1;
  const char *who = axis == 0 ? "WeightedCentroid f_x" : "WeightedCentroid f_y";
  if (n < static_cast<std::size_t>(m + 1)) {
    throw Exception(Exception::Code::TooFewCorrespondences, std::string(who) + ": " + std::to_string(n) +
                                                                " correspondences, at least " + std::to_string(m + 1) +
                                                                " needed");
  }
  if (!(settings.handOverEnd > 0.0 && settings.handOverEnd <= 1.0) ||
      !(settings.handOverStart >= settings.handOverEnd && settings.handOverStart <= 1.0)) {
    throw Exception(Exception::Code::InvalidArgument,
                    std::string(who) + ": the hand-over needs 0 < end <= start <= 1 (raw weight sums)");
  }
  const bool unitSum = settings.normalization == WeightNormalization::UnitSum;
  const double k = 1.0 / static_cast<double>(n);
  computeUniform(aligned, axis);

  // normal equations (A^T A) lambda = A^T k, eq. 16 (m = 1: the scalar case of eq. 12)
  Eigen::Matrix2d G = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n && m > 0; ++i) {
    const Eigen::Vector2d a = constraintValues(aligned, i, axis);
    G += a * a.transpose();
    b += k * a;
  }
  const double det = G.determinant();
  const bool singular = (m == 1 && !(G(0, 0) > 0.0)) || (m == 2 && !(std::abs(det) > 1e-12 * G(0, 0) * G(1, 1)));
  if (singular && !unitSum) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    std::string(who) + ": the weight constraints are degenerate (points on an image axis or a line)");
  }
  Eigen::Matrix2d Ginv = Eigen::Matrix2d::Zero();
  if (m == 1 && !singular) {
    Ginv(0, 0) = 1.0 / G(0, 0);
  }
  else if (m == 2 && !singular) {
    Ginv = G.inverse();
  }
  const Eigen::Vector2d lambda = Ginv * b;

  // raw weights and their sum S = var(q')/mean(q'^2) in 4DOF (written to members only below)
  const auto rawWeight = [&](std::size_t i) {
    return m > 0 ? k - constraintValues(aligned, i, axis).dot(lambda) : k; // lambda is zero beyond m
  };
  double S = 0.0, absSum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double w0 = rawWeight(i);
    S += w0;
    absSum += std::abs(w0);
  }
  if (m > 0 && !unitSum && !(S >= settings.handOverEnd)) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    std::string(who) + ": raw weight sum " + std::to_string(S) + " < " +
                        std::to_string(settings.handOverEnd) +
                        " (points too concentrated far from the principal point; weights ill-conditioned)");
  }
  // the hand-over to the plain centroid as the weights become ill-conditioned (UnitSum only)
  const auto [beta, dBetaDS] = m == 0 || singular ? std::pair<double, double>{m == 0 ? 0.0 : 1.0, 0.0}
                                                  : (unitSum ? handOver(S, settings.handOverStart, settings.handOverEnd)
                                                             : std::pair<double, double>{0.0, 0.0});

  m_rawWeights.resize(n);
  m_weights.resize(n);
  m_rawWeightSum = m > 0 ? S : 1.0;
  m_handOverFraction = m > 0 ? beta : 0.0;
  if (beta >= 1.0) { // the plain centroid alone
    for (std::size_t i = 0; i < n; ++i) {
      m_rawWeights[i] = m > 0 && !singular ? rawWeight(i) : k;
      m_weights[i] = k;
    }
    m_value = m_uniform.value;
    m_desiredValue = m_uniform.desiredValue;
    m_errorL = m_uniform.L;
    return;
  }
  double scale = 1.0;
  if (m > 0) {
    switch (settings.normalization) {
    case WeightNormalization::UnitSum:
      scale = 1.0 / S;
      break;
    case WeightNormalization::PrintedEq14:
      scale = absSum * k;
      break;
    case WeightNormalization::None:
      scale = 1.0;
      break;
    }
  }

  // values, error and the direct term sum_i w_i dq'_i/dv
  double value = 0.0, desiredValue = 0.0, rawDotD = 0.0;
  Row6 L = Row6::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    m_rawWeights[i] = rawWeight(i);
    const double w = scale * m_rawWeights[i];
    m_weights[i] = w;
    const double q = aligned.derotated(i)[axis];
    const double qd = aligned.desired(i)[axis];
    value += w * q;
    desiredValue += w * qd;
    rawDotD += m_rawWeights[i] * (q - qd);
    L += w * aligned.derotatedInteraction(i).row(axis);
  }
  const double e = value - desiredValue;

  // the dynamic-weight term for the sensitivity c of e to the raw weights
  if (m > 0) {
    m_sensitivity.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double d = aligned.derotated(i)[axis] - aligned.desired(i)[axis];
      double c = d;
      if (settings.normalization == WeightNormalization::UnitSum) {
        c = (d - e) / S;
      }
      else if (settings.normalization == WeightNormalization::PrintedEq14) {
        const double sign = m_rawWeights[i] > 0.0 ? 1.0 : (m_rawWeights[i] < 0.0 ? -1.0 : 0.0);
        c = scale * d + rawDotD * k * sign;
      }
      m_sensitivity[i] = c;
    }
    L += weightRate(aligned, axis, m, m_sensitivity, Ginv, lambda);
  }

  if (beta > 0.0) {
    // e = (1 - beta) e_dec + beta e_uni; beta moves with S: + beta'(S) (e_uni - e_dec) L_S
    m_sensitivity.assign(n, 1.0);
    const Row6 LS = weightRate(aligned, axis, m, m_sensitivity, Ginv, lambda);
    L = (1.0 - beta) * L + beta * m_uniform.L + dBetaDS * ((m_uniform.value - m_uniform.desiredValue) - e) * LS;
    value = (1.0 - beta) * value + beta * m_uniform.value;
    desiredValue = (1.0 - beta) * desiredValue + beta * m_uniform.desiredValue;
    for (std::size_t i = 0; i < n; ++i) {
      m_weights[i] = (1.0 - beta) * m_weights[i] + beta * k;
    }
  }
  m_value = value;
  m_desiredValue = desiredValue;
  m_errorL = L;
}

} // namespace siftvs
