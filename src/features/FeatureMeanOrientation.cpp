#include <siftvs/FeatureMeanOrientation.h>

#include <cmath>
#include <iostream>

#include <visp3/core/vpDisplay.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include "KeypointKinematics.h"

#include "Numeric.h"

namespace siftvs
{
namespace
{

// arrow of fixed on-screen length from the principal point along angle (rad, y-down frame)
template <typename Image>
void drawOrientation(const vpCameraParameters &cam, const Image &I, double angle, const vpColor &color,
                     unsigned int thickness)
{
  const double length = 0.1 * std::min(I.getWidth(), I.getHeight());
  const vpImagePoint centre(cam.get_v0(), cam.get_u0());
  const vpImagePoint tip(cam.get_v0() + length * std::sin(angle), cam.get_u0() + length * std::cos(angle));
  vpDisplay::displayArrow(I, centre, tip, color, 4 * thickness, 2 * thickness, thickness);
}

} // namespace


// a zero feature of dimension 1
FeatureMeanOrientation::FeatureMeanOrientation() { init(); }


// dimension 1
void FeatureMeanOrientation::init() { initDimension(1); }


// s = circular mean of desired + Delta; s* = circular mean of desired
void FeatureMeanOrientation::buildFrom(const AlignedCorrespondences &aligned, FeatureMeanOrientation &desired)
{
  s[0] = wrapAngle(aligned.desiredMeanOrientation() + aligned.orientationError());
  setErrorRow(0, aligned.orientationErrorInteraction());
  desired.s[0] = aligned.desiredMeanOrientation();
  pairWith(aligned, desired);
}


// convenience: prepare (in this feature's reused buffer) then build
void FeatureMeanOrientation::buildFrom(const Correspondences &correspondences, const PlaneDepth &depth,
                                       FeatureMeanOrientation &desired)
{
  buildFrom(prepare(correspondences, depth), desired);
}


// error interaction (current) or interaction at the desired pose (desired)
vpMatrix FeatureMeanOrientation::interaction(unsigned int select)
{
  checkBuilt("FeatureMeanOrientation::interaction");
  const Row6 L = isDesired() ? desiredView().orientationErrorInteraction() : errorInteractionRow(0);
  return selectRows(&L, select);
}


// one line with the value in rad and deg
void FeatureMeanOrientation::print(unsigned int select) const
{
  std::cout << "FeatureMeanOrientation:";
  if (FEATURE_LINE[0] & select) {
    std::cout << " gamma = " << s[0] << " rad (" << detail::degrees(s[0]) << " deg)";
  }
  std::cout << std::endl;
}


// draws the orientation arrow on a grey image
void FeatureMeanOrientation::display(const vpCameraParameters &cam, const vpImage<unsigned char> &I,
                                     const vpColor &color, unsigned int thickness) const
{
  drawOrientation(cam, I, s[0], color, thickness);
}


// draws the orientation arrow on a colour image
void FeatureMeanOrientation::display(const vpCameraParameters &cam, const vpImage<vpRGBa> &I, const vpColor &color,
                                     unsigned int thickness) const
{
  drawOrientation(cam, I, s[0], color, thickness);
}


// a new zero feature of the same type (what vpServo needs for its default s*)
FeatureMeanOrientation *FeatureMeanOrientation::duplicate() const { return new FeatureMeanOrientation(); }

} // namespace siftvs
