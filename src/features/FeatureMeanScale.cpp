#include <siftvs/FeatureMeanScale.h>

#include <cmath>

#include <visp3/core/vpDisplay.h>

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


// s from the current scales, s* from the desired scales
void FeatureMeanScale::buildFrom(const AlignedCorrespondences &aligned, FeatureMeanScale &desired)
{
  double value = 0.0, desiredValue = 0.0;
  Row6 L;
  computeMean(aligned, value, L);
  for (std::size_t i = 0; i < aligned.size(); ++i) {
    const double sd = aligned.desiredKeypoint(i).scale;
    desiredValue += m_mode == ScaleMode::LogMean ? std::log(sd) : sd;
  }
  s[0] = value;
  setErrorRow(0, L);
  desired.m_mode = m_mode;
  desired.s[0] = desiredValue / static_cast<double>(aligned.size());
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
    computeMean(desiredView(), value, L);
  }
  return selectRows(&L, select);
}


// one line with the value
void FeatureMeanScale::print(unsigned int select) const
{
  printValues("FeatureMeanScale", {m_mode == ScaleMode::LogMean ? "mean ln(scale)" : "mean scale"}, select);
}


// draws the scale circle on a grey image
void FeatureMeanScale::display(const vpCameraParameters &cam, const vpImage<unsigned char> &I, const vpColor &color,
                               unsigned int thickness) const
{
  drawScale(cam, I, m_mode == ScaleMode::LogMean ? std::exp(s[0]) : s[0], color, thickness);
}


// draws the scale circle on a colour image
void FeatureMeanScale::display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color,
                               unsigned int thickness) const
{
  drawScale(cam, I, m_mode == ScaleMode::LogMean ? std::exp(s[0]) : s[0], color, thickness);
}


// a new zero feature with the same mode
FeatureMeanScale *FeatureMeanScale::duplicate() const { return new FeatureMeanScale(m_mode); }

} // namespace siftvs
