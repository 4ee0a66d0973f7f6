#include <siftvs/FeatureMeanScale.h>

#include <cmath>

#include <siftvs/Exception.h>

#include <visp3/core/vpDisplay.h>

#include "KeypointKinematics.h"

namespace siftvs
{
namespace
{

// circle of diameter = mean scale (pixels) at the principal point
template <typename Image>
void drawScale(const vpCameraParameters &cam, const Image &I, double meanScale, const vpColor &color,
               unsigned int thickness)
{
  const vpImagePoint centre(cam.get_v0(), cam.get_u0());
  vpDisplay::displayCircle(I, centre, static_cast<unsigned int>(0.5 * meanScale * cam.get_px() + 0.5), color, false,
                           thickness);
}

// the smallest accepted mean squared distance to the centroid (normalized units squared)
constexpr double kMinSpreadSquared = 1e-12;

// mean squared distance m2 of the points point(i), i < n, to their centroid; throws when they coincide
template <typename PointOf>
double meanSquaredSpread(std::size_t n, PointOf point, Eigen::Vector2d &centroid)
{
  centroid.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    centroid += point(i);
  }
  centroid /= static_cast<double>(n);
  double m2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    m2 += (point(i) - centroid).squaredNorm();
  }
  m2 /= static_cast<double>(n);
  if (!(m2 > kMinSpreadSquared)) {
    throw Exception(Exception::Code::DegeneratePointSet,
                    "FeatureMeanScale: the points coincide (rms distance to their centroid below 1e-6), their spread "
                    "measures no depth");
  }
  return m2;
}

} // namespace


// a zero feature of dimension 1
FeatureMeanScale::FeatureMeanScale(ScaleMode mode) : m_mode(mode) { init(); }


// dimension 1
void FeatureMeanScale::init() { initDimension(1); }


// mean of sigma_i (or ln sigma_i) and its row sigma_i [0 0 rho y -x 0] (or without sigma_i)
void FeatureMeanScale::computeMean(const AlignedCorrespondences &aligned, double &value, Row6 &L) const
{
  const std::size_t n = aligned.size();
  value = 0.0;
  L.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const SiftPoint &p = aligned.current(i);
    const bool log = m_mode == ScaleMode::LogMean;
    value += log ? std::log(p.scale) : p.scale;
    L += scaleInteraction(p.x, p.y, log ? 1.0 : p.scale, aligned.inverseDepth(i));
  }
  value /= static_cast<double>(n);
  L /= static_cast<double>(n);
}


// (1/(n m2)) sum (p_i - centroid)^T L_p_i: the derivative of ln sqrt(m2), since sum (p_i - centroid) = 0
void FeatureMeanScale::computeSpread(const AlignedCorrespondences &aligned, double &value, Row6 &L)
{
  const std::size_t n = aligned.size();
  Eigen::Vector2d centroid;
  const double m2 = meanSquaredSpread(
      n, [&aligned](std::size_t i) { return Eigen::Vector2d(aligned.current(i).x, aligned.current(i).y); }, centroid);
  value = 0.5 * std::log(m2);
  L.setZero();
  for (std::size_t i = 0; i < n; ++i) {
    const SiftPoint &p = aligned.current(i);
    const Eigen::Vector2d offset(p.x - centroid.x(), p.y - centroid.y());
    L += offset.transpose() * pointInteraction(p.x, p.y, aligned.inverseDepth(i));
  }
  L /= static_cast<double>(n) * m2;
}


// the current value and row, as the mode says
void FeatureMeanScale::compute(const AlignedCorrespondences &aligned, double &value, Row6 &L) const
{
  if (m_mode == ScaleMode::Spread) {
    computeSpread(aligned, value, L);
  }
  else {
    computeMean(aligned, value, L);
  }
}


// the value of the desired keypoints, as the mode says
double FeatureMeanScale::desiredValue(const AlignedCorrespondences &aligned) const
{
  const std::size_t n = aligned.size();
  if (m_mode == ScaleMode::Spread) {
    Eigen::Vector2d centroid;
    return 0.5 * std::log(meanSquaredSpread(
                     n,
                     [&aligned](std::size_t i) {
                       return Eigen::Vector2d(aligned.desiredKeypoint(i).x, aligned.desiredKeypoint(i).y);
                     },
                     centroid));
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double sd = aligned.desiredKeypoint(i).scale;
    sum += m_mode == ScaleMode::LogMean ? std::log(sd) : sd;
  }
  return sum / static_cast<double>(n);
}


// s from the current keypoints, s* from the desired ones (both computed before anything is changed)
void FeatureMeanScale::buildFrom(const AlignedCorrespondences &aligned, FeatureMeanScale &desired)
{
  double value = 0.0;
  Row6 L;
  compute(aligned, value, L);
  const double desiredSide = desiredValue(aligned);
  s[0] = value;
  setErrorRow(0, L);
  desired.m_mode = m_mode;
  desired.s[0] = desiredSide;
  pairWith(aligned, desired);
}


// convenience: prepare (in this feature's reused buffer) then build
void FeatureMeanScale::buildFrom(const Correspondences &correspondences, const PlaneDepth &depth,
                                 FeatureMeanScale &desired)
{
  buildFrom(prepare(correspondences, depth), desired);
}


// error interaction (current) or interaction at the desired pose (desired)
vpMatrix FeatureMeanScale::interaction(unsigned int select)
{
  checkBuilt("FeatureMeanScale::interaction");
  Row6 L = errorInteractionRow(0);
  if (isDesired()) {
    double value = 0.0;
    compute(desiredView(), value, L);
  }
  return selectRows(&L, select);
}


// the drawn circle's diameter, normalized units: the mean scale, or twice the rms spread
double FeatureMeanScale::diameter() const
{
  return m_mode == ScaleMode::Spread ? 2.0 * std::exp(s[0]) : m_mode == ScaleMode::LogMean ? std::exp(s[0]) : s[0];
}


// one line with the value
void FeatureMeanScale::print(unsigned int select) const
{
  const char *name = m_mode == ScaleMode::Spread    ? "ln rms spread"
                     : m_mode == ScaleMode::LogMean ? "mean ln(scale)"
                                                    : "mean scale";
  printValues("FeatureMeanScale", {name}, select);
}


// draws the scale circle on a grey image
void FeatureMeanScale::display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color,
                               unsigned int thickness) const
{
  drawScale(cam, I, diameter(), color, thickness);
}


// draws the scale circle on a colour image
void FeatureMeanScale::display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color,
                               unsigned int thickness) const
{
  drawScale(cam, I, diameter(), color, thickness);
}


// a new zero feature with the same mode
FeatureMeanScale *FeatureMeanScale::duplicate() const { return new FeatureMeanScale(m_mode); }

} // namespace siftvs
