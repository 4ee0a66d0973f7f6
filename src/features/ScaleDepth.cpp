#include "ScaleDepth.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include <siftvs/Exception.h>

namespace siftvs
{
namespace
{

// median of v (reordered); v non-empty
double medianOf(std::vector<double> &v)
{
  const std::size_t n = v.size();
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2), v.end());
  const double upper = v[n / 2];
  if (n % 2 == 1) {
    return upper;
  }
  return 0.5 * (upper + *std::max_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n / 2)));
}


// Tukey's biweight of a residual in units of the scale
double tukey(double u)
{
  const double t = u / ScaleDepthEstimator::kTukey;
  return std::abs(t) < 1.0 ? (1.0 - t * t) * (1.0 - t * t) : 0.0;
}

} // namespace


// exp(median log(sigma / sigma*)) / Z*
PlaneDepth ScaleDepthEstimator::constant(const Correspondences &c, double Zstar)
{
  if (c.empty() || !(Zstar > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument, "ScaleDepthEstimator: needs correspondences and Z* > 0");
  }
  // a non-finite or non-positive scale is left out: the caller's validation reports it
  m_logRatios.clear();
  for (const Correspondence &k : c) {
    const double ratio = k.current.scale / k.desired.scale;
    if (k.current.scale > 0.0 && k.desired.scale > 0.0 && std::isfinite(ratio)) {
      m_logRatios.push_back(std::log(ratio));
    }
  }
  if (m_logRatios.empty()) {
    return PlaneDepth::constant(Zstar);
  }
  return PlaneDepth{0.0, 0.0, std::exp(medianOf(m_logRatios)) / Zstar};
}


// IRLS with Tukey weights on relative residuals, from the constant estimate
PlaneDepth ScaleDepthEstimator::plane(const Correspondences &c, double Zstar, bool *usedPlane)
{
  const PlaneDepth start = constant(c, Zstar);
  if (usedPlane != nullptr) {
    *usedPlane = false;
  }
  const std::size_t n = c.size();
  if (n < 4) {
    return start;
  }
  for (const Correspondence &k : c) {
    if (!(k.current.scale > 0.0 && k.desired.scale > 0.0) || !std::isfinite(k.current.x) ||
        !std::isfinite(k.current.y) || !std::isfinite(k.current.scale / k.desired.scale)) {
      return start; // left to the caller's validation
    }
  }
  Eigen::Vector3d p(0.0, 0.0, start.C);
  m_residuals.resize(n);
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    for (std::size_t i = 0; i < n; ++i) {
      const double model = p[0] * c[i].current.x + p[1] * c[i].current.y + p[2];
      const double rho = c[i].current.scale / (c[i].desired.scale * Zstar);
      m_residuals[i] = std::abs(rho - model) / std::max(model, 1e-12);
    }
    m_logRatios = m_residuals; // a copy for the median; the buffer keeps its capacity
    const double scale = std::max(1.4826 * medianOf(m_logRatios), kMinRelativeScale);
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double w = tukey(m_residuals[i] / scale);
      const Eigen::Vector3d a(c[i].current.x, c[i].current.y, 1.0);
      const double rho = c[i].current.scale / (c[i].desired.scale * Zstar);
      N += w * a * a.transpose();
      r += w * rho * a;
    }
    // the weighted image spread must span both directions, as checkSpread asks of any set:
    // across a line of points, the slope of the plane comes from noise alone
    const double weight = N(2, 2);
    if (!(weight >= kMinPlaneWeight)) {
      return start;
    }
    const Eigen::Vector2d mean = N.block<2, 1>(0, 2) / weight;
    const Eigen::Matrix2d spread = N.block<2, 2>(0, 0) / weight - mean * mean.transpose();
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(spread, Eigen::EigenvaluesOnly);
    const Eigen::Vector2d lambdas = eigen.eigenvalues();
    if (!(lambdas[0] > kMinPlaneSpreadRatio * lambdas[1])) {
      return start; // the weighted points are (nearly) collinear: the plane is not determined
    }
    p = N.ldlt().solve(r);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = p[0] * c[i].current.x + p[1] * c[i].current.y + p[2];
    if (!(rho * Zstar > 1.0 / kMaxDepthRatio && rho * Zstar < kMaxDepthRatio)) {
      return start;
    }
  }
  if (usedPlane != nullptr) {
    *usedPlane = true;
  }
  return PlaneDepth{p[0], p[1], p[2]};
}

} // namespace siftvs
