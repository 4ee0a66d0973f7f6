#include <siftvs/synthetic/SyntheticScene.h>

#include <cmath>
#include <utility>

#include <visp3/core/vpRotationMatrix.h>
#include <visp3/core/vpTranslationVector.h>

#include <siftvs/Exception.h>

#include "Numeric.h"

namespace siftvs::synthetic
{
namespace
{

// elementary rotation about axis (0 = x, 1 = y, 2 = z) by angle (rad)
vpRotationMatrix elementaryRotation(int axis, double angle)
{
  const double c = std::cos(angle);
  const double s = std::sin(angle);
  vpRotationMatrix R; // identity
  const int a = (axis + 1) % 3;
  const int b = (axis + 2) % 3;
  R[a][a] = c;
  R[a][b] = -s;
  R[b][a] = s;
  R[b][b] = c;
  return R;
}

} // namespace


// random scene: uniform positions, log-uniform sizes, uniform tangents, optional smooth relief
SyntheticScene::SyntheticScene(const Options &options)
{
  if (options.count == 0 || !(options.minSize > 0.0) || options.maxSize < options.minSize ||
      !(options.halfWidth > 0.0) || !(options.halfHeight > 0.0)) {
    throw Exception(Exception::Code::InvalidArgument, "SyntheticScene: count > 0, 0 < minSize <= maxSize and positive "
                                                      "extents are required");
  }
  std::mt19937 rng(options.seed);
  std::uniform_real_distribution<double> ux(options.centreX - options.halfWidth, options.centreX + options.halfWidth);
  std::uniform_real_distribution<double> uy(options.centreY - options.halfHeight, options.centreY + options.halfHeight);
  std::uniform_real_distribution<double> logSize(std::log(options.minSize), std::log(options.maxSize));
  std::uniform_real_distribution<double> angle(-detail::kPi, detail::kPi);
  const double k = detail::kPi / options.halfWidth; // one bump across the half width
  for (std::size_t i = 0; i < options.count; ++i) {
    const double x = ux(rng);
    const double y = uy(rng);
    const double z = options.relief * std::sin(k * x) * std::cos(k * y);
    vpColVector P(3);
    P[0] = x;
    P[1] = y;
    P[2] = z;
    m_points.push_back(P);
    m_sizes.push_back(std::exp(logSize(rng)));
    m_tangentAngles.push_back(angle(rng));
    m_slopesX.push_back(options.relief * k * std::cos(k * x) * std::cos(k * y));
    m_slopesY.push_back(-options.relief * k * std::sin(k * x) * std::sin(k * y));
  }
}


// user-given planar or non-planar keypoints (tangents in the x_o y_o plane)
SyntheticScene::SyntheticScene(std::vector<vpColVector> points, std::vector<double> sizes,
                               std::vector<double> tangentAngles)
  : m_points(std::move(points)), m_sizes(std::move(sizes)), m_tangentAngles(std::move(tangentAngles))
{
  if (m_points.size() != m_sizes.size() || m_points.size() != m_tangentAngles.size()) {
    throw Exception(Exception::Code::InvalidArgument, "SyntheticScene: points, sizes and angles differ in length");
  }
  for (std::size_t i = 0; i < m_points.size(); ++i) {
    if (m_points[i].size() != 3 || !(m_sizes[i] > 0.0)) {
      throw Exception(Exception::Code::InvalidArgument, "SyntheticScene: points need 3 coordinates and sizes > 0");
    }
  }
  m_slopesX.assign(m_points.size(), 0.0);
  m_slopesY.assign(m_points.size(), 0.0);
}


// normalized field of view; 0 disables
void SyntheticScene::setFieldOfView(double halfX, double halfY)
{
  m_fovHalfX = halfX;
  m_fovHalfY = halfY;
}


// ideal attributes of keypoint i from cMo
std::optional<SiftPoint> SyntheticScene::observe(std::size_t i, const vpHomogeneousMatrix &cMo) const
{
  const vpColVector &Po = m_points[i];
  const double X = cMo[0][0] * Po[0] + cMo[0][1] * Po[1] + cMo[0][2] * Po[2] + cMo[0][3];
  const double Y = cMo[1][0] * Po[0] + cMo[1][1] * Po[1] + cMo[1][2] * Po[2] + cMo[1][3];
  const double Z = cMo[2][0] * Po[0] + cMo[2][1] * Po[1] + cMo[2][2] * Po[2] + cMo[2][3];
  if (!(Z > 0.0)) {
    return std::nullopt;
  }
  SiftPoint p;
  p.x = X / Z;
  p.y = Y / Z;
  if ((m_fovHalfX > 0.0 && std::abs(p.x) > m_fovHalfX) || (m_fovHalfY > 0.0 && std::abs(p.y) > m_fovHalfY)) {
    return std::nullopt;
  }
  p.scale = m_sizes[i] / Z;
  // tangent on the surface, rotated into the camera frame, then projected
  const double ca = std::cos(m_tangentAngles[i]);
  const double sa = std::sin(m_tangentAngles[i]);
  const double To[3] = {ca, sa, m_slopesX[i] * ca + m_slopesY[i] * sa};
  double Tc[3];
  for (int r = 0; r < 3; ++r) {
    Tc[r] = cMo[r][0] * To[0] + cMo[r][1] * To[1] + cMo[r][2] * To[2];
  }
  p.angle = std::atan2(Tc[1] - p.y * Tc[2], Tc[0] - p.x * Tc[2]);
  return p;
}


// pairs of views of the keypoints visible in both, noise on the current side
Correspondences SyntheticScene::correspondences(const vpHomogeneousMatrix &cMo, const vpHomogeneousMatrix &cdMo,
                                                const Noise &noise, std::mt19937 *rng) const
{
  Correspondences out;
  correspondences(cMo, cdMo, noise, rng, out);
  return out;
}


// the same into out, reusing its storage
void SyntheticScene::correspondences(const vpHomogeneousMatrix &cMo, const vpHomogeneousMatrix &cdMo,
                                     const Noise &noise, std::mt19937 *rng, Correspondences &out) const
{
  const bool noisy =
      noise.position > 0.0 || noise.relativeScale > 0.0 || noise.angle > 0.0 || noise.outlierFraction > 0.0;
  if (noisy && rng == nullptr) {
    throw Exception(Exception::Code::InvalidArgument, "SyntheticScene: noise needs a random generator");
  }
  out.clear();
  for (std::size_t i = 0; i < m_points.size(); ++i) {
    const std::optional<SiftPoint> current = observe(i, cMo);
    const std::optional<SiftPoint> desired = observe(i, cdMo);
    if (current && desired) {
      out.push_back(Correspondence{*current, *desired});
    }
  }
  if (!noisy) {
    return;
  }
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  thread_local Correspondences clean; // the noiseless set the wrong matches are drawn from; keeps its storage
  clean = out;
  for (auto &c : out) {
    if (noise.outlierFraction > 0.0 && unit(*rng) < noise.outlierFraction && clean.size() > 1) {
      // a wrong match: the current keypoint of another correspondence
      std::uniform_int_distribution<std::size_t> pick(0, clean.size() - 1);
      c.current = clean[pick(*rng)].current;
    }
    c.current.x += noise.position * gauss(*rng);
    c.current.y += noise.position * gauss(*rng);
    c.current.scale *= std::max(0.05, 1.0 + noise.relativeScale * gauss(*rng));
    c.current.angle = std::remainder(c.current.angle + noise.angle * gauss(*rng), 2.0 * detail::kPi);
  }
}


// plane z_o = 0 in the camera frame: n^T P = d with n = third column of R, d = n^T t
PlaneDepth SyntheticScene::planeInCamera(const vpHomogeneousMatrix &cMo)
{
  const double nx = cMo[0][2], ny = cMo[1][2], nz = cMo[2][2];
  const double d = nx * cMo[0][3] + ny * cMo[1][3] + nz * cMo[2][3];
  if (d == 0.0) {
    throw Exception(Exception::Code::InvalidValue, "SyntheticScene::planeInCamera: the camera lies on the plane");
  }
  return PlaneDepth{nx / d, ny / d, nz / d};
}


// looking straight down z_o from distance Z
vpHomogeneousMatrix frontoParallelPose(double Z) { return vpHomogeneousMatrix(0.0, 0.0, Z, 0.0, 0.0, 0.0); }


// cMo = (cdMc)^-1 cdMo, cdMc from a translation and Rx Ry Rz
vpHomogeneousMatrix displacedPose(const vpHomogeneousMatrix &cdMo, double tx, double ty, double tz, double rx,
                                  double ry, double rz)
{
  const vpRotationMatrix R = elementaryRotation(0, rx) * elementaryRotation(1, ry) * elementaryRotation(2, rz);
  const vpHomogeneousMatrix cdMc(vpTranslationVector(tx, ty, tz), R);
  return cdMc.inverse() * cdMo;
}

} // namespace siftvs::synthetic
