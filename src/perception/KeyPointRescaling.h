/*!
  \file KeyPointRescaling.h
  \brief Maps keypoints detected on a resized image back to the full-resolution pixel frame.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_KEYPOINTRESCALING_H
#define SIFTVS_PERCEPTION_KEYPOINTRESCALING_H

#include <vector>

#include <opencv2/core/types.hpp>

namespace siftvs::perception
{

/*!
  \brief Maps one keypoint from a detection image to the full-resolution image.

  Pixel convention: integer coordinates are pixel centres (OpenCV and ViSP). `cv::resize` samples the
  detection pixel u_d at full-resolution position (u_d + 0.5)/sx − 0.5, so
  - position: \f$ u = (u_d - o + 0.5)/s_x - 0.5,\ v = (v_d - o + 0.5)/s_y - 0.5 \f$, where \p offsetPx
    (o, detection pixels) is a known detector bias removed first;
  - size (diameter, pixels): divided by \f$ \sqrt{s_x s_y} \f$;
  - angle (degrees in [0, 360), clockwise on screen): the direction (cos, sin) becomes (cos/s_x, sin/s_y),
    which only changes it when s_x ≠ s_y (rounded image sizes);
  - response, octave (detection pyramid) and class_id are kept.

  \param keypoint keypoint in detection-image pixels.
  \param sx detection width / full width (> 0, 1 for no resize).
  \param sy detection height / full height (> 0).
  \param offsetPx bias subtracted from both detection coordinates, in detection pixels.
*/
cv::KeyPoint toFullResolution(const cv::KeyPoint &keypoint, double sx, double sy, double offsetPx);

/*!
  \brief In-place toFullResolution() of a keypoint list, with sx, sy from the two image sizes.

  \param keypoints keypoints in \p detectionSize pixels on input, in \p fullSize pixels on output.
  \param detectionSize size of the image the keypoints were detected on.
  \param fullSize size of the full-resolution image.
  \param offsetPx see toFullResolution().
  \throw siftvs::Exception (InvalidArgument) for an empty size.
*/
void toFullResolution(std::vector<cv::KeyPoint> &keypoints, const cv::Size &detectionSize, const cv::Size &fullSize,
                      double offsetPx);

} // namespace siftvs::perception

#endif
