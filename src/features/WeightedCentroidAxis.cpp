#include "WeightedCentroidAxis.h"

#include <cmath>
#include <string>
#include <utility>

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


// throws TooFewCorrespondences (fewer than m + 1 points) or InvalidArgument (a bad hand-over)
void checkInputs(std::size_t n, int m, const char *who, const CentroidSettings &settings)
{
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
}


// The weights' constraint system: G^-1 (zero outside its m x m block, and all zero when singular),
// lambda = G^-1 b and whether G is singular
struct Constraints
{
  Eigen::Matrix2d Ginv = Eigen::Matrix2d::Zero();
  Eigen::Vector2d lambda = Eigen::Vector2d::Zero();
  bool singular = false;
};


// normal equations (A^T A) lambda = A^T k, eq. 16 (m = 1: the scalar case of eq. 12); singular when
// the points lie on an image axis (m = 1) or a line (m = 2)
Constraints solveConstraints(const AlignedCorrespondences &aligned, int axis, int m, double k)
{
  const std::size_t n = aligned.size();
  Eigen::Matrix2d G = Eigen::Matrix2d::Zero();
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  for (std::size_t i = 0; i < n && m > 0; ++i) {
    const Eigen::Vector2d a = constraintValues(aligned, i, axis);
    G += a * a.transpose();
    b += k * a;
  }
  Constraints c;
  const double det = G.determinant();
  c.singular = (m == 1 && !(G(0, 0) > 0.0)) || (m == 2 && !(std::abs(det) > 1e-12 * G(0, 0) * G(1, 1)));
  if (m == 1 && !c.singular) {
    c.Ginv(0, 0) = 1.0 / G(0, 0);
  }
  else if (m == 2 && !c.singular) {
    c.Ginv = G.inverse();
  }
  c.lambda = c.Ginv * b;
  return c;
}


// raw weight w0_i = k - a_i^T lambda (k = 1/n alone without constraints; lambda is zero beyond m)
double rawWeight(const AlignedCorrespondences &aligned, std::size_t i, int axis, int m, double k,
                 const Eigen::Vector2d &lambda)
{
  return m > 0 ? k - constraintValues(aligned, i, axis).dot(lambda) : k;
}


// sum S (= var(q')/mean(q'^2) in 4DOF) and sum of magnitudes of the raw weights
std::pair<double, double> rawWeightSums(const AlignedCorrespondences &aligned, int axis, int m, double k,
                                        const Eigen::Vector2d &lambda)
{
  double S = 0.0, absSum = 0.0;
  for (std::size_t i = 0; i < aligned.size(); ++i) {
    const double w0 = rawWeight(aligned, i, axis, m, k, lambda);
    S += w0;
    absSum += std::abs(w0);
  }
  return {S, absSum};
}


// the hand-over fraction beta and dbeta/dS: none without constraints, the plain centroid alone when
// they are singular, the smoothstep of S with UnitSum (the other normalizations have none)
std::pair<double, double> handOverOf(int m, bool singular, bool unitSum, double S, const CentroidSettings &settings)
{
  return m == 0 || singular ? std::pair<double, double>{m == 0 ? 0.0 : 1.0, 0.0}
                            : (unitSum ? handOver(S, settings.handOverStart, settings.handOverEnd)
                                       : std::pair<double, double>{0.0, 0.0});
}


// the factor from raw to final weights: 1/S (UnitSum), sum |w0| / n (PrintedEq14) or 1
double normalizationScale(WeightNormalization normalization, int m, double S, double absSum, double k)
{
  if (m == 0) {
    return 1.0;
  }
  switch (normalization) {
  case WeightNormalization::UnitSum:
    return 1.0 / S;
  case WeightNormalization::PrintedEq14:
    return absSum * k;
  case WeightNormalization::None:
    return 1.0;
  }
  return 1.0;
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


// The decoupled part: final weights (m_rawWeights, m_weights), value, desired value, and the direct
// term sum_i w_i dq'_i/dv of the error's row; rawDotD = sum_i w0_i (q'_i - q^_i) for the sensitivity
WeightedCentroidAxis::Weighted WeightedCentroidAxis::weightedValues(const AlignedCorrespondences &aligned, int axis,
                                                                    int m, double k, double scale,
                                                                    const Eigen::Vector2d &lambda)
{
  Weighted out;
  for (std::size_t i = 0; i < aligned.size(); ++i) {
    m_rawWeights[i] = rawWeight(aligned, i, axis, m, k, lambda);
    const double w = scale * m_rawWeights[i];
    m_weights[i] = w;
    const double q = aligned.derotated(i)[axis];
    const double qd = aligned.desired(i)[axis];
    out.value += w * q;
    out.desiredValue += w * qd;
    out.rawDotD += m_rawWeights[i] * (q - qd);
    out.L += w * aligned.derotatedInteraction(i).row(axis);
  }
  return out;
}


// the sensitivity c of e = f - f^ to the raw weights (c = d for None; d_i = q'_i - q^_i), written
// to m_sensitivity
void WeightedCentroidAxis::errorSensitivity(const AlignedCorrespondences &aligned, int axis,
                                            WeightNormalization normalization, double e, double S, double scale,
                                            double k, double rawDotD)
{
  const std::size_t n = aligned.size();
  m_sensitivity.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double d = aligned.derotated(i)[axis] - aligned.desired(i)[axis];
    double c = d;
    if (normalization == WeightNormalization::UnitSum) {
      c = (d - e) / S;
    }
    else if (normalization == WeightNormalization::PrintedEq14) {
      const double sign = m_rawWeights[i] > 0.0 ? 1.0 : (m_rawWeights[i] < 0.0 ? -1.0 : 0.0);
      c = scale * d + rawDotD * k * sign;
    }
    m_sensitivity[i] = c;
  }
}


// e = (1 - beta) e_dec + beta e_uni, likewise the values and the weights; beta moves with S, so the
// row also takes beta'(S) (e_uni - e_dec) L_S
void WeightedCentroidAxis::blendHandOver(const AlignedCorrespondences &aligned, int axis, int m, double k, double beta,
                                         double dBetaDS, const Eigen::Matrix2d &Ginv, const Eigen::Vector2d &lambda,
                                         Weighted &w)
{
  const std::size_t n = aligned.size();
  const double e = w.value - w.desiredValue;
  m_sensitivity.assign(n, 1.0);
  const Row6 LS = weightRate(aligned, axis, m, m_sensitivity, Ginv, lambda);
  w.L = (1.0 - beta) * w.L + beta * m_uniform.L + dBetaDS * ((m_uniform.value - m_uniform.desiredValue) - e) * LS;
  w.value = (1.0 - beta) * w.value + beta * m_uniform.value;
  w.desiredValue = (1.0 - beta) * w.desiredValue + beta * m_uniform.desiredValue;
  for (std::size_t i = 0; i < n; ++i) {
    m_weights[i] = (1.0 - beta) * m_weights[i] + beta * k;
  }
}


// the plain centroid alone (beta = 1): uniform weights, the raw ones kept for inspection
void WeightedCentroidAxis::commitPlain(const AlignedCorrespondences &aligned, int axis, int m, double k, bool singular,
                                       const Eigen::Vector2d &lambda)
{
  for (std::size_t i = 0; i < aligned.size(); ++i) {
    m_rawWeights[i] = m > 0 && !singular ? rawWeight(aligned, i, axis, m, k, lambda) : k;
    m_weights[i] = k;
  }
  m_value = m_uniform.value;
  m_desiredValue = m_uniform.desiredValue;
  m_errorL = m_uniform.L;
}


// weights, values and exact error interaction of one centroid coordinate: the constraints, the raw
// weights and their sum, then the plain centroid, or the normalized weights with the dynamic-weight
// term and the hand-over (every check before any output changes)
void WeightedCentroidAxis::compute(const AlignedCorrespondences &aligned, CentroidAxis axisName,
                                   const CentroidSettings &settings)
{
  const std::size_t n = aligned.size();
  const int m = constraintCount(settings.weighting);
  const int axis = axisName == CentroidAxis::X ? 0 : 1;
  const char *who = axis == 0 ? "WeightedCentroid f_x" : "WeightedCentroid f_y";
  checkInputs(n, m, who, settings);
  const bool unitSum = settings.normalization == WeightNormalization::UnitSum;
  const double k = 1.0 / static_cast<double>(n);
  computeUniform(aligned, axis);
  const Constraints constraints = solveConstraints(aligned, axis, m, k);
  if (constraints.singular && !unitSum) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    std::string(who) + ": the weight constraints are degenerate (points on an image axis or a line)");
  }
  const auto [S, absSum] = rawWeightSums(aligned, axis, m, k, constraints.lambda);
  if (m > 0 && !unitSum && !(S >= settings.handOverEnd)) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    std::string(who) + ": raw weight sum " + std::to_string(S) + " < " +
                        std::to_string(settings.handOverEnd) +
                        " (points too concentrated far from the principal point; weights ill-conditioned)");
  }
  // the hand-over to the plain centroid as the weights become ill-conditioned (UnitSum only)
  const auto [beta, dBetaDS] = handOverOf(m, constraints.singular, unitSum, S, settings);

  m_rawWeights.resize(n);
  m_weights.resize(n);
  m_rawWeightSum = m > 0 ? S : 1.0;
  m_handOverFraction = m > 0 ? beta : 0.0;
  if (beta >= 1.0) {
    commitPlain(aligned, axis, m, k, constraints.singular, constraints.lambda);
    return;
  }
  const double scale = normalizationScale(settings.normalization, m, S, absSum, k);
  Weighted w = weightedValues(aligned, axis, m, k, scale, constraints.lambda);
  if (m > 0) { // the dynamic-weight term
    errorSensitivity(aligned, axis, settings.normalization, w.value - w.desiredValue, S, scale, k, w.rawDotD);
    w.L += weightRate(aligned, axis, m, m_sensitivity, constraints.Ginv, constraints.lambda);
  }
  if (beta > 0.0) {
    blendHandOver(aligned, axis, m, k, beta, dBetaDS, constraints.Ginv, constraints.lambda, w);
  }
  m_value = w.value;
  m_desiredValue = w.desiredValue;
  m_errorL = w.L;
}

} // namespace siftvs
