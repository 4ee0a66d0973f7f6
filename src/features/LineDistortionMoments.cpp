#include <siftvs/LineDistortionMoments.h>

#include <cmath>
#include <string>

#include <siftvs/Exception.h>

namespace siftvs
{

// pair sums over the de-rotated current and the desired points, and their gradients
void LineDistortionMoments::compute(const AlignedCorrespondences &aligned)
{
  const std::size_t n = aligned.size();
  if (n < 2) {
    throw Exception(Exception::Code::TooFewCorrespondences,
                    "LineDistortion: " + std::to_string(n) + " correspondences, at least 2 needed");
  }
  // local accumulators: written to members only after the checks pass
  double sumL = 0.0, sumAlpha = 0.0, sumBeta = 0.0;
  double sumLd = 0.0, sumAlphaD = 0.0, sumBetaD = 0.0;
  m_gradAlpha.assign(n, Eigen::Vector2d::Zero());
  m_gradBeta.assign(n, Eigen::Vector2d::Zero());
  m_gradLength.assign(n, Eigen::Vector2d::Zero());
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d pi = aligned.derotated(i);
    const Eigen::Vector2d qi = aligned.desired(i);
    Eigen::Vector2d gA = Eigen::Vector2d::Zero(), gB = Eigen::Vector2d::Zero(), gL = Eigen::Vector2d::Zero();
    for (std::size_t j = i + 1; j < n; ++j) {
      const Eigen::Vector2d &qj = aligned.desired(j);
      const double cA = -(qi.y() + qj.y());
      const double cB = -(qi.x() + qj.x());
      const Eigen::Vector2d delta = aligned.derotated(j) - pi;
      const double len = delta.norm();
      const double lenD = (qj - qi).norm();
      sumL += len;
      sumAlpha += cA * len;
      sumBeta += cB * len;
      sumLd += lenD;
      sumAlphaD += cA * lenD;
      sumBetaD += cB * lenD;
      if (len > 0.0) {
        const Eigen::Vector2d u = delta / len; // d len / d p'_j = u, d len / d p'_i = -u
        m_gradAlpha[j] += cA * u;
        m_gradBeta[j] += cB * u;
        m_gradLength[j] += u;
        gA -= cA * u;
        gB -= cB * u;
        gL -= u;
      }
    }
    m_gradAlpha[i] += gA;
    m_gradBeta[i] += gB;
    m_gradLength[i] += gL;
  }
  if (!(sumL > 0.0) || !(sumLd > 0.0)) {
    throw Exception(Exception::Code::DegeneratePointSet, "LineDistortion: all points coincide (total line length 0)");
  }
  const double alpha = sumAlpha / sumL;
  const double beta = sumBeta / sumL;
  Row6 LA = Row6::Zero(), LB = Row6::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Matrix26 &Lp = aligned.derotatedInteraction(i);
    LA += (m_gradAlpha[i] - alpha * m_gradLength[i]).transpose() * Lp;
    LB += (m_gradBeta[i] - beta * m_gradLength[i]).transpose() * Lp;
  }
  m_alpha = alpha;
  m_beta = beta;
  m_desiredAlpha = sumAlphaD / sumLd;
  m_desiredBeta = sumBetaD / sumLd;
  m_alphaL = LA / sumL;
  m_betaL = LB / sumL;
}

} // namespace siftvs
