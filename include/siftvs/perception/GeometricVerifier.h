/*!
  \file GeometricVerifier.h
  \brief RANSAC outlier rejection of keypoint matches with a homography or a fundamental matrix.
*/
#ifndef SIFTVS_PERCEPTION_GEOMETRICVERIFIER_H
#define SIFTVS_PERCEPTION_GEOMETRICVERIFIER_H

#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include <siftvs/perception/Options.h>

namespace siftvs::perception
{

/*!
  \brief Keeps the matches consistent with one robust model (OpenCV calib3d), in full-resolution pixels.

  Models map reference to current: homography \f$ p_{cur} \sim H\,p_{ref} \f$ (threshold = transfer error
  in the current image), fundamental \f$ p_{cur}^\top F\,p_{ref} = 0 \f$ (threshold = distance to the
  epipolar line). With the fundamental matrix a homography is fitted too, and its inliers win unless F's
  outnumber them by MatchOptions::fundamentalMinGain: without parallax F is not determined and lets
  wrong matches through. MatchOptions::estimator picks classic RANSAC or a USAC variant; both use fixed seeds
  (RANSAC's RNG and USAC's random_generator_state 0), so results are deterministic. Not thread-safe
  (scratch buffers are members).
*/
class GeometricVerifier
{
public:
  //! Reads geometry, estimator, ransacThresholdPx, ransacConfidence and ransacMaxIterations; \throw siftvs::Exception (InvalidArgument) via validate().
  explicit GeometricVerifier(const MatchOptions &options);

  /*!
    \brief Filters \p matches in place to the model's inliers.

    \param current keypoints of the current image (pixels).
    \param reference keypoints of the reference image (pixels).
    \param[in,out] matches pairs (index into \p current, index into \p reference); inliers only on return,
      order kept. With Geometry::None they are left unchanged.
    \param[out] model 3×3 CV_64F homography or fundamental matrix (with Geometry::Fundamental always F,
      also when the homography's inliers were kept); empty for Geometry::None, for fewer
      matches than minimumModelMatches() (then \p matches is emptied) or when no model was found.
  */
  void verify(const std::vector<cv::KeyPoint> &current, const std::vector<cv::KeyPoint> &reference,
              std::vector<std::pair<int, int>> &matches, cv::Mat &model);

  /*!
    \brief Whether the last verify() with Geometry::Fundamental kept a homography's inliers instead of F's
    (too little parallax for F: MatchOptions::fundamentalMinGain); false for the other geometries.
  */
  bool lastKeptHomography() const { return m_lastKeptHomography; }

private:
  //! Geometry::Fundamental: replaces m_mask by a homography's inliers when F's do not outnumber them enough
  void keepHomographyInliersWithoutParallax(int method);

  MatchOptions m_options;
  std::vector<cv::Point2f> m_refPts;           //!< scratch: matched reference positions
  std::vector<cv::Point2f> m_curPts;           //!< scratch: matched current positions
  std::vector<unsigned char> m_mask;           //!< scratch: RANSAC inlier mask
  std::vector<unsigned char> m_homographyMask; //!< scratch: the homography's inlier mask (Geometry::Fundamental)
  bool m_lastKeptHomography = false;           //!< see lastKeptHomography()
};

} // namespace siftvs::perception

#endif
