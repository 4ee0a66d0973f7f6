#include "OutlierRejection.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Dense>

#include "KeypointKinematics.h"

namespace siftvs
{
namespace
{

// median of v, reordering a copy held in scratch
double median(const std::vector<double> &v, std::vector<double> &scratch)
{
  scratch = v;
  const std::size_t n = scratch.size();
  std::nth_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(n / 2), scratch.end());
  const double upper = scratch[n / 2];
  if (n % 2 == 1) {
    return upper;
  }
  return 0.5 * (upper + *std::max_element(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(n / 2)));
}


// 1.4826 MAD of residuals about 0 (they are absolute already), at least floor
double scaleOf(const std::vector<double> &absolute, double floor, std::vector<double> &scratch)
{
  return std::max(1.4826 * median(absolute, scratch), floor);
}


// every field finite and the scales positive
bool valid(const Correspondence &c)
{
  return std::isfinite(c.current.x) && std::isfinite(c.current.y) && std::isfinite(c.current.angle) &&
         std::isfinite(c.desired.x) && std::isfinite(c.desired.y) && std::isfinite(c.desired.angle) &&
         c.current.scale > 0.0 && c.desired.scale > 0.0 && std::isfinite(c.current.scale / c.desired.scale);
}

} // namespace


// a few Tukey-weighted least-squares fits of p = M p* + t, each from the last residuals
void OutlierRejection::refineToAffine(const Correspondences &in)
{
  const std::size_t n = in.size();
  for (int iteration = 0; iteration < kAffineIterations; ++iteration) {
    const double scale = scaleOf(m_position, kMinPositionScale, m_scratch);
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rx = Eigen::Vector3d::Zero(), ry = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < n; ++i) {
      const double u = m_position[i] / (kCutoff * scale);
      const double w = std::abs(u) < 1.0 ? (1.0 - u * u) * (1.0 - u * u) : 0.0;
      const Eigen::Vector3d a(in[i].desired.x, in[i].desired.y, 1.0);
      N += w * a * a.transpose();
      rx += w * in[i].current.x * a;
      ry += w * in[i].current.y * a;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(N, Eigen::EigenvaluesOnly);
    if (!(eigen.eigenvalues()[0] > 1e-9 * eigen.eigenvalues()[2])) {
      return; // the weighted points do not determine an affine map: keep the similarity's residuals
    }
    const Eigen::LDLT<Eigen::Matrix3d> solver(N);
    const Eigen::Vector3d mx = solver.solve(rx), my = solver.solve(ry);
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d a(in[i].desired.x, in[i].desired.y, 1.0);
      m_position[i] = std::hypot(in[i].current.x - mx.dot(a), in[i].current.y - my.dot(a));
    }
  }
}


// orientation change: median of the wrapped differences around their circular mean; log scale
// ratio: median. Leaves the wrapped differences in m_orientation and the log ratios in m_logScale.
void OutlierRejection::rotationAndScale(const Correspondences &in, Similarity &similarity)
{
  const std::size_t n = in.size();
  double sx = 0.0, sy = 0.0;
  for (const Correspondence &c : in) {
    sx += std::cos(c.current.angle - c.desired.angle);
    sy += std::sin(c.current.angle - c.desired.angle);
  }
  const double circular = std::atan2(sy, sx);
  m_orientation.resize(n);
  m_logScale.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    m_orientation[i] = wrapAngle(in[i].current.angle - in[i].desired.angle - circular);
    m_logScale[i] = std::log(in[i].current.scale / in[i].desired.scale);
  }
  similarity.delta = circular + median(m_orientation, m_scratch);
  similarity.kappa = median(m_logScale, m_scratch);
  similarity.s = std::exp(similarity.kappa);
  similarity.cd = std::cos(similarity.delta);
  similarity.sd = std::sin(similarity.delta);
}


// the similarity's translation t: the component-wise medians of p - s R(delta) p*
void OutlierRejection::translation(const Correspondences &in, Similarity &similarity)
{
  const std::size_t n = in.size();
  m_position.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    m_position[i] = in[i].current.x - similarity.mapped(in[i].desired).first;
  }
  similarity.tx = median(m_position, m_scratch);
  for (std::size_t i = 0; i < n; ++i) {
    m_position[i] = in[i].current.y - similarity.mapped(in[i].desired).second;
  }
  similarity.ty = median(m_position, m_scratch);
}


// the three absolute residuals of each correspondence about the similarity
void OutlierRejection::absoluteResiduals(const Correspondences &in, const Similarity &similarity)
{
  for (std::size_t i = 0; i < in.size(); ++i) {
    const auto [mx, my] = similarity.mapped(in[i].desired);
    m_position[i] = std::hypot(in[i].current.x - mx - similarity.tx, in[i].current.y - my - similarity.ty);
    m_orientation[i] = std::abs(wrapAngle(in[i].current.angle - in[i].desired.angle - similarity.delta));
    m_logScale[i] = std::abs(m_logScale[i] - similarity.kappa);
  }
}


// m_kept: the correspondences whose three residuals are all within kCutoff robust scales
void OutlierRejection::keepWithinCut(const Correspondences &in)
{
  const double so = scaleOf(m_orientation, kMinOrientationScale, m_scratch);
  const double ss = scaleOf(m_logScale, kMinLogScaleScale, m_scratch);
  const double sp = scaleOf(m_position, kMinPositionScale, m_scratch);
  m_kept.clear();
  for (std::size_t i = 0; i < in.size(); ++i) {
    if (m_orientation[i] < kCutoff * so && m_logScale[i] < kCutoff * ss && m_position[i] < kCutoff * sp) {
      m_kept.push_back(in[i]);
    }
  }
}


// consensus (the similarity p = s R(delta) p* + t), residuals (positions refined from the
// similarity to an affine map), cut; the whole set without consensus
const Correspondences &OutlierRejection::filter(const Correspondences &in)
{
  const std::size_t n = in.size();
  m_rejected = 0;
  m_consensusLost = false;
  if (n < 3 || !std::all_of(in.begin(), in.end(), valid)) {
    m_kept = in;
    return m_kept;
  }
  Similarity similarity;
  rotationAndScale(in, similarity);
  translation(in, similarity);
  absoluteResiduals(in, similarity);
  refineToAffine(in);
  keepWithinCut(in);
  if (2 * m_kept.size() < n) { // no consensus: the medians have broken down
    m_kept = in;
    m_consensusLost = true;
    return m_kept;
  }
  m_rejected = n - m_kept.size();
  return m_kept;
}

} // namespace siftvs
