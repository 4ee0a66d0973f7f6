/*!
  \file GuidedMatcher.h
  \brief Descriptor matching restricted to a window around each reference keypoint's predicted position.

  Internal to siftvs::perception (src/perception/, not installed; tests reach it through siftvs_perception_internal).
*/
#ifndef SIFTVS_PERCEPTION_GUIDEDMATCHER_H
#define SIFTVS_PERCEPTION_GUIDEDMATCHER_H

#include <utility>
#include <vector>

#include <opencv2/core/mat.hpp>
#include <opencv2/core/types.hpp>

#include "PointGrid.h"
#include "RatioMatcher.h"
#include "Reference.h"

namespace siftvs::perception
{

/*!
  \brief Guided matching: every reference keypoint is mapped into the current image by a predicted
  homography, and each current keypoint is compared only with the reference keypoints predicted within a
  radius of it.

  Tests per current keypoint, on squared L2 descriptor distances: the nearest candidate must be within
  maxDescriptorDistance, and nearer than ratio × the second nearest candidate when the window holds two or
  more; with oneToOne, each reference keypoint keeps only its nearest such current keypoint. Positions,
  scales and orientations of both keypoints are left as detected: the prediction only selects candidates.
  Cost ∝ current keypoints × candidates per window (about 2 at 10 px on a dense 640×480 texture).
  Not thread-safe (per-frame buffers are members); the Reference may be shared.
*/
class GuidedMatcher
{
public:
  //! \param ratio in (0, 1]; \param oneToOne see the class; \param maxDescriptorDistance > 0, OpenCV SIFT units.
  //! \throw siftvs::Exception (InvalidArgument) for values out of range.
  GuidedMatcher(double ratio, bool oneToOne, double maxDescriptorDistance);

  /*!
    \brief Matches the current keypoints against \p reference inside the predicted windows.

    \param current keypoints of the current image, full-resolution pixels.
    \param descriptors their CV_32F descriptors, one row each.
    \param reference the reference features.
    \param H predicted homography, reference → current pixels.
    \param radiusPx window radius in current-image pixels, > 0.
    \param imageSize size of the current image (predicted positions outside it are not candidates).
    \param[out] matches pairs (current index, reference index), in increasing current index.
    \return counts: raw = current keypoints with at least one candidate, ratio = passing the ratio and
      distance tests, mutual = after the one-to-one check (= ratio when it is off).
  */
  RatioMatchCounts match(const std::vector<cv::KeyPoint> &current, const cv::Mat &descriptors,
                         const Reference &reference, const cv::Matx33d &H, double radiusPx, const cv::Size &imageSize,
                         std::vector<std::pair<int, int>> &matches);

  //! Predicted position of every reference keypoint in the last match() call (NaN where H sends it to infinity).
  const std::vector<cv::Point2f> &predicted() const { return m_predicted; }

private:
  //! Fills m_predicted with H · each reference keypoint (NaN on or behind the horizon of \p H).
  void predict(const std::vector<cv::KeyPoint> &refKps, const cv::Matx33d &H);
  //! The distance and ratio tests per current keypoint against its window in m_grid, into m_candidates,
  //! m_bestOfRef and m_argOfRef. \return the current keypoints with at least one candidate.
  std::size_t selectCandidates(const std::vector<cv::KeyPoint> &current, const cv::Mat &descriptors,
                               const cv::Mat &refDesc, float radius);

  double m_ratio;
  bool m_oneToOne;
  double m_maxDescriptorDistance;
  std::vector<cv::Point2f> m_predicted;          //!< H · reference keypoint, current pixels
  PointGrid m_grid;                              //!< m_predicted binned by cell of the radius' size
  std::vector<float> m_bestOfRef;                //!< per reference keypoint: smallest accepted squared distance
  std::vector<int> m_argOfRef;                   //!< per reference keypoint: that current keypoint
  std::vector<std::pair<int, int>> m_candidates; //!< ratio/distance-test survivors
};

} // namespace siftvs::perception

#endif
