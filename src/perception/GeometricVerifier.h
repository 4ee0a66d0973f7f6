/*!
  \file GeometricVerifier.h
  \brief RANSAC outlier rejection of keypoint matches with a homography or a fundamental matrix.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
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
  wrong matches through. When OpenCV returns no F at all (an exact copy of the reference: every
  skew-symmetric F fits, and USAC then finds none on 8 of the 16 SIFT keypoint sets measured) the
  homography's inliers are kept and the homography is the model. MatchOptions::estimator picks classic
  RANSAC or a USAC variant; both use fixed seeds (RANSAC's RNG and USAC's random_generator_state 0), so
  results are deterministic. With classic RANSAC the homography's inliers are every match within the
  threshold of the H it returns: OpenCV's own mask is its best 4-point sample's, to which H is refitted
  without re-scoring, and it dropped up to 3.5 % of the correct matches of a noisy copy. Not thread-safe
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
    \param[out] model 3×3 CV_64F homography or fundamental matrix. With Geometry::Fundamental it is F
      whenever OpenCV estimated one, also when the homography's inliers were kept; when it estimated none
      (no parallax and no noise) it is the homography, with lastKeptHomography() and
      lastModelIsHomography() true. Empty for Geometry::None, for fewer matches than minimumModelMatches()
      (then \p matches is emptied) or when no model was found (then too).
  */
  void verify(const std::vector<cv::KeyPoint> &current, const std::vector<cv::KeyPoint> &reference,
              std::vector<std::pair<int, int>> &matches, cv::Mat &model);

  /*!
    \brief Whether the last verify() with Geometry::Fundamental kept a homography's inliers instead of F's
    (too little parallax for F: MatchOptions::fundamentalMinGain, or no F estimated at all); false for the
    other geometries.
  */
  bool lastKeptHomography() const { return m_lastKeptHomography; }

  /*!
    \brief Whether the model of the last verify() is a homography: always with Geometry::Homography, with
    Geometry::Fundamental only when OpenCV estimated no F; false when no model was returned.
  */
  bool lastModelIsHomography() const { return m_lastModelIsHomography; }

private:
  /*!
    Geometry::Fundamental: replaces m_mask by a homography's inliers when F's do not outnumber them enough,
    and \p model (F) by the homography when it is empty (no F estimated).
  */
  void keepHomographyInliersWithoutParallax(int method, cv::Mat &model);
  //! Estimator::Ransac only: \p mask = the matches within ransacThresholdPx of \p H (OpenCV's predates its refit)
  void rescoreClassicRansacHomography(const cv::Mat &H, std::vector<unsigned char> &mask) const;

  MatchOptions m_options;
  std::vector<cv::Point2f> m_refPts;           //!< scratch: matched reference positions
  std::vector<cv::Point2f> m_curPts;           //!< scratch: matched current positions
  std::vector<unsigned char> m_mask;           //!< scratch: RANSAC inlier mask
  std::vector<unsigned char> m_homographyMask; //!< scratch: the homography's inlier mask (Geometry::Fundamental)
  bool m_lastKeptHomography = false;           //!< see lastKeptHomography()
  bool m_lastModelIsHomography = false;        //!< see lastModelIsHomography()
};

} // namespace siftvs::perception

#endif
