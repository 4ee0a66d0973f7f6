#include "AnnotatedView.h"

#include <cmath>

#include <visp3/core/vpImageConvert.h>
#include <visp3/core/vpImageDraw.h>
#include <visp3/core/vpMeterPixelConversion.h>

#include <siftvs/PlaneDepth.h>

namespace siftvs::live
{
namespace
{

constexpr unsigned int kMatchCross = 7;      // px, a match's current keypoint
constexpr unsigned int kReferenceCircle = 3; // px, where its reference keypoint is
constexpr unsigned int kCentroidCross = 24;  // px
constexpr double kSizeMagnification = 5.0;   // the mean keypoint diameter is drawn this many times larger
constexpr double kOrientationArrow = 60.0;   // px
constexpr unsigned int kFontHeight = 16;     // px

// mean of one side's sizes (normalized) and circular mean of its angles (rad)
void meanSizeAndAngle(const Correspondences &c, bool current, double &size, double &angle)
{
  double s = 0.0, cosSum = 0.0, sinSum = 0.0;
  for (const Correspondence &k : c) {
    const SiftPoint &p = current ? k.current : k.desired;
    s += p.scale;
    cosSum += std::cos(p.angle);
    sinSum += std::sin(p.angle);
  }
  size = c.empty() ? 0.0 : s / static_cast<double>(c.size());
  angle = std::atan2(sinSum, cosSum);
}

} // namespace


// the font ViSP carries (no font file needed)
AnnotatedView::AnnotatedView(const vpCameraParameters &cam, double desiredDepth)
  : m_cam(cam), m_desiredDepth(desiredDepth), m_font(kFontHeight, vpFont::GENERIC_MONOSPACE)
{}


// a cross at the centroid, a circle of the mean size, an arrow along the mean orientation
void AnnotatedView::drawFeatures(vpImage<vpRGBa> &out, double x, double y, double meanSize, double meanAngle,
                                 const vpColor &colour) const
{
  vpImagePoint centre;
  vpMeterPixelConversion::convertPoint(m_cam, x, y, centre);
  vpImageDraw::drawCross(out, centre, kCentroidCross, colour, 2);
  const double radius = 0.5 * kSizeMagnification * meanSize * m_cam.get_px();
  if (radius >= 1.0) {
    vpImageDraw::drawCircle(out, centre, static_cast<unsigned int>(radius), colour, 2);
  }
  const vpImagePoint tip(centre.get_i() + kOrientationArrow * std::sin(meanAngle),
                         centre.get_j() + kOrientationArrow * std::cos(meanAngle));
  vpImageDraw::drawArrow(out, centre, tip, colour, 8, 4, 2);
}


// the frame, the matches, both sides' features, the status line
void AnnotatedView::draw(const vpImage<unsigned char> &frame, const std::vector<perception::PixelMatch> &matches,
                         const Correspondences &correspondences, const std::string &status, vpImage<vpRGBa> &out) const
{
  vpImageConvert::convert(frame, out);
  for (const perception::PixelMatch &m : matches) {
    vpImageDraw::drawLine(out, m.current, m.desired, ViewColours::link, 1);
    vpImageDraw::drawCircle(out, m.desired, kReferenceCircle, ViewColours::desired, 1);
    vpImageDraw::drawCross(out, m.current, kMatchCross, ViewColours::current, 1);
  }
  if (correspondences.size() >= 3) {
    try {
      FeatureWeightedCentroid &current = m_current, &desired = m_desired;
      current.buildFrom(correspondences, PlaneDepth::constant(m_desiredDepth), desired);
      double size = 0.0, angle = 0.0;
      meanSizeAndAngle(correspondences, false, size, angle);
      drawFeatures(out, desired.get_x(), desired.get_y(), size, angle, ViewColours::desired);
      meanSizeAndAngle(correspondences, true, size, angle);
      drawFeatures(out, current.get_x(), current.get_y(), size, angle, ViewColours::current);
    }
    catch (const vpException &) {
      // a degenerate set has no centroid to draw; the matches are drawn
    }
  }
  m_font.drawText(out, status, vpImagePoint(4, 4), vpColor::white, vpColor::black);
}

} // namespace siftvs::live
