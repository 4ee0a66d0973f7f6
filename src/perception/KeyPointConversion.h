/*!
  \file KeyPointConversion.h
  \brief From OpenCV keypoints (pixels, degrees) to siftvs::SiftPoint (normalized, radians).

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_KEYPOINTCONVERSION_H
#define SIFTVS_PERCEPTION_KEYPOINTCONVERSION_H

#include <vector>

#include <opencv2/core/types.hpp>
#include <visp3/core/vpCameraParameters.h>

#include <siftvs/SiftPoint.h>

namespace siftvs::perception
{

/*!
  \brief Converts one OpenCV keypoint to the normalized frame of \p cam (distortion ignored).

  - position: \f$ x = (u-u_0)/p_x,\ y = (v-v_0)/p_y \f$ (vpPixelMeterConversion);
  - scale: `size` is the keypoint diameter in pixels; it is divided by \f$ \sqrt{p_x p_y} \f$
    (exactly 1/px for square pixels);
  - angle: OpenCV gives degrees in [0, 360), measured like atan2(dv, du) in pixel axes (v down),
    i.e. clockwise on screen. The same direction in normalized axes is
    \f$ \mathrm{atan2}(\sin\theta / p_y, \cos\theta / p_x) \f$ in rad, equal to \f$ \theta\pi/180 \f$
    for square pixels, wrapped into (-pi, pi].

  \throw siftvs::Exception (InvalidValue) when the keypoint has no orientation (angle < 0, which
  OpenCV uses for "not computed"), a non-positive size or a non-finite field.
*/
SiftPoint toSiftPoint(const cv::KeyPoint &keypoint, const vpCameraParameters &cam);

/*!
  \brief Builds correspondences from matched keypoint lists.

  \param current keypoints of the current image.
  \param desired keypoints of the reference image.
  \param matches pairs (index into \p current, index into \p desired).
  \param cam intrinsics shared by both images.
  \return one Correspondence per match, in the order of \p matches.
  \throw siftvs::Exception (InvalidArgument) for an index out of range; (InvalidValue) as toSiftPoint.
*/
Correspondences toCorrespondences(const std::vector<cv::KeyPoint> &current, const std::vector<cv::KeyPoint> &desired,
                                  const std::vector<std::pair<int, int>> &matches, const vpCameraParameters &cam);

} // namespace siftvs::perception

#endif
