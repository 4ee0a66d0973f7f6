// What siftvs_live draws over each frame: every match (its keypoint, where its reference keypoint is, the
// line between), the weighted centroid, the mean keypoint size and the mean orientation of the current
// image (green) and of the reference (red), and a status line.
#ifndef SIFTVS_APPS_LIVE_ANNOTATEDVIEW_H
#define SIFTVS_APPS_LIVE_ANNOTATEDVIEW_H

#include <string>
#include <vector>

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpColor.h>
#include <visp3/core/vpFont.h>
#include <visp3/core/vpImage.h>
#include <visp3/core/vpRGBa.h>

#include <siftvs/FeatureWeightedCentroid.h>
#include <siftvs/SiftPoint.h>
#include <siftvs/perception/SiftMatcher.h>

namespace siftvs::live
{

//! The colours of the drawing (the tests look for them).
struct ViewColours
{
  static inline const vpColor current = vpColor::green; //!< the current image's keypoints and features
  static inline const vpColor desired = vpColor::red;   //!< where the reference's are
  static inline const vpColor link = vpColor::yellow;   //!< a match's current keypoint to its reference position
};

/*!
  Draws one frame's annotations into a colour image (ViSP's vpImageDraw and vpFont), so the window, the
  recorded video and the screenshot show the same pixels.
*/
class AnnotatedView
{
public:
  //! For images of these intrinsics; Z* for the weighted centroid's weights, m.
  AnnotatedView(const vpCameraParameters &cam, double desiredDepth);

  /*!
    \brief \p frame in colour with \p matches (pixels), the features of \p correspondences (normalized) and
    \p status drawn over it, into \p out.
  */
  void draw(const vpImage<unsigned char> &frame, const std::vector<perception::PixelMatch> &matches,
            const Correspondences &correspondences, const std::string &status, vpImage<vpRGBa> &out) const;

private:
  //! The centroid, mean size and mean orientation of one side, drawn in \p colour.
  void drawFeatures(vpImage<vpRGBa> &out, double x, double y, double meanSize, double meanAngle,
                    const vpColor &colour) const;

  vpCameraParameters m_cam;
  double m_desiredDepth;
  vpFont m_font;
  // the centroid of each side, rebuilt every frame in the same storage
  mutable FeatureWeightedCentroid m_current;
  mutable FeatureWeightedCentroid m_desired;
};

} // namespace siftvs::live

#endif
