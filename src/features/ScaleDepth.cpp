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


// every scale positive and every position and scale ratio finite: otherwise left to the caller's validation
bool fittable(const Correspondences &c)
{
  for (const Correspondence &k : c) {
    if (!(k.current.scale > 0.0 && k.desired.scale > 0.0) || !std::isfinite(k.current.x) ||
        !std::isfinite(k.current.y) || !std::isfinite(k.current.scale / k.desired.scale)) {
      return false;
    }
  }
  return true;
}


// the weighted image spread must span both directions, as checkSpread asks of any set:
// across a line of points, the slope of the plane comes from noise alone
bool determinesPlane(const Eigen::Matrix3d &N)
{
  const double weight = N(2, 2);
  if (!(weight >= ScaleDepthEstimator::kMinPlaneWeight)) {
    return false;
  }
  const Eigen::Vector2d mean = N.block<2, 1>(0, 2) / weight;
  const Eigen::Matrix2d spread = N.block<2, 2>(0, 0) / weight - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(spread, Eigen::EigenvaluesOnly);
  const Eigen::Vector2d lambdas = eigen.eigenvalues();
  return lambdas[0] > ScaleDepthEstimator::kMinPlaneSpreadRatio * lambdas[1]; // else (nearly) collinear
}


// every keypoint's depth from the plane p within [Z* / kMaxDepthRatio, kMaxDepthRatio Z*]
bool depthsInRange(const Correspondences &c, double Zstar, const Eigen::Vector3d &p)
{
  for (const Correspondence &k : c) {
    const double rho = p[0] * k.current.x + p[1] * k.current.y + p[2];
    if (!(rho * Zstar > 1.0 / ScaleDepthEstimator::kMaxDepthRatio &&
          rho * Zstar < ScaleDepthEstimator::kMaxDepthRatio)) {
      return false;
    }
  }
  return true;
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


// One reweighting: the relative residuals of the plane p, their robust scale, and the Tukey-weighted
// normal equations N p = r of the next plane
void ScaleDepthEstimator::weightedNormalEquations(const Correspondences &c, double Zstar, const Eigen::Vector3d &p,
                                                  Eigen::Matrix3d &N, Eigen::Vector3d &r)
{
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i) {
    const double model = p[0] * c[i].current.x + p[1] * c[i].current.y + p[2];
    const double rho = c[i].current.scale / (c[i].desired.scale * Zstar);
    m_residuals[i] = std::abs(rho - model) / std::max(model, 1e-12);
  }
  m_logRatios = m_residuals; // a copy for the median; the buffer keeps its capacity
  const double scale = std::max(1.4826 * medianOf(m_logRatios), kMinRelativeScale);
  N.setZero();
  r.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const double w = tukey(m_residuals[i] / scale);
    const Eigen::Vector3d a(c[i].current.x, c[i].current.y, 1.0);
    const double rho = c[i].current.scale / (c[i].desired.scale * Zstar);
    N += w * a * a.transpose();
    r += w * rho * a;
  }
}


// IRLS with Tukey weights on relative residuals, from the constant estimate; the constant one
// whenever the plane is not determined or leaves the depth range
PlaneDepth ScaleDepthEstimator::plane(const Correspondences &c, double Zstar, bool *usedPlane)
{
  const PlaneDepth start = constant(c, Zstar);
  if (usedPlane != nullptr) {
    *usedPlane = false;
  }
  if (c.size() < 4 || !fittable(c)) {
    return start;
  }
  Eigen::Vector3d p(0.0, 0.0, start.C);
  m_residuals.resize(c.size());
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    Eigen::Matrix3d N;
    Eigen::Vector3d r;
    weightedNormalEquations(c, Zstar, p, N, r);
    if (!determinesPlane(N)) {
      return start;
    }
    p = N.ldlt().solve(r);
  }
  if (!depthsInRange(c, Zstar, p)) {
    return start;
  }
  if (usedPlane != nullptr) {
    *usedPlane = true;
  }
  return PlaneDepth{p[0], p[1], p[2]};
}

} // namespace siftvs
