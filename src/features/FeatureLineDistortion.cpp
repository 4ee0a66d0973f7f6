#include <siftvs/FeatureLineDistortion.h>

#include <string>
#include <utility>

#include <visp3/core/vpDisplay.h>

#include <siftvs/Exception.h>

#include "CorrespondenceChecks.h"
#include "FeatureAccess.h"
#include "LineDistortionMoments.h"

namespace siftvs
{
namespace
{

// bars from the principal point: f_alpha along y, f_beta along x, drawn 10x enlarged
template <typename Image>
void drawDistortion(const vpCameraParameters &cam, const Image &I, double alpha, double beta, const vpColor &color,
                    unsigned int thickness)
{
  constexpr double kGain = 10.0; // the values are small; enlarge them to be visible
  const vpImagePoint centre(cam.get_v0(), cam.get_u0());
  vpDisplay::displayLine(I, centre, vpImagePoint(cam.get_v0() + kGain * alpha * cam.get_py(), cam.get_u0()), color,
                         thickness);
  vpDisplay::displayLine(I, centre, vpImagePoint(cam.get_v0(), cam.get_u0() + kGain * beta * cam.get_px()), color,
                         thickness);
}

static_assert(FeatureLineDistortion::kAllPairs == LineDistortionMoments::kAllPairs, "one meaning of k = 0");
static_assert(FeatureLineDistortion::kDefaultPairsPerKeypoint == LineDistortionMoments::kDefaultPairsPerKeypoint,
              "one default k");

} // namespace


// the moments of the last build (and of the desired side's own interaction())
struct FeatureLineDistortion::Impl
{
  LineDistortionMoments moments;
};


// a zero feature of dimension 2
FeatureLineDistortion::FeatureLineDistortion() : m_impl(std::make_unique<Impl>()) { init(); }


// a member-wise copy, the Impl deep-copied
FeatureLineDistortion::FeatureLineDistortion(const FeatureLineDistortion &other)
  : SiftFeature(other), m_impl(std::make_unique<Impl>(*other.m_impl))
{}


// member-wise move into a new Impl, so that other keeps a (moved-from) Impl and stays usable
FeatureLineDistortion::FeatureLineDistortion(FeatureLineDistortion &&other)
  : SiftFeature(std::move(other)), m_impl(std::make_unique<Impl>(std::move(*other.m_impl)))
{}


// member-wise copy assignment: no new Impl
FeatureLineDistortion &FeatureLineDistortion::operator=(const FeatureLineDistortion &other)
{
  SiftFeature::operator=(other);
  *m_impl = *other.m_impl;
  return *this;
}


// member-wise move assignment: no new Impl
FeatureLineDistortion &FeatureLineDistortion::operator=(FeatureLineDistortion &&other)
{
  SiftFeature::operator=(std::move(other));
  *m_impl = std::move(*other.m_impl);
  return *this;
}


// frees the Impl
FeatureLineDistortion::~FeatureLineDistortion() = default;


// pairs per keypoint of the sums
void FeatureLineDistortion::setPairsPerKeypoint(std::size_t k) { m_impl->moments.setPairsPerKeypoint(k); }


// k
std::size_t FeatureLineDistortion::pairsPerKeypoint() const { return m_impl->moments.pairsPerKeypoint(); }


// dimension 2
void FeatureLineDistortion::init() { initDimension(2); }


// at least 3 non-collinear current points
void FeatureLineDistortion::checkPoints(const AlignedCorrespondences &aligned)
{
  if (aligned.size() < 3) {
    throw Exception(Exception::Code::TooFewCorrespondences,
                    "FeatureLineDistortion: " + std::to_string(aligned.size()) + " correspondences, at least 3 needed");
  }
  checkSpread(aligned, kDefaultMinEigenRatio, "FeatureLineDistortion");
}


// values from the pair sums; desired from the desired points
void FeatureLineDistortion::buildFrom(const AlignedCorrespondences &aligned, FeatureLineDistortion &desired)
{
  checkPoints(aligned);
  LineDistortionMoments &moments = m_impl->moments;
  moments.compute(aligned);
  desired.setPairsPerKeypoint(pairsPerKeypoint()); // its interaction() must select the same pairs
  s[0] = moments.alpha();
  s[1] = moments.beta();
  setErrorRow(0, moments.alphaInteraction());
  setErrorRow(1, moments.betaInteraction());
  desired.s[0] = moments.desiredAlpha();
  desired.s[1] = moments.desiredBeta();
  pairWith(aligned, desired);
}


// convenience: prepare (in this feature's reused buffer) then build
void FeatureLineDistortion::buildFrom(const Correspondences &correspondences, const PlaneDepth &depth,
                                      FeatureLineDistortion &desired)
{
  buildFrom(prepare(correspondences, depth), desired);
}


// rows of the current error, or at the desired pose for the desired side
vpMatrix FeatureLineDistortion::interaction(unsigned int select)
{
  checkBuilt("FeatureLineDistortion::interaction");
  std::array<Row6, 2> L = {errorInteractionRow(0), errorInteractionRow(1)};
  if (isDesired()) {
    LineDistortionMoments &moments = m_impl->moments;
    moments.compute(desiredView());
    L = {moments.alphaInteraction(), moments.betaInteraction()};
  }
  return selectRows(L.data(), select);
}


// one line with the selected values
void FeatureLineDistortion::print(unsigned int select) const
{
  printValues("FeatureLineDistortion", {"alpha", "beta"}, select);
}


// draws the bars on a grey image
void FeatureLineDistortion::display(const vpCameraParameters &cam, const vpImage<unsigned char> &I,
                                    const vpColor &color, unsigned int thickness) const
{
  drawDistortion(cam, I, s[0], s[1], color, thickness);
}


// draws the bars on a colour image
void FeatureLineDistortion::display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color,
                                    unsigned int thickness) const
{
  drawDistortion(cam, I, s[0], s[1], color, thickness);
}


// a new zero feature, same k
FeatureLineDistortion *FeatureLineDistortion::duplicate() const
{
  auto *copy = new FeatureLineDistortion();
  copy->setPairsPerKeypoint(pairsPerKeypoint());
  return copy;
}


// the internals of a line-distortion feature
const LineDistortionMoments &detail::FeatureAccess::moments(const FeatureLineDistortion &feature)
{
  return feature.m_impl->moments;
}


// the pairs of the last build
const LineDistortionPairSelection &lineDistortionPairs(const FeatureLineDistortion &feature)
{
  return detail::FeatureAccess::moments(feature).pairs();
}

} // namespace siftvs
