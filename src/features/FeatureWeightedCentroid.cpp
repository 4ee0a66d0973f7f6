#include <siftvs/FeatureWeightedCentroid.h>


#include <visp3/core/vpDisplay.h>

#include <siftvs/Exception.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include "WeightedCentroidAxis.h"

namespace siftvs
{
namespace
{

// cross at a normalized point
template <typename Image>
void drawCentroid(const vpCameraParameters &cam, const Image &I, double x, double y, const vpColor &color,
                  unsigned int thickness)
{
  vpImagePoint ip;
  vpMeterPixelConversion::convertPoint(cam, x, y, ip);
  vpDisplay::displayCross(I, ip, 15 * thickness, color, thickness);
}

} // namespace


// the axes of the last build and the scratch axes a build computes into
struct FeatureWeightedCentroid::Impl
{
  WeightedCentroidAxis axisX;
  WeightedCentroidAxis axisY;
  WeightedCentroidAxis scratchX;
  WeightedCentroidAxis scratchY;
};


// a zero feature of dimension 2
FeatureWeightedCentroid::FeatureWeightedCentroid(Weighting weighting, WeightNormalization normalization)
  : m_settings{weighting, normalization, kDefaultHandOverStart, kDefaultMinWeightSum}, m_impl(std::make_unique<Impl>())
{
  init();
}


// a member-wise copy, the Impl deep-copied
FeatureWeightedCentroid::FeatureWeightedCentroid(const FeatureWeightedCentroid &other)
  : SiftFeature(other), m_settings(other.m_settings), m_impl(std::make_unique<Impl>(*other.m_impl))
{}


// member-wise move into a new Impl, so that other keeps a (moved-from) Impl and stays usable
FeatureWeightedCentroid::FeatureWeightedCentroid(FeatureWeightedCentroid &&other)
  : SiftFeature(std::move(other)),
    m_settings(other.m_settings),
    m_impl(std::make_unique<Impl>(std::move(*other.m_impl)))
{}


// member-wise copy assignment: no new Impl
FeatureWeightedCentroid &FeatureWeightedCentroid::operator=(const FeatureWeightedCentroid &other)
{
  SiftFeature::operator=(other);
  m_settings = other.m_settings;
  *m_impl = *other.m_impl;
  return *this;
}


// member-wise move assignment: no new Impl
FeatureWeightedCentroid &FeatureWeightedCentroid::operator=(FeatureWeightedCentroid &&other)
{
  SiftFeature::operator=(std::move(other));
  m_settings = other.m_settings;
  *m_impl = std::move(*other.m_impl);
  return *this;
}


// frees the Impl
FeatureWeightedCentroid::~FeatureWeightedCentroid() = default;


// 0 < end <= start <= 1
void FeatureWeightedCentroid::setHandOver(double start, double end)
{
  if (!(end > 0.0 && end <= 1.0) || !(start >= end && start <= 1.0)) {
    throw Exception(Exception::Code::InvalidArgument,
                    "FeatureWeightedCentroid::setHandOver: needs 0 < end <= start <= 1 (raw weight sums)");
  }
  m_settings.handOverStart = start;
  m_settings.handOverEnd = end;
}


// dimension 2
void FeatureWeightedCentroid::init() { initDimension(2); }


// both axes; members are written only once both succeeded
void FeatureWeightedCentroid::buildFrom(const AlignedCorrespondences &aligned, FeatureWeightedCentroid &desired)
{
  // compute into scratch axes and swap: a throw leaves the members untouched, no allocation once warm
  Impl &a = *m_impl;
  a.scratchX.compute(aligned, CentroidAxis::X, m_settings);
  a.scratchY.compute(aligned, CentroidAxis::Y, m_settings);
  std::swap(a.axisX, a.scratchX);
  std::swap(a.axisY, a.scratchY);
  s[0] = a.axisX.value();
  s[1] = a.axisY.value();
  setErrorRow(0, a.axisX.errorInteraction());
  setErrorRow(1, a.axisY.errorInteraction());
  desired.m_settings = m_settings; // its own interaction() at the desired pose uses them
  desired.s[0] = a.axisX.desiredValue();
  desired.s[1] = a.axisY.desiredValue();
  pairWith(aligned, desired);
}


// convenience: prepare (in this feature's reused buffer) then build
void FeatureWeightedCentroid::buildFrom(const Correspondences &correspondences, const PlaneDepth &depth,
                                        FeatureWeightedCentroid &desired)
{
  buildFrom(prepare(correspondences, depth), desired);
}


// error interaction (current) or interaction at the desired pose (desired)
vpMatrix FeatureWeightedCentroid::interaction(unsigned int select)
{
  checkBuilt("FeatureWeightedCentroid::interaction");
  std::array<Row6, 2> L = {errorInteractionRow(0), errorInteractionRow(1)};
  if (isDesired()) {
    const AlignedCorrespondences &view = desiredView();
    Impl &a = *m_impl;
    a.scratchX.compute(view, CentroidAxis::X, m_settings);
    a.scratchY.compute(view, CentroidAxis::Y, m_settings);
    L = {a.scratchX.errorInteraction(), a.scratchY.errorInteraction()};
  }
  return selectRows(L.data(), select);
}


// beta of each axis of the last build
std::pair<double, double> FeatureWeightedCentroid::handOverFractions() const
{
  return {m_impl->axisX.handOverFraction(), m_impl->axisY.handOverFraction()};
}


// weights of f_x of the last build
const std::vector<double> &FeatureWeightedCentroid::weightsX() const { return m_impl->axisX.weights(); }


// weights of f_y of the last build
const std::vector<double> &FeatureWeightedCentroid::weightsY() const { return m_impl->axisY.weights(); }


// S_x, S_y of the last build
std::pair<double, double> FeatureWeightedCentroid::rawWeightSums() const
{
  return {m_impl->axisX.rawWeightSum(), m_impl->axisY.rawWeightSum()};
}


// one line with the selected values
void FeatureWeightedCentroid::print(unsigned int select) const
{
  printValues("FeatureWeightedCentroid", {"x", "y"}, select);
}


// draws the centroid on a grey image
void FeatureWeightedCentroid::display(const vpCameraParameters &cam, const vpImage<unsigned char> &I,
                                      const vpColor &color, unsigned int thickness) const
{
  drawCentroid(cam, I, s[0], s[1], color, thickness);
}


// draws the centroid on a colour image
void FeatureWeightedCentroid::display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color,
                                      unsigned int thickness) const
{
  drawCentroid(cam, I, s[0], s[1], color, thickness);
}


// a new zero feature with the same weighting
FeatureWeightedCentroid *FeatureWeightedCentroid::duplicate() const
{
  auto *copy = new FeatureWeightedCentroid(m_settings.weighting, m_settings.normalization);
  copy->m_settings = m_settings;
  return copy;
}

} // namespace siftvs
